# Tests of sdk/runtime/, one folder per source folder.
add_subdirectory(audio)
add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(motion)
add_subdirectory(sampler)
add_subdirectory(stream)
