#include "retarget/body_correction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace c2g2 {
namespace {

// Clearance kept between an arm and the body, per torso radius (about 5 mm
// on an adult).
constexpr double kClearancePerTorsoRadius = 0.05;
// The largest turn tried; an arm that no turn up to it clears takes the turn
// that leaves the least overlap.
constexpr double kMaxTurnRad = 1.75;  // 100°
// How long the arm takes to ease out of the body's way and back.
constexpr double kEaseSeconds = 0.3;
constexpr int kPasses = 3;
constexpr int kBisections = 24;

struct Pose {
  std::vector<glm::dquat> rot;
  std::vector<glm::dvec3> pos;
};

Pose pose_at(const CharacterSkeleton& sk, const RetargetResult& r, int64_t f) {
  const size_t row = size_t(f) * size_t(r.joints);
  const std::vector<glm::dquat> local(r.rotations.begin() + std::ptrdiff_t(row),
                                      r.rotations.begin() + std::ptrdiff_t(row + size_t(r.joints)));
  const std::vector<glm::dvec3> t(r.translations.begin() + std::ptrdiff_t(row),
                                  r.translations.begin() + std::ptrdiff_t(row + size_t(r.joints)));
  Pose p;
  sk.forward_kinematics(local, p.rot, p.pos, &t);
  return p;
}

// What an arm keeps out of: the torso and the head, and for the correction
// also the other arm's upper arm and forearm (hands may meet).
std::vector<PlacedCapsule> obstacles_for(const BodyCapsules& body, int side, const Pose& p, bool other_arm) {
  std::vector<PlacedCapsule> out;
  for (const Capsule& c : body.torso) out.push_back(place(c, p.rot, p.pos));
  if (body.head) out.push_back(place(*body.head, p.rot, p.pos));
  const ArmCapsules& other = body.arms[1 - side];
  if (other_arm)
    for (const auto* c : {&other.upper, &other.forearm})
      if (*c) out.push_back(place(**c, p.rot, p.pos));
  return out;
}

// The deepest overlap of one arm's forearm and hand with the body, radii grown by `clearance`.
Overlap deepest(const BodyCapsules& body, int side, const Pose& p, double clearance, bool other_arm = true) {
  Overlap worst;
  const ArmCapsules& arm = body.arms[side];
  const std::vector<PlacedCapsule> obstacles = obstacles_for(body, side, p, other_arm);
  for (const auto* c : {&arm.forearm, &arm.hand}) {
    if (!*c) continue;
    PlacedCapsule mover = place(**c, p.rot, p.pos);
    mover.radius += clearance;
    for (const PlacedCapsule& o : obstacles) {
      const Overlap hit = overlap(mover, o);
      if (hit.depth > worst.depth) worst = hit;
    }
  }
  return worst;
}

// The joints an upper arm carries (itself and everything below it).
std::vector<int> carried_by(const CharacterSkeleton& sk, int joint) {
  std::vector<char> below(size_t(sk.joint_count()), 0);
  std::vector<int> out;
  for (int j = 0; j < sk.joint_count(); ++j) {
    const int p = sk.joints[size_t(j)].parent;
    if (j == joint || (p >= 0 && below[size_t(p)])) {
      below[size_t(j)] = 1;
      out.push_back(j);
    }
  }
  return out;
}

// `p` with the arm turned by `turn` (world) about its shoulder joint.
Pose turned(const Pose& p, const std::vector<int>& arm, const glm::dquat& turn) {
  Pose out = p;
  const glm::dvec3 pivot = p.pos[size_t(arm.front())];
  for (int j : arm) {
    out.pos[size_t(j)] = pivot + turn * (p.pos[size_t(j)] - pivot);
    out.rot[size_t(j)] = glm::normalize(turn * p.rot[size_t(j)]);
  }
  return out;
}

// The least turn (axis × angle) that clears the arm in this pose; zero when it is clear.
glm::dvec3 clearing_turn(const BodyCapsules& body, int side, const std::vector<int>& arm, const Pose& p,
                         double clearance) {
  const Overlap hit = deepest(body, side, p, clearance);
  if (hit.depth <= 0.0) return glm::dvec3(0.0);
  const ArmCapsules& a = body.arms[side];
  const PlacedCapsule reach = place(a.hand ? *a.hand : *a.forearm, p.rot, p.pos);
  const glm::dvec3 lever = 0.5 * (reach.a + reach.b) - p.pos[size_t(arm.front())];
  glm::dvec3 axis = glm::cross(lever, hit.push);
  if (glm::length(axis) < 1e-9) return glm::dvec3(0.0);  // pushed straight along the arm: no turn helps
  axis = glm::normalize(axis);
  auto depth_at = [&](double angle) { return deepest(body, side, turned(p, arm, glm::angleAxis(angle, axis)), clearance).depth; };
  if (depth_at(kMaxTurnRad) > 0.0) {
    double best = 0.0, least = hit.depth;
    for (int k = 1; k <= 20; ++k) {
      const double angle = kMaxTurnRad * k / 20.0, d = depth_at(angle);
      if (d < least) least = d, best = angle;
    }
    return best * axis;
  }
  double lo = 0.0, hi = kMaxTurnRad;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (depth_at(mid) > 0.0 ? lo : hi) = mid;
  }
  return hi * axis;
}

glm::dquat rotation_of(const glm::dvec3& v) {
  const double angle = glm::length(v);
  return angle > 1e-12 ? glm::angleAxis(angle, v / angle) : glm::dquat(1, 0, 0, 0);
}

// Spread per-frame turns over the frames around them: each frame takes the
// largest turn within `h` frames, then a Gaussian of the same width evens it
// out, so a frame is never turned less than it needs (when the turns near it
// share an axis) and the arm eases in and out.
std::vector<glm::dvec3> eased(const std::vector<glm::dvec3>& turns, int h) {
  const int64_t n = int64_t(turns.size());
  std::vector<glm::dvec3> widest(turns.size(), glm::dvec3(0.0)), out(turns.size(), glm::dvec3(0.0));
  for (int64_t f = 0; f < n; ++f)
    for (int64_t g = std::max<int64_t>(0, f - h); g <= std::min(n - 1, f + h); ++g)
      if (glm::length(turns[size_t(g)]) > glm::length(widest[size_t(f)])) widest[size_t(f)] = turns[size_t(g)];
  const double sigma = std::max(1.0, h / 2.0);
  for (int64_t f = 0; f < n; ++f) {
    glm::dvec3 sum(0.0);
    double weights = 0.0;
    for (int64_t k = -h; k <= h; ++k) {
      const int64_t g = std::clamp<int64_t>(f + k, 0, n - 1);
      const double w = std::exp(-0.5 * double(k * k) / (sigma * sigma));
      sum += w * widest[size_t(g)];
      weights += w;
    }
    out[size_t(f)] = sum / weights;
  }
  return out;
}

}  // namespace

std::string BodyCorrectionReport::text() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "body: %lld of %lld frames corrected (upper-arm turn max %.1f deg, mean %.1f deg); hands or forearms "
                "in the body on %lld frames before, %lld after (deepest %.4f before, %.4f after)",
                static_cast<long long>(frames_corrected), static_cast<long long>(frames), max_deg, mean_deg,
                static_cast<long long>(frames_overlapping_before), static_cast<long long>(frames_overlapping_after),
                worst_depth_before, worst_depth_after);
  return line;
}

double body_overlap_depth(const CharacterSkeleton& sk, const BodyCapsules& body, const RetargetResult& r, int64_t f) {
  const Pose p = pose_at(sk, r, f);
  double worst = 0.0;
  for (int side = 0; side < 2; ++side) worst = std::max(worst, deepest(body, side, p, 0.0, false).depth);
  return worst;
}

BodyCorrectionReport correct_body_overlaps(const CharacterSkeleton& sk, const BodyCapsules& body, RetargetResult& r) {
  BodyCorrectionReport report;
  report.frames = r.frames;
  for (int64_t f = 0; f < r.frames; ++f) {
    const double depth = body_overlap_depth(sk, body, r, f);
    report.worst_depth_before = std::max(report.worst_depth_before, depth);
    report.frames_overlapping_before += depth > 0.0;
  }
  const double clearance = body.torso.empty() ? 0.0 : kClearancePerTorsoRadius * body.torso.front().radius;
  const int h = std::max(1, int(std::lround(kEaseSeconds * r.fps)));
  std::vector<double> turned_by(size_t(r.frames), 0.0);
  for (int side = 0; side < 2; ++side) {
    const ArmCapsules& arm = body.arms[side];
    if (!arm.upper || !(arm.forearm || arm.hand) || !r.rotation_animated[size_t(arm.upper->joint)]) continue;
    const std::vector<int> chain = carried_by(sk, arm.upper->joint);
    const int parent = sk.joints[size_t(arm.upper->joint)].parent;
    std::vector<glm::dvec3> total(size_t(r.frames), glm::dvec3(0.0));
    // Eased passes, then one that turns each frame still in the body by what
    // it needs alone (turns of neighbouring frames about other axes can
    // partly cancel when eased together).
    for (int pass = 0; pass <= kPasses; ++pass) {
      const bool last = pass == kPasses;
      std::vector<glm::dvec3> turns(size_t(r.frames), glm::dvec3(0.0));
      std::vector<Pose> poses(size_t(r.frames));
      bool any = false;
      for (int64_t f = 0; f < r.frames; ++f) {
        poses[size_t(f)] = pose_at(sk, r, f);
        turns[size_t(f)] = clearing_turn(body, side, chain, poses[size_t(f)], pass == 0 ? clearance : 0.5 * clearance);
        any = any || glm::length(turns[size_t(f)]) > 0.0;
      }
      if (!any) break;
      const std::vector<glm::dvec3> smooth = last ? turns : eased(turns, h);
      for (int64_t f = 0; f < r.frames; ++f) {
        if (glm::length(smooth[size_t(f)]) < 1e-9) continue;
        const Pose& p = poses[size_t(f)];
        const glm::dquat world = rotation_of(smooth[size_t(f)]) * p.rot[size_t(arm.upper->joint)];
        const glm::dquat above = parent >= 0 ? p.rot[size_t(parent)] : sk.root_parent_rotation;
        r.rotations[size_t(f) * size_t(r.joints) + size_t(arm.upper->joint)] = glm::normalize(glm::inverse(above) * world);
        total[size_t(f)] += smooth[size_t(f)];
      }
    }
    for (int64_t f = 0; f < r.frames; ++f) turned_by[size_t(f)] = std::max(turned_by[size_t(f)], glm::length(total[size_t(f)]));
  }
  double sum = 0.0;
  for (int64_t f = 0; f < r.frames; ++f) {
    const double deg = glm::degrees(turned_by[size_t(f)]);
    const double depth = body_overlap_depth(sk, body, r, f);
    report.worst_depth_after = std::max(report.worst_depth_after, depth);
    report.frames_overlapping_after += depth > 0.0;
    if (deg <= 0.01) continue;
    ++report.frames_corrected;
    report.max_deg = std::max(report.max_deg, deg);
    sum += deg;
  }
  report.mean_deg = report.frames_corrected ? sum / double(report.frames_corrected) : 0.0;
  return report;
}

}  // namespace c2g2
