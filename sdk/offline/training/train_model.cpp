#include "training/train_model.h"

#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "sampler/generation_plan.h"
#include "training/data_parallel.h"
#include "training/stage_factory.h"
#include "training/trained_pack.h"
#include "training/training_loop.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;
constexpr uint64_t kMaxRecipeBytes = 1 << 20;

nlohmann::json dataset_provenance(const std::string& dir, const ClipDatasetIndex& index) {
  nlohmann::json j;
  j["path"] = fs::path(dir).filename().string();
  j["skeleton"] = index.spec().name;
  j["clips"] = index.split_counts();
  j["speakers"] = index.speakers.size();
  j["source"] = index.provenance;
  return j;
}

std::shared_ptr<model::ModelPack> load_start_pack(const TrainRequest& r, const ClipDatasetIndex& index) {
  if (r.from_pack.empty())
    fail(ErrorCode::kInvalidArgument, std::string("training the ") + training_stage_name(r.stage) +
                                          " stage needs --from PACK, a pack with a trained VQ-VAE");
  auto pack = model::load_model_pack(r.from_pack);
  if (pack->manifest.skeleton != index.spec().name)
    fail(ErrorCode::kInvalidArgument, r.from_pack + ": the pack's skeleton " + pack->manifest.skeleton +
                                          " differs from the dataset's " + index.spec().name);
  require_same_mean_pose(pack->manifest.mean_dir_vec, index.mean_dir_vec,
                         r.from_pack + " (the VQ-VAE was trained on other data than " + r.data_dir + ")");
  return pack;
}

// Earlier stages' logs and recipes travel with the pack they produced.
void carry_history(const std::string& from_pack, const std::string& work_dir) {
  const fs::path from = fs::path(from_pack) / "training";
  std::error_code ec;
  if (from_pack.empty() || !fs::is_directory(from, ec)) return;
  for (const auto& entry : fs::directory_iterator(from, ec)) {
    const std::string name = entry.path().filename().string();
    const bool history = name.size() > 4 && (name.substr(name.size() - 4) == ".csv" || name.find("_recipe") != std::string::npos);
    const fs::path target = fs::path(work_dir) / name;
    if (history && !fs::exists(target, ec)) fs::copy_file(entry.path(), target, ec);
  }
}

}  // namespace

TrainOutcome train_stage(const TrainRequest& r) {
  const TrainingRecipe recipe = read_training_recipe(r.recipe_path);
  if (recipe.stage != r.stage)
    fail(ErrorCode::kInvalidArgument, r.recipe_path + ": the recipe is for the " + training_stage_name(recipe.stage) +
                                          " stage, not " + training_stage_name(r.stage));
  if (r.out_dir.empty()) fail(ErrorCode::kInvalidArgument, "training needs an output directory");
  const ClipDatasetIndex index = read_clip_dataset_index(r.data_dir);
  const int threads = resolved_threads(r.threads);
  torch::set_num_threads(threads);

  const nlohmann::json provenance = dataset_provenance(r.data_dir, index);
  TrainingPlacement placement;
  if (recipe.precision == TrainingPrecision::kFloat64) placement.dtype = torch::kFloat64;
  require_compute_device(r.device, "--device cuda");
  if (r.device == ComputeDevice::kCuda) {
    placement.device = torch::Device(
        torch::kCUDA, static_cast<c10::DeviceIndex>(r.parallel.local_rank % static_cast<int>(torch::cuda::device_count())));
  }
  torch::manual_seed(recipe.seed);  // the initial weights
  std::shared_ptr<model::ModelPack> from;
  std::unique_ptr<StageTrainer> stage;
  switch (r.stage) {
    case TrainingStage::kVqVae: stage = make_vqvae_trainer(recipe, index, provenance, placement); break;
    case TrainingStage::kFgd: stage = make_fgd_trainer(recipe, index, provenance, placement); break;
    case TrainingStage::kLatentDiffusion:
      from = load_start_pack(r, index);
      stage = make_ldm_trainer(recipe, *from, placement);
      break;
    case TrainingStage::kSpeakerDecoder:
      from = load_start_pack(r, index);
      stage = make_srd_trainer(recipe, *from, placement);
      break;
  }

  const auto splits = index.split_counts();
  const TrainingClips train = load_training_clips(r.data_dir, index, "train", stage->needs_audio()).placed(placement);
  TrainingClips validation;
  if (splits.count("val"))
    validation = load_training_clips(r.data_dir, index, "val", stage->needs_audio()).placed(placement);

  require_one_batch(train, recipe, r.data_dir);  // before anything is written

  std::unique_ptr<DataParallelGroup> group;
  if (r.parallel.world_size > 1) {
    if (!stage->supports_data_parallel())
      fail(ErrorCode::kInvalidArgument, std::string("data-parallel training covers the vqvae and ldm stages; train the ") +
                                            training_stage_name(r.stage) + " stage in one process");
    if (recipe.batch_size % r.parallel.world_size != 0)
      fail(ErrorCode::kInvalidArgument, r.recipe_path + ": data-parallel training: the batch_size " +
                                            std::to_string(recipe.batch_size) + " does not divide among " +
                                            std::to_string(r.parallel.world_size) + " ranks");
    group = std::make_unique<DataParallelGroup>(r.parallel);
  }
  const bool lead = r.parallel.rank == 0;

  TrainOutcome outcome;
  outcome.work_dir = (fs::path(r.out_dir) / "training").string();
  TrainingRunOptions run = r.run;
  run.work_dir = outcome.work_dir;
  run.group = group.get();
  try {
    if (lead) {
      std::error_code ec;
      fs::create_directories(outcome.work_dir, ec);
      if (ec) fail(ErrorCode::kIo, outcome.work_dir + ": cannot create directory: " + ec.message());
      carry_history(r.from_pack, outcome.work_dir);
      write_file_atomic(
          (fs::path(outcome.work_dir) / (std::string(training_stage_name(r.stage)) + "_recipe.json")).string(),
          read_file(r.recipe_path, kMaxRecipeBytes));
    }
    outcome.run = run_training(*stage, recipe, train, validation.size() > 0 ? &validation : nullptr, run);
  } catch (const std::exception& e) {
    if (group) group->report_failure(e.what());  // the other ranks name this one
    throw;
  }
  if (!outcome.run.finished || !lead) return outcome;

  nlohmann::json summary;
  summary["recipe"] = recipe.name;
  summary["steps"] = outcome.run.total_steps;
  summary["batch_size"] = recipe.batch_size;
  summary["seed"] = recipe.seed;
  summary["train_clips"] = train.size();
  summary["final_loss"] = outcome.run.final_loss;
  if (outcome.run.validation_loss >= 0.0) summary["validation_loss"] = outcome.run.validation_loss;
  summary["threads"] = threads;
  stage->write_result(r.out_dir, summary);
  outcome.result_written = true;
  return outcome;
}

}  // namespace c2g2
