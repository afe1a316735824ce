# cmake -DLIBRARY=libc2g2.so -DREADELF=readelf -P runtime_only_library.cmake
# libc2g2.so carries the runtime only: no offline dependency in its dynamic
# section and no training or corpus code inside it.
execute_process(COMMAND ${READELF} -d ${LIBRARY} OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${READELF} -d ${LIBRARY} failed")
endif()
foreach(dependency espeak zip)
  if(dynamic MATCHES "NEEDED[^\n]*${dependency}")
    message(FATAL_ERROR "${LIBRARY} needs ${dependency}:\n${dynamic}")
  endif()
endforeach()
# Strings only the offline code has: the training-recipe parser, the trainers,
# the synthetic corpus.
file(STRINGS ${LIBRARY} offline_strings REGEX "c2g2-training-recipe|quantizer_warmup_steps|c2g2-synthetic|espeak")
if(offline_strings)
  message(FATAL_ERROR "${LIBRARY} contains offline code: ${offline_strings}")
endif()
