target_sources(c2g2_engine PRIVATE
  ddpm_sampler.cpp
  guided_denoiser.cpp
)
