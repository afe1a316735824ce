# Tests of sdk/offline/, one folder per source folder.
add_subdirectory(dataset)
add_subdirectory(evaluation)
add_subdirectory(metrics)
add_subdirectory(mocap)
add_subdirectory(synthetic)
add_subdirectory(training)
