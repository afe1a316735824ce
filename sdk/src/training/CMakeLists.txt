target_sources(c2g2_core PRIVATE
  training_recipe.cpp
)
target_sources(c2g2_engine PRIVATE
  fgd_trainer.cpp
  ldm_trainer.cpp
  parameter_average.cpp
  quantizer_state.cpp
  srd_trainer.cpp
  train_model.cpp
  trained_pack.cpp
  training_clips.cpp
  training_loop.cpp
  vqvae_trainer.cpp
)
