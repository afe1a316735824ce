c2g2_sources(c2g2_runtime TORCH
  ddim_sampler.cpp
  ddpm_sampler.cpp
  fast_noise_predictor.cpp
  guided_denoiser.cpp
  reverse_step.cpp
  keyframe_pins.cpp
  take_generator.cpp
  window_sampler.cpp
  rolling_window.cpp
  kernels/aligned_buffer.cpp
  kernels/kernel_set.cpp
  kernels/packed_linear.cpp
  kernels/portable_kernels.cpp
  kernels/thread_team.cpp
)
# The plan and the take's layout are torch-free.
c2g2_sources(c2g2_runtime generation_plan.cpp repaint_regions.cpp take_layout.cpp)
# The kernels include no torch headers (and the torch PCH is built without the
# AVX-512 flags).
set_source_files_properties(
  kernels/aligned_buffer.cpp kernels/kernel_set.cpp kernels/packed_linear.cpp
  kernels/portable_kernels.cpp kernels/thread_team.cpp
  TARGET_DIRECTORY c2g2_runtime PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# Only avx512_kernels.cpp is compiled for AVX-512F (exactly what kernel_set.cpp
# checks the CPU for before selecting it), so the library runs on any x86-64.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx512f C2G2_HAVE_MAVX512F)
if(C2G2_HAVE_MAVX512F)
  target_sources(c2g2_runtime PRIVATE kernels/avx512_kernels.cpp)
  set_source_files_properties(kernels/avx512_kernels.cpp TARGET_DIRECTORY c2g2_runtime PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mfma" SKIP_PRECOMPILE_HEADERS ON)
  set_source_files_properties(kernels/kernel_set.cpp TARGET_DIRECTORY c2g2_runtime PROPERTIES
    COMPILE_DEFINITIONS C2G2_AVX512_KERNELS)
endif()
