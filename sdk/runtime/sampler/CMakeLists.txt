c2g2_sources(c2g2_runtime TORCH
  ddim_sampler.cpp
  ddpm_sampler.cpp
  device_noise_predictor.cpp
  fast_noise_predictor.cpp
  guided_denoiser.cpp
  reverse_step.cpp
  keyframe_pins.cpp
  take_generator.cpp
  window_sampler.cpp
  rolling_window.cpp
  kernels/aligned_buffer.cpp
  kernels/kernel_set.cpp
  kernels/onednn_gemm.cpp
  kernels/packed_linear.cpp
  kernels/portable_kernels.cpp
  kernels/thread_team.cpp
)
# The plan and the take's layout are torch-free.
c2g2_sources(c2g2_runtime compute_device.cpp generation_plan.cpp isa_setting.cpp precision_setting.cpp repaint_regions.cpp
  take_layout.cpp)
# The kernels include no torch headers (and the torch PCH is built without the
# AVX2 / AVX-512 flags).
set_source_files_properties(
  kernels/aligned_buffer.cpp kernels/kernel_set.cpp kernels/onednn_gemm.cpp kernels/packed_linear.cpp
  kernels/portable_kernels.cpp kernels/thread_team.cpp
  TARGET_DIRECTORY c2g2_runtime PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# oneDNN stays private to the runtime (and so to libc2g2.so).
if(C2G2_WITH_ONEDNN)
  set_source_files_properties(kernels/onednn_gemm.cpp TARGET_DIRECTORY c2g2_runtime PROPERTIES
    COMPILE_DEFINITIONS C2G2_ONEDNN)
  if(NOT C2G2_DNNL_INCLUDE_DIR STREQUAL "/usr/include")  # -I/usr/include would break #include_next
    set_source_files_properties(kernels/onednn_gemm.cpp TARGET_DIRECTORY c2g2_runtime PROPERTIES
      INCLUDE_DIRECTORIES ${C2G2_DNNL_INCLUDE_DIR})
  endif()
  target_link_libraries(c2g2_runtime PRIVATE ${C2G2_DNNL_LIBRARY} ${OpenMP_CXX_LIBRARIES})
endif()
# Only avx2_kernels.cpp is compiled for AVX2 + FMA and only avx512_kernels.cpp
# for AVX-512F (exactly what kernel_set.cpp checks the CPU for before
# selecting either), so the library runs on any x86-64.
include(CheckCXXCompilerFlag)
set(c2g2_kernel_sets "")
# kernels/<name>_kernels.cpp for the instruction set of the flags (the first
# one checked with the compiler); kernel_set.cpp learns of it by <definition>.
macro(c2g2_isa_kernels name definition)
  string(TOUPPER "${name}" c2g2_isa)
  check_cxx_compiler_flag(${ARGV2} C2G2_HAVE_${c2g2_isa}_FLAGS)
  if(C2G2_HAVE_${c2g2_isa}_FLAGS)
    target_sources(c2g2_runtime PRIVATE kernels/${name}_kernels.cpp)
    set_source_files_properties(kernels/${name}_kernels.cpp TARGET_DIRECTORY c2g2_runtime PROPERTIES
      COMPILE_OPTIONS "${ARGN}" SKIP_PRECOMPILE_HEADERS ON)
    list(APPEND c2g2_kernel_sets ${definition})
  endif()
endmacro()
c2g2_isa_kernels(avx2 C2G2_AVX2_KERNELS -mavx2 -mfma)
c2g2_isa_kernels(avx512 C2G2_AVX512_KERNELS -mavx512f -mfma)
set_source_files_properties(kernels/kernel_set.cpp TARGET_DIRECTORY c2g2_runtime PROPERTIES
  COMPILE_DEFINITIONS "${c2g2_kernel_sets}")
