c2g2_sources(c2g2_runtime TORCH
  audio_encoder.cpp
  audio_front_end.cpp
  audio_front_end_kernels.cpp
  bone_length_bound.cpp
  fgd_autoencoder.cpp
  fgd_network.cpp
  latent_diffusion.cpp
  layers.cpp
  noise_predictor.cpp
  model_pack.cpp
  noise_source.cpp
  quantizer.cpp
  speaker_decoder.cpp
  state_dict.cpp
  variance_schedule.cpp
  vqvae.cpp
)
# The front end's loops carry their own AVX-512 clones (whose 64-byte vectors
# never cross a call, so GCC's ABI note does not apply).
set_source_files_properties(audio_front_end_kernels.cpp TARGET_DIRECTORY c2g2_runtime PROPERTIES
  COMPILE_OPTIONS "-O3;-Wno-psabi" SKIP_PRECOMPILE_HEADERS ON)
