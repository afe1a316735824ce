// One stage of training from files to files: a clip dataset and a recipe in,
// a model pack (or FGD network) out, with the log, recipe copy and
// checkpoint under <out>/training/. Torch-free interface.
#pragma once

#include <string>

#include "sampler/compute_device.h"
#include "training/training_recipe.h"
#include "training/training_run.h"

namespace c2g2 {

struct TrainRequest {
  TrainingStage stage = TrainingStage::kVqVae;
  std::string data_dir;
  std::string recipe_path;
  std::string out_dir;
  std::string from_pack;  // ldm and srd: the pack holding the trained VQ-VAE
  int threads = 0;        // intra-op threads; 0 = every core
  // Where the stage trains. kCuda needs a libtorch built with CUDA and a
  // visible GPU (rank r of a machine takes GPU LOCAL_RANK mod the GPU count);
  // untested on a GPU. Random draws are made on the CPU either way and moved,
  // so a GPU run draws a CPU run's numbers.
  ComputeDevice device = ComputeDevice::kCpu;
  TrainingRunOptions run; // work_dir is set to <out_dir>/training
  // This process's rank of a data-parallel run (world_size 1: alone). Rank 0
  // writes the output directory; every rank needs the data and the recipe.
  DataParallelOptions parallel;
};

struct TrainOutcome {
  TrainingRunReport run;
  std::string work_dir;
  bool result_written = false;  // false when the run stopped early (resume later)
};

TrainOutcome train_stage(const TrainRequest& request);

}  // namespace c2g2
