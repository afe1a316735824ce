target_sources(c2g2_engine PRIVATE
  ddim_sampler.cpp
  ddpm_sampler.cpp
  fast_noise_predictor.cpp
  guided_denoiser.cpp
  take_generator.cpp
  take_layout.cpp
  window_sampler.cpp
  kernels/aligned_buffer.cpp
  kernels/avx512_kernels.cpp
  kernels/kernel_set.cpp
  kernels/packed_linear.cpp
  kernels/portable_kernels.cpp
  kernels/thread_team.cpp
)
# The kernels include no torch headers; the AVX-512 ones are compiled for
# AVX-512 and only selected at run time when the CPU has it.
set_source_files_properties(
  kernels/aligned_buffer.cpp kernels/avx512_kernels.cpp kernels/kernel_set.cpp kernels/packed_linear.cpp
  kernels/portable_kernels.cpp kernels/thread_team.cpp
  TARGET_DIRECTORY c2g2_engine PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
set_source_files_properties(kernels/avx512_kernels.cpp TARGET_DIRECTORY c2g2_engine PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mfma")
