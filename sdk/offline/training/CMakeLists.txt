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
set(C2G2_C10D_DEFINITIONS USE_C10D_GLOO)
# A CUDA libtorch (torch_cuda) with NCCL: multi-GPU data-parallel training
# talks over c10d's ProcessGroupNCCL (C2G2_HAVE_NCCL). Every libtorch ships
# its header, which declares the class only with USE_C10D_NCCL and needs the
# CUDA headers, so the test compiles a use of it. A CPU libtorch skips this.
if(TARGET torch_cuda)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_INCLUDES ${TORCH_INCLUDE_DIRS})
  set(CMAKE_REQUIRED_DEFINITIONS -DUSE_C10D_NCCL)
  set(CMAKE_REQUIRED_FLAGS -std=c++17)
  check_cxx_source_compiles([[
    #include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
    int main() { return c10d::ProcessGroupNCCL::Options::create() ? 0 : 1; }]] C2G2_HAVE_NCCL)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_DEFINITIONS)
  unset(CMAKE_REQUIRED_FLAGS)
  if(C2G2_HAVE_NCCL)
    list(APPEND C2G2_C10D_DEFINITIONS USE_C10D_NCCL C2G2_HAVE_NCCL)
  endif()
endif()
set_source_files_properties(data_parallel.cpp TARGET_DIRECTORY c2g2_offline PROPERTIES
  COMPILE_DEFINITIONS "${C2G2_C10D_DEFINITIONS}")
