// The mean of unit direction vectors that a clip dataset subtracts (model
// space, reference spec §2.3). C2G2 trains TED data with the official
// constant; a dataset of other captures may use its own mean instead.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/skeleton.h"

namespace c2g2 {

enum class MeanDirVecSource { kOfficial, kComputed };
const char* mean_dir_vec_source_name(MeanDirVecSource source);  // "official" | "computed"
std::optional<MeanDirVecSource> find_mean_dir_vec_source(const std::string& name);

// Per-bone arithmetic mean of unit vectors over every frame added. Like the
// official constant it is not renormalised: bones that swing widely average
// to shorter vectors.
class MeanDirVecAccumulator {
 public:
  explicit MeanDirVecAccumulator(const SkeletonSpec& spec);
  // Real-length (or unit) vectors, frames × bones × 3; normalised here.
  void add_real(const float* dirs, int64_t frames);
  int64_t frames() const { return frames_; }
  // bones × 3; throws kInvalidArgument when nothing was added.
  std::vector<float> mean() const;

 private:
  const SkeletonSpec* spec_;
  std::vector<double> sum_;
  int64_t frames_ = 0;
};

// A mean taken from elsewhere (another dataset, a model pack) must fit
// `spec`: bones × 3 finite values. Throws kInvalidArgument naming `label`.
void check_mean_dir_vec(const std::vector<float>& mean, const SkeletonSpec& spec, const std::string& label);

}  // namespace c2g2
