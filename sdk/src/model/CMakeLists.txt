target_sources(c2g2_engine PRIVATE
  audio_encoder.cpp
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
