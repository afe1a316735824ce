#include "sampler/take_layout.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace c2g2::sampler {

int64_t windows_for_frames(int64_t frames) {
  if (frames < kWindowFrames || (frames - kWindowFrames) % kStrideFrames != 0)
    fail(ErrorCode::kInvalidArgument, std::to_string(frames) + " frames is not a take length (34 + 30·k frames)");
  return 1 + (frames - kWindowFrames) / kStrideFrames;
}

int64_t owning_window(int64_t frame, int64_t windows) { return std::min(frame / kStrideFrames, windows - 1); }

}  // namespace c2g2::sampler
