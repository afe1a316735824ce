#include "dataset/mean_dir_vec.h"

#include <cmath>

#include "core/error.h"
#include "motion/dir_vec.h"

namespace c2g2 {

const char* mean_dir_vec_source_name(MeanDirVecSource source) {
  return source == MeanDirVecSource::kOfficial ? "official" : "computed";
}

std::optional<MeanDirVecSource> find_mean_dir_vec_source(const std::string& name) {
  if (name == "official") return MeanDirVecSource::kOfficial;
  if (name == "computed") return MeanDirVecSource::kComputed;
  return std::nullopt;
}

MeanDirVecAccumulator::MeanDirVecAccumulator(const SkeletonSpec& spec)
    : spec_(&spec), sum_(size_t(spec.dir_vec_width()), 0.0) {}

void MeanDirVecAccumulator::add_real(const float* dirs, int64_t frames) {
  const size_t width = sum_.size();
  std::vector<float> unit(dirs, dirs + size_t(frames) * width);
  normalise_bones(*spec_, unit.data(), frames);
  for (size_t i = 0; i < unit.size(); ++i) sum_[i % width] += unit[i];
  frames_ += frames;
}

std::vector<float> MeanDirVecAccumulator::mean() const {
  if (frames_ == 0) fail(ErrorCode::kInvalidArgument, "mean_dir_vec: no clips to average (every window was filtered)");
  std::vector<float> out(sum_.size());
  for (size_t i = 0; i < sum_.size(); ++i) out[i] = static_cast<float>(sum_[i] / double(frames_));
  return out;
}

void check_mean_dir_vec(const std::vector<float>& mean, const SkeletonSpec& spec, const std::string& label) {
  if (mean.size() != size_t(spec.dir_vec_width()))
    fail(ErrorCode::kInvalidArgument, label + ": the mean pose has " + std::to_string(mean.size()) +
                                          " values; skeleton " + spec.name + " needs " +
                                          std::to_string(spec.dir_vec_width()));
  for (size_t i = 0; i < mean.size(); ++i)
    if (!std::isfinite(mean[i]))
      fail(ErrorCode::kInvalidArgument, label + ": the mean pose's value " + std::to_string(i) + " is not finite");
}

}  // namespace c2g2
