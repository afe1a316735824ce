#include "training/trained_pack.h"

#include <cmath>

#include "core/error.h"

namespace c2g2 {

void place_pack(model::ModelPack& pack, const TrainingPlacement& placement) {
  place_module(*pack.vqvae, placement);
  place_module(*pack.ldm, placement);
  if (pack.srd) place_module(*pack.srd, placement);
}

void write_trained_pack(model::ModelPack& pack, TrainingStage stage, const nlohmann::json& summary,
                        const std::string& out_dir) {
  place_pack(pack, TrainingPlacement{});
  nlohmann::json& provenance = pack.manifest.provenance;
  if (!provenance.is_object()) provenance = nlohmann::json::object();
  provenance["training"][training_stage_name(stage)] = summary;
  pack.vqvae->eval();
  pack.ldm->eval();
  if (pack.srd) pack.srd->eval();
  model::save_model_pack(pack, out_dir);
}

void require_same_mean_pose(const std::vector<float>& a, const std::vector<float>& b, const std::string& what) {
  if (a.size() != b.size()) fail(ErrorCode::kInvalidArgument, what + ": different skeletons");
  for (size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-5f)
      fail(ErrorCode::kInvalidArgument, what + ": different mean poses, so different model spaces");
}

}  // namespace c2g2
