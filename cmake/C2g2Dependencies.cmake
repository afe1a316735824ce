# Finds every third-party package once, for all targets.
# libtorch: Debian's libtorch-dev 1.13 by default, or any official libtorch /
# PyTorch 2.x distribution through -DTorch_DIR=... (e.g. a CUDA build).
find_package(Torch REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
find_package(glm REQUIRED)
# plugin/: PNG previews.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(C2G2_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # An independent glTF reader, to read exports back.
  find_package(TinyGLTF REQUIRED)
  find_package(valijson REQUIRED)
endif()
# oneDNN (libdnnl-dev) runs the fused noise predictor's GEMMs, fp32 and bf16;
# without it the hand kernels run them all (fp32 only). Found by hand: Debian's
# dnnl-config.cmake insists on OpenCL, which the CPU engine does not use.
find_path(C2G2_DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.hpp)
find_library(C2G2_DNNL_LIBRARY dnnl)
if(C2G2_DNNL_INCLUDE_DIR AND C2G2_DNNL_LIBRARY)
  set(c2g2_dnnl_found ON)
else()
  set(c2g2_dnnl_found OFF)
endif()
option(C2G2_WITH_ONEDNN "Run the fused noise predictor's GEMMs through oneDNN (bf16 inference)" ${c2g2_dnnl_found})
if(C2G2_WITH_ONEDNN AND NOT c2g2_dnnl_found)
  message(FATAL_ERROR "C2G2_WITH_ONEDNN is ON but oneDNN (libdnnl-dev) was not found")
endif()
if(C2G2_WITH_ONEDNN)
  # Its OpenMP build runs single-threaded inside the predictor's team (omp_set_num_threads).
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
if(C2G2_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# c2g2_torch_headers: what code that includes torch headers compiles with
# (include paths, the C++ ABI flag, definitions), without the link. The SDK's
# static libraries compile with it only; libtorch is linked where a binary
# that runs torch code is made (libc2g2.so, the CLI, benchmarks, the tests
# marked TORCH), so a torch-free test of a library never loads libtorch
# (whose CMake package forces it onto every executable that links it).
add_library(c2g2_torch_headers INTERFACE)
target_include_directories(c2g2_torch_headers SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
target_compile_options(c2g2_torch_headers INTERFACE $<TARGET_PROPERTY:torch,INTERFACE_COMPILE_OPTIONS>)
if(TARGET torch_cpu)
  target_compile_definitions(c2g2_torch_headers INTERFACE $<TARGET_PROPERTY:torch_cpu,INTERFACE_COMPILE_DEFINITIONS>)
endif()
# Data-parallel training's Gloo: libtorch_cpu holds c10d's ProcessGroupGloo
# and loads Debian's libgloo.so.0; c10d's headers need Gloo's (libgloo-dev),
# and what they inline links against libgloo itself.
find_path(C2G2_GLOO_INCLUDE_DIR gloo/context.h REQUIRED)
find_library(C2G2_GLOO_LIBRARY gloo REQUIRED)
target_include_directories(c2g2_torch_headers SYSTEM INTERFACE ${C2G2_GLOO_INCLUDE_DIR})
# c2g2_torch: the headers and the link.
add_library(c2g2_torch INTERFACE)
target_link_libraries(c2g2_torch INTERFACE c2g2_torch_headers ${TORCH_LIBRARIES} ${C2G2_GLOO_LIBRARY})
