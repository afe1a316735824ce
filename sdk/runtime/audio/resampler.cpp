#include "audio/resampler.h"

#include <samplerate.h>

#include <algorithm>

#include "core/error.h"

namespace c2g2 {
namespace {

constexpr long kOutputBlock = 1 << 15;

int converter_type(ResampleQuality quality) {
  switch (quality) {
    case ResampleQuality::kBest: return SRC_SINC_BEST_QUALITY;
    case ResampleQuality::kMedium: return SRC_SINC_MEDIUM_QUALITY;
    case ResampleQuality::kFastest: return SRC_SINC_FASTEST;
  }
  return SRC_SINC_BEST_QUALITY;
}

}  // namespace

Resampler::Resampler(double ratio, ResampleQuality quality, std::string label)
    : state_(nullptr), ratio_(ratio), label_(std::move(label)), block_(kOutputBlock) {
  if (!src_is_valid_ratio(ratio))
    fail(ErrorCode::kInvalidArgument, label_ + ": resampling ratio " + std::to_string(ratio) + " is out of range");
  int error = 0;
  state_ = src_new(converter_type(quality), 1, &error);
  if (!state_) fail(ErrorCode::kInternal, label_ + ": cannot create the resampler: " + src_strerror(error));
}

Resampler::~Resampler() { src_delete(state_); }

void Resampler::process(const float* in, int64_t frames, bool last, std::vector<float>& out) {
  // libsamplerate ignores a call whose input pointer is null, even the final
  // flush, which would silently drop the filter's tail.
  static const float kNoInput = 0.0f;
  if (!in) in = &kNoInput;
  SRC_DATA data{};
  data.src_ratio = ratio_;
  // src_process counts in long; feed at most one block of input per call.
  for (;;) {
    const long chunk = static_cast<long>(std::min<int64_t>(frames, kOutputBlock));
    data.end_of_input = last && chunk == frames ? 1 : 0;
    data.data_in = in;
    data.input_frames = chunk;
    data.data_out = block_.data();
    data.output_frames = kOutputBlock;
    if (const int error = src_process(state_, &data))
      fail(ErrorCode::kInternal, label_ + ": resampling failed: " + src_strerror(error));
    out.insert(out.end(), block_.begin(), block_.begin() + data.output_frames_gen);
    in += data.input_frames_used;
    frames -= data.input_frames_used;
    // Done once the input is consumed and, at the end, the tail is drained.
    if (frames == 0 && (!last || data.output_frames_gen == 0)) break;
  }
}

}  // namespace c2g2
