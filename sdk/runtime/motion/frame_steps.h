// How far a motion turns from one frame to the next: for each pair of
// consecutive frames, the angle each bone's direction turns through (the
// change of its parent joint's rotation, twist aside), averaged over the
// bones, in degrees. The streaming report compares the steps where computed
// pieces join with the steps of the same speech generated offline.
#pragma once

#include <cstdint>
#include <vector>

namespace c2g2 {

// frames × pose_dim direction vectors; frames − 1 steps (none for < 2 frames).
std::vector<double> frame_step_degrees(const float* dirs, int64_t frames, int64_t pose_dim);

}  // namespace c2g2
