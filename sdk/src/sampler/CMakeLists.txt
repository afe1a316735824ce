target_sources(c2g2_engine PRIVATE
  ddim_sampler.cpp
  ddpm_sampler.cpp
  guided_denoiser.cpp
  take_generator.cpp
  take_layout.cpp
  window_sampler.cpp
)
