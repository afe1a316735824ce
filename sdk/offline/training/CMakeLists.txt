# The training loop, recipes, checkpoints and one trainer per stage.
c2g2_sources(c2g2_offline TORCH
  data_parallel.cpp
  fgd_trainer.cpp
  ldm_trainer.cpp
  parameter_average.cpp
  quantizer_state.cpp
  srd_trainer.cpp
  train_model.cpp
  trained_pack.cpp
  training_clips.cpp
  training_loop.cpp
  training_recipe.cpp
  vqvae_trainer.cpp
)
# c10d's ProcessGroupGloo.hpp declares its class only with this set.
set_source_files_properties(data_parallel.cpp TARGET_DIRECTORY c2g2_offline PROPERTIES
  COMPILE_DEFINITIONS USE_C10D_GLOO)
