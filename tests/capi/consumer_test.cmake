# ctest -P script: installs the c2g2 component of the build into a fresh
# prefix, then builds tests/capi/consumer against it twice, once through
# find_package(c2g2) and once through pkg-config, and runs both programs.
#   -DBUILD_DIR= -DWORK_DIR= -DSOURCE_DIR= (tests/capi/consumer) -DCC= [-DCXX=]
foreach(var BUILD_DIR WORK_DIR SOURCE_DIR CC)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test.cmake: -D${var}= is required")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component c2g2)

# The C++ wrapper headers are installed beside the C ones and compile from
# the prefix alone (-DCXX= given).
foreach(header c2g2.h c2g2.hpp c2g2_plugin.h c2g2_plugin.hpp)
  if(NOT EXISTS ${prefix}/include/c2g2/${header})
    message(FATAL_ERROR "install: include/c2g2/${header} is missing")
  endif()
endforeach()
if(DEFINED CXX)
  file(WRITE ${WORK_DIR}/wrapper.cpp "#include <c2g2/c2g2_plugin.hpp>\nint main() { c2g2::check_plugin_abi(); }\n")
  run(${CXX} -std=c++17 -fsyntax-only -I${prefix}/include ${WORK_DIR}/wrapper.cpp)
endif()

# find_package(c2g2)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/cmake-build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=${CC})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/cmake-build)
run(${WORK_DIR}/cmake-build/consumer)

# pkg-config
file(GLOB_RECURSE pc_files ${prefix}/*/c2g2.pc)
list(GET pc_files 0 pc_file)
get_filename_component(pc_dir ${pc_file} DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${pc_dir})
execute_process(COMMAND pkg-config --cflags --libs c2g2 RESULT_VARIABLE rc OUTPUT_VARIABLE flags
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs c2g2 failed with ${pc_file}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
string(REGEX MATCH "-L[^ ;]+" libdir_flag "${flags}")
string(SUBSTRING "${libdir_flag}" 2 -1 libdir)
run(${CC} -std=c99 ${SOURCE_DIR}/main.c -o ${WORK_DIR}/consumer_pc ${flags} -Wl,-rpath,${libdir})
run(${WORK_DIR}/consumer_pc)
