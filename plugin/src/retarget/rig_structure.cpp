#include "retarget/rig_structure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace c2g2 {
namespace {

using B = HumanoidBone;
using glm::dvec3;

std::string printed(const char* format, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

double sq(double x) { return x * x; }

dvec3 flat(const dvec3& v, const dvec3& axis) { return v - glm::dot(v, axis) * axis; }

// The rest pose as a tree (joints come parents first).
struct Tree {
  int n = 0;
  std::vector<int> parent, depth;
  std::vector<std::vector<int>> children;
  std::vector<dvec3> pos;
  double extent = 0.0;  // diagonal of the joints' bounding box
  const std::vector<char>& helper;

  Tree(const CharacterSkeleton& s, const std::vector<char>& helper_names) : helper(helper_names) {
    n = s.joint_count();
    std::vector<glm::dquat> rot;
    s.rest_pose(rot, pos);
    parent.assign(size_t(n), -1);
    depth.assign(size_t(n), 0);
    children.resize(size_t(n));
    dvec3 lo(1e300), hi(-1e300);
    for (int j = 0; j < n; ++j) {
      parent[size_t(j)] = s.joints[size_t(j)].parent;
      if (parent[size_t(j)] >= 0) {
        children[size_t(parent[size_t(j)])].push_back(j);
        depth[size_t(j)] = depth[size_t(parent[size_t(j)])] + 1;
      }
      lo = glm::min(lo, pos[size_t(j)]);
      hi = glm::max(hi, pos[size_t(j)]);
    }
    extent = n ? glm::length(hi - lo) : 0.0;
  }
  const dvec3& at(int j) const { return pos[size_t(j)]; }
  int up(int j) const { return parent[size_t(j)]; }
  const std::vector<int>& kids(int j) const { return children[size_t(j)]; }
  bool is_helper(int j) const { return !helper.empty() && helper[size_t(j)]; }
  double dist(int a, int b) const { return glm::length(at(a) - at(b)); }
  bool under(int root, int j) const {
    for (; j >= 0; j = up(j))
      if (j == root) return true;
    return false;
  }
  std::vector<int> subtree(int root) const {
    std::vector<int> out;
    for (int j = root; j < n; ++j)
      if (under(root, j)) out.push_back(j);
    return out;
  }
  std::vector<int> leaves(int root) const {
    std::vector<int> out;
    for (int j : subtree(root))
      if (kids(j).empty()) out.push_back(j);
    return out;
  }
  int lca(int a, int b) const {
    while (depth[size_t(a)] > depth[size_t(b)]) a = up(a);
    while (depth[size_t(b)] > depth[size_t(a)]) b = up(b);
    while (a != b && a >= 0 && b >= 0) {
      a = up(a);
      b = up(b);
    }
    return a == b ? a : -1;
  }
  // top .. bottom, both included; empty when bottom is not under top.
  std::vector<int> path(int top, int bottom) const {
    std::vector<int> out;
    for (int j = bottom; j >= 0; j = up(j)) {
      out.push_back(j);
      if (j == top) {
        std::reverse(out.begin(), out.end());
        return out;
      }
    }
    return {};
  }
  // The joint of root's subtree farthest from p, and its distance.
  double farthest(int root, const dvec3& p, int* which = nullptr) const {
    double best = -1.0;
    for (int j : subtree(root)) {
      const double d = glm::length(at(j) - p);
      if (d > best) {
        best = d;
        if (which) *which = j;
      }
    }
    return best;
  }
  // Highest point of root's subtree along `axis`, above p.
  double highest(int root, const dvec3& p, const dvec3& axis) const {
    double best = -1e300;
    for (int j : subtree(root)) best = std::max(best, glm::dot(at(j) - p, axis));
    return best;
  }
  dvec3 centroid(const std::vector<int>& joints) const {
    dvec3 c(0.0);
    for (int j : joints) c += at(j);
    return joints.empty() ? c : c / double(joints.size());
  }
};

// Two sibling subtrees of the same shape and size, mirrored about their parent.
struct Pair {
  int a = -1, b = -1, parent = -1;
  double reach = 0.0;
};

std::vector<Pair> mirrored_pairs(const Tree& t) {
  // Per joint of three or more: its subtree's size, reach from its parent and centroid.
  std::vector<size_t> size(size_t(t.n), 1);
  for (int j = t.n - 1; j >= 0; --j)
    if (t.up(j) >= 0) size[size_t(t.up(j))] += size[size_t(j)];
  std::vector<double> reach(size_t(t.n), 0.0);
  std::vector<dvec3> centre(size_t(t.n), dvec3(0.0));
  for (int j = 0; j < t.n; ++j)
    if (t.up(j) >= 0 && size[size_t(j)] >= 3) {
      const std::vector<int> sub = t.subtree(j);
      reach[size_t(j)] = t.farthest(j, t.at(t.up(j)));
      centre[size_t(j)] = t.centroid(sub);
    }
  std::vector<Pair> out;
  for (int p = 0; p < t.n; ++p) {
    std::vector<int> ch;
    for (int c : t.kids(p))
      if (size[size_t(c)] >= 3) ch.push_back(c);
    for (size_t i = 0; i < ch.size(); ++i)
      for (size_t k = i + 1; k < ch.size(); ++k) {
        const size_t na = size[size_t(ch[i])], nb = size[size_t(ch[k])];
        if (double(std::min(na, nb)) < 0.7 * double(std::max(na, nb))) continue;
        const double ra = reach[size_t(ch[i])], rb = reach[size_t(ch[k])], r = std::max(ra, rb);
        if (r < 0.15 * t.extent || std::abs(ra - rb) > 0.15 * r) continue;
        const dvec3 ca = centre[size_t(ch[i])], cb = centre[size_t(ch[k])];
        if (std::abs(glm::length(ca - t.at(p)) - glm::length(cb - t.at(p))) > 0.1 * r || glm::length(ca - cb) < 0.05 * r)
          continue;
        out.push_back({ch[i], ch[k], p, r});
      }
  }
  std::stable_sort(out.begin(), out.end(), [](const Pair& x, const Pair& y) { return x.reach > y.reach; });
  if (out.size() > 8) out.resize(8);
  return out;
}

struct Body {
  Pair arms, legs;
  bool has_legs = false;
  int hips = -1, top = -1, neck_root = -1;  // top: where the arms branch
  dvec3 up{0.0};
};

// The child of `top` that leads to the head: not an arm, not towards the
// hips, reaching highest along `up` (any direction when `up` is zero).
int head_child(const Tree& t, int top, const Pair& arms, int hips, const dvec3& up) {
  int best = -1;
  double best_h = -1e300;
  for (int c : t.kids(top)) {
    if (c == arms.a || c == arms.b || (hips >= 0 && t.under(c, hips))) continue;
    const double h = glm::length(up) > 0 ? t.highest(c, t.at(top), up) : t.farthest(c, t.at(top));
    if (h > best_h) {
      best_h = h;
      best = c;
    }
  }
  return best_h > 0.03 * t.extent ? best : -1;
}

bool choose_body(const Tree& t, const std::vector<Pair>& pairs, Body& out) {
  double best = -1.0;
  for (const Pair& arms : pairs) {
    for (int li = -1; li < int(pairs.size()); ++li) {
      const Pair* legs = li >= 0 ? &pairs[size_t(li)] : nullptr;
      if (legs == &arms) continue;
      const int top = arms.parent;
      int hips = -1;
      dvec3 up(0.0);
      if (legs) {
        bool apart = true;
        for (int a : {arms.a, arms.b})
          for (int l : {legs->a, legs->b})
            if (t.under(a, l) || t.under(l, a) || t.under(l, top) || t.under(a, legs->parent)) apart = false;
        if (!apart) continue;
        hips = t.lca(legs->parent, top);
        if (hips < 0) continue;
        up = t.at(top) - t.at(legs->parent);
      } else {
        const int c = head_child(t, top, arms, -1, dvec3(0.0));
        if (c < 0) continue;
        int far = c;
        t.farthest(c, t.at(top), &far);
        up = t.at(far) - t.at(top);
        hips = top;
        while (t.up(hips) >= 0) hips = t.up(hips);
      }
      if (glm::length(up) < 0.05 * t.extent) continue;
      up = glm::normalize(up);
      bool fits = true;
      if (legs)  // legs hang down from where they branch
        for (int r : {legs->a, legs->b}) {
          int far = r;
          const double d = t.farthest(r, t.at(legs->parent), &far);
          if (glm::dot(t.at(far) - t.at(legs->parent), up) > -0.5 * d) fits = false;
        }
      dvec3 ends[2];
      for (int k = 0; k < 2; ++k) {  // arms reach out rather than straight up or down
        const int r = k ? arms.b : arms.a;
        int far = r;
        const double d = t.farthest(r, t.at(top), &far);
        ends[k] = t.at(far);
        if (std::abs(glm::dot(t.at(far) - t.at(top), up)) > 0.85 * d) fits = false;
      }
      if (!fits) continue;
      const double score = arms.reach + glm::length(ends[0] - ends[1]) + (legs ? legs->reach + t.extent : 0.0);
      if (score > best) {
        best = score;
        out.arms = arms;
        out.has_legs = legs != nullptr;
        if (legs) out.legs = *legs;
        out.hips = hips;
        out.top = top;
        out.up = up;
      }
    }
  }
  return best >= 0;
}

struct Arm {
  bool ok = false;
  int root = -1, shoulder = -1, upper = -1, lower = -1, hand = -1;
  bool folded = false;
  std::vector<std::vector<int>> fingers;  // thumb first, then across the palm from the thumb
  bool has_thumb = false;
  int stubs = 0, extra_fingers = 0, metacarpals = 0;
  double cost = 0.0, ratio = 0.0;
  dvec3 thumb_offset{0.0};  // thumb from the other fingers, off the hand's axis: points forward
  std::string hand_why;
};

void find_fingers(const Tree& t, Arm& arm) {
  const int h = arm.hand;
  std::vector<std::vector<int>> paths;
  for (int l : t.leaves(h))
    if (l != h) {
      std::vector<int> p = t.path(h, l);
      p.erase(p.begin());
      paths.push_back(p);
    }
  std::vector<std::vector<int>> own;
  for (size_t i = 0; i < paths.size(); ++i) {
    size_t shared = 0;  // leading joints another finger shares (a carpal or palm joint)
    for (size_t j = 0; j < paths.size(); ++j) {
      if (j == i) continue;
      size_t m = 0;
      while (m < paths[i].size() && m < paths[j].size() && paths[i][m] == paths[j][m]) ++m;
      shared = std::max(shared, m);
    }
    std::vector<int> o(paths[i].begin() + std::ptrdiff_t(shared), paths[i].end());
    if (o.size() >= 2) own.push_back(o);
    else ++arm.stubs;
  }
  if (own.empty()) return;
  const dvec3 hp = t.at(h);
  // A metacarpal: a first joint at the wrist, well short of the knuckle.
  for (auto& o : own)
    if (o.size() >= 4 && t.dist(h, o[0]) < 0.45 * t.dist(h, o[1])) {
      o.erase(o.begin());
      ++arm.metacarpals;
    }
  std::vector<int> bases;
  for (const auto& o : own) bases.push_back(o[0]);
  const dvec3 cb = t.centroid(bases);
  // No hand joint: the fingers hang under the forearm's joint, a forearm's length away.
  if (own.size() >= 2 && t.dist(h, arm.root) > 0 && glm::length(cb - hp) >= 0.3 * t.dist(h, arm.root)) arm.folded = true;
  if (own.size() < 2 || glm::length(cb - hp) < 1e-9) {
    arm.fingers = own;
    return;
  }
  const dvec3 axis = glm::normalize(cb - hp);
  const size_t n = own.size();
  std::vector<double> along(n);
  std::vector<dvec3> dir(n);
  double palm = 0.0;
  for (size_t i = 0; i < n; ++i) {
    along[i] = glm::dot(t.at(own[i][0]) - hp, axis);
    const dvec3 d = t.at(own[i].back()) - t.at(own[i][0]);
    dir[i] = glm::length(d) > 1e-12 ? glm::normalize(d) : axis;
    palm += along[i] / double(n);
  }
  // The thumb: its base nearest the wrist, and it points away from the others.
  size_t thumb = 0;
  double best = -1e300;
  for (size_t i = 0; i < n; ++i) {
    double others = 0.0;
    dvec3 others_dir(0.0);
    for (size_t j = 0; j < n; ++j)
      if (j != i) {
        others += along[j] / double(n - 1);
        others_dir += dir[j];
      }
    const double score = (others - along[i]) / std::max(std::abs(palm), 1e-9) +
                         (1.0 - glm::dot(dir[i], glm::length(others_dir) > 1e-12 ? glm::normalize(others_dir) : axis));
    if (score > best) {
      best = score;
      thumb = i;
    }
  }
  arm.has_thumb = true;
  const dvec3 thumb_base = t.at(own[thumb][0]);
  const dvec3 across = flat(thumb_base - hp, axis);
  std::vector<size_t> rest;
  std::vector<int> rest_bases;
  for (size_t i = 0; i < n; ++i)
    if (i != thumb) {
      rest.push_back(i);
      rest_bases.push_back(own[i][0]);
    }
  auto lateral = [&](size_t i) { return glm::dot(t.centroid(own[i]) - hp, across); };
  std::stable_sort(rest.begin(), rest.end(), [&](size_t a, size_t b) { return lateral(a) > lateral(b); });
  arm.thumb_offset = flat(t.centroid(own[thumb]) - t.centroid(rest_bases), axis);
  arm.fingers.push_back(own[thumb]);
  for (size_t i : rest) arm.fingers.push_back(own[i]);
}

Arm analyse_arm(const Tree& t, int root) {
  Arm arm;
  arm.root = root;
  const double reach = t.farthest(root, t.at(root));
  std::vector<int> far;
  for (int l : t.leaves(root))
    if (t.dist(l, root) >= 0.75 * reach) far.push_back(l);
  if (far.empty()) return arm;
  int h = far[0];
  for (int l : far) h = t.lca(h, l);
  if (far.size() == 1) {
    const int p = t.up(h);
    // A single end: the hand itself, or the hand's end marker when it is short.
    if (h != root && p != root && p >= 0 && t.up(p) >= 0 && t.dist(p, h) < 0.8 * t.dist(t.up(p), p)) h = p;
  }
  if (h < 0 || !t.under(root, h)) return arm;
  arm.hand = h;
  find_fingers(t, arm);
  const std::vector<int> path = t.path(root, h);
  const int k = int(path.size()) - 1;
  std::vector<double> cum(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) cum[i] = cum[i - 1] + t.dist(path[i - 1], path[i]);
  std::vector<int> bases;
  for (const auto& f : arm.fingers) bases.push_back(f[0]);
  double folded_forearm = 1e300;  // to the nearest finger base
  for (int b : bases) folded_forearm = std::min(folded_forearm, t.dist(b, h));
  double best = 1e300;
  auto consider = [&](int u, int l, double forearm) {
    if (t.is_helper(path[size_t(u)]) || t.is_helper(path[size_t(l)])) return;
    const double upper = cum[size_t(l)] - cum[size_t(u)];
    if (upper <= 1e-9 || forearm <= 1e-9) return;
    double c = sq(std::log(forearm / upper / 0.9));
    c += u > 0 ? 0.5 * sq(std::log(std::max(cum[size_t(u)], 1e-9) / upper / 0.46)) : 0.1;
    if (c < best) {
      best = c;
      arm.upper = path[size_t(u)];
      arm.lower = path[size_t(l)];
      arm.shoulder = u > 0 ? path[0] : -1;
      arm.ratio = forearm / upper;
    }
  };
  if (arm.folded) {
    for (int u = 0; u < k; ++u) consider(u, k, folded_forearm);
  } else {
    for (int u = 0; u + 1 < k; ++u)
      for (int l = u + 1; l < k; ++l) consider(u, l, cum[size_t(k)] - cum[size_t(l)]);
  }
  if (best == 1e300) return arm;
  arm.cost = best;
  arm.ok = true;
  const size_t fingers = arm.fingers.size();
  arm.hand_why = arm.folded ? "no hand joint: the " + std::to_string(fingers) +
                                  " finger chains hang directly under the forearm, so the hand is the forearm's joint"
                 : fingers ? "the joint above the " + std::to_string(fingers) + " finger chains"
                           : "the end of the arm chain (no finger chains)";
  return arm;
}

struct Leg {
  bool ok = false;
  int upper = -1, lower = -1, foot = -1, toes = -1;
  dvec3 toe_offset{0.0};  // the far end from the leg's root, off the up axis: points forward
};

Leg analyse_leg(const Tree& t, int root, const dvec3& up) {
  Leg leg;
  std::vector<int> path = {root};
  for (int j = root; !t.kids(j).empty();) {
    int next = -1;
    double best = -1.0;
    for (int c : t.kids(j)) {
      const double d = t.farthest(c, t.at(root));
      if (d > best) {
        best = d;
        next = c;
      }
    }
    path.push_back(next);
    j = next;
  }
  leg.toe_offset = flat(t.at(path.back()) - t.at(root), up);
  double lo = 1e300;
  for (int j : path) lo = std::min(lo, glm::dot(t.at(j), up));
  const double top = glm::dot(t.at(root), up) - lo;
  int ankle = -1;
  for (size_t i = 2; i < path.size() && ankle < 0; ++i)
    if (glm::dot(t.at(path[i]), up) - lo <= 0.2 * top) ankle = int(i);
  if (ankle < 0) return leg;
  double best = 1e300;
  for (int u = 0; u + 1 < ankle; ++u)
    for (int k = u + 1; k < ankle; ++k) {
      if (t.is_helper(path[size_t(u)]) || t.is_helper(path[size_t(k)])) continue;
      const dvec3 thigh = t.at(path[size_t(k)]) - t.at(path[size_t(u)]), shin = t.at(path[size_t(ankle)]) - t.at(path[size_t(k)]);
      if (glm::length(thigh) < 1e-9 || glm::length(shin) < 1e-9) continue;
      const double bend = std::acos(std::clamp(glm::dot(glm::normalize(thigh), glm::normalize(shin)), -1.0, 1.0)) * 180.0 / M_PI;
      // Thigh and shin about as long, in line, and taking up the leg from its top.
      const double above = t.dist(path[0], path[size_t(u)]) / std::max(t.dist(path[0], path[size_t(ankle)]), 1e-9);
      const double c = sq(std::log(glm::length(shin) / glm::length(thigh))) + sq(bend / 15.0) + (u > 0 ? 0.05 + 0.5 * above : 0.0);
      if (c < best) {
        best = c;
        leg.upper = path[size_t(u)];
        leg.lower = path[size_t(k)];
      }
    }
  if (best == 1e300) return leg;
  leg.foot = path[size_t(ankle)];
  if (size_t(ankle) + 1 < path.size()) leg.toes = path[size_t(ankle) + 1];
  leg.ok = true;
  return leg;
}

void mark(const Tree& t, std::vector<RigPart>& part, int root, RigPart p) {
  if (root < 0) return;
  for (int j : t.subtree(root)) part[size_t(j)] = p;
}

}  // namespace

void RigStructure::swap_sides() {
  for (int b = 0; b < kHumanoidBoneCount; ++b) {
    const auto bone = static_cast<B>(b);
    if (!is_left_bone(bone)) continue;
    const size_t m = size_t(mirrored_bone(bone));
    std::swap(joint[size_t(b)], joint[m]);
    std::swap(why[size_t(b)], why[m]);
  }
  for (RigPart& p : part) {
    switch (p) {
      case RigPart::kLeftArm: p = RigPart::kRightArm; break;
      case RigPart::kRightArm: p = RigPart::kLeftArm; break;
      case RigPart::kLeftHand: p = RigPart::kRightHand; break;
      case RigPart::kRightHand: p = RigPart::kLeftHand; break;
      case RigPart::kLeftLeg: p = RigPart::kRightLeg; break;
      case RigPart::kRightLeg: p = RigPart::kLeftLeg; break;
      default: break;
    }
  }
  std::swap(hand_folded[0], hand_folded[1]);
}

bool bone_fits_part(HumanoidBone bone, RigPart part) {
  const bool left = is_left_bone(bone);
  const RigPart arm = left ? RigPart::kLeftArm : RigPart::kRightArm, hand = left ? RigPart::kLeftHand : RigPart::kRightHand;
  const RigPart leg = left ? RigPart::kLeftLeg : RigPart::kRightLeg;
  switch (humanoid_bone_info(bone).part) {
    case BodyPart::kTorso: return part == RigPart::kTorso;
    case BodyPart::kHead: return part == RigPart::kHead;
    case BodyPart::kLeg: return part == leg;
    case BodyPart::kArm: return part == arm || (bone == (left ? B::kLeftLowerArm : B::kRightLowerArm) && part == hand);
    case BodyPart::kHand:
      if (bone == B::kLeftHand || bone == B::kRightHand) return part == arm || part == hand;
      return part == hand;
  }
  return false;
}

RigStructure find_rig_structure(const CharacterSkeleton& s, const std::vector<char>& helper) {
  RigStructure out;
  const Tree t(s, helper);
  out.part.assign(size_t(t.n), RigPart::kTorso);
  if (t.n < 5 || t.extent <= 0) {
    out.failure = "too few joints for a humanoid";
    return out;
  }
  Body body;
  if (!choose_body(t, mirrored_pairs(t), body)) {
    out.failure = "no two mirrored arm chains branching from a trunk";
    return out;
  }
  const dvec3 up = body.up;
  Arm arms[2] = {analyse_arm(t, body.arms.a), analyse_arm(t, body.arms.b)};
  if (!arms[0].ok || !arms[1].ok) {
    out.failure = "the arm chains do not divide into upper arm, forearm and hand";
    return out;
  }
  Leg legs[2];
  if (body.has_legs) legs[0] = analyse_leg(t, body.legs.a, up), legs[1] = analyse_leg(t, body.legs.b, up);
  const bool legs_ok = body.has_legs && legs[0].ok && legs[1].ok;
  double quality = 1.0;
  if (!body.has_legs) {
    quality -= 0.15;
    out.notes.push_back("no leg chains: the hips are the root of the spine");
  } else if (!legs_ok) {
    quality -= 0.1;
    out.notes.push_back("the leg chains do not divide into thigh, shin and foot; legs left out");
  }

  // Which way the character faces: toes, else thumbs, else face joints.
  dvec3 forward(0.0);
  std::string facing;
  if (legs_ok) {
    const dvec3 toes = 0.5 * (legs[0].toe_offset + legs[1].toe_offset);
    if (glm::length(toes) >= 0.05 * body.legs.reach) forward = toes, facing = "the toes";
  }
  if (glm::length(forward) == 0.0 && arms[0].has_thumb && arms[1].has_thumb) {
    const dvec3 thumbs = flat(arms[0].thumb_offset + arms[1].thumb_offset, up);
    if (glm::length(thumbs) >= 0.005 * t.extent) forward = thumbs, facing = "the thumbs", quality -= 0.05;
  }
  const int neck_root = head_child(t, body.top, body.arms, body.has_legs ? body.hips : -1, up);
  if (glm::length(forward) == 0.0 && neck_root >= 0) {
    // Eyes and jaw sit in front of the joint they branch from.
    for (int j : t.subtree(neck_root))
      if (t.kids(j).size() >= 2) {
        const dvec3 f = flat(t.centroid(t.kids(j)) - t.at(j), up);
        if (glm::length(f) >= 0.01 * t.extent) forward = f, facing = "the face joints", quality -= 0.1;
        break;
      }
  }
  if (glm::length(forward) == 0.0) {
    forward = flat(std::abs(up.z) > 0.7 ? dvec3(0, -1, 0) : dvec3(0, 0, 1), up);
    facing = std::abs(up.z) > 0.7 ? "the default for z-up scenes (-y)" : "the glTF default (+z)";
    out.sides_from_default_facing = true;
    quality -= 0.25;
  }
  forward = glm::normalize(flat(forward, up));
  const dvec3 left = glm::cross(up, forward);
  out.notes.push_back("up from the hips to where the arms branch; facing from " + facing);

  auto side_of = [&](int root, int from) { return glm::dot(t.centroid(t.subtree(root)) - t.at(from), left); };
  if (side_of(arms[0].root, body.top) < side_of(arms[1].root, body.top)) std::swap(arms[0], arms[1]);
  if (legs_ok && side_of(body.legs.a, body.legs.parent) < side_of(body.legs.b, body.legs.parent)) std::swap(legs[0], legs[1]);

  auto set = [&](B b, int j, const std::string& why) {
    if (j < 0) return;
    out.joint[size_t(b)] = j;
    out.why[size_t(b)] = why;
  };
  set(B::kHips, body.hips, body.has_legs ? "where the two leg chains and the spine branch" : "the root of the spine (no legs)");
  std::vector<int> spine = t.path(body.hips, body.top);
  if (!spine.empty()) spine.erase(spine.begin());
  const std::string chain = "spine chain of " + std::to_string(spine.size()) + " joints from the hips to where the arms branch";
  if (!spine.empty()) set(B::kSpine, spine.front(), "first joint of the " + chain);
  if (spine.size() >= 2) set(B::kChest, spine[1], "second joint of the " + chain);
  if (spine.size() >= 3) set(B::kUpperChest, spine.back(), "top of the " + chain + ", where the arms branch");

  // The neck and head: up from where the arms branch to where the face
  // joints branch, or to the chain's end (less a short end marker).
  if (neck_root >= 0) {
    std::vector<int> path = {neck_root};
    for (int j = neck_root; !t.kids(j).empty();) {
      if (t.kids(j).size() >= 2 && j != neck_root) break;
      int next = -1;
      double best = -1e300;
      for (int c : t.kids(j)) {
        const double h = t.highest(c, t.at(j), up);
        if (h > best) best = h, next = c;
      }
      path.push_back(next);
      j = next;
    }
    const size_t m = path.size();
    int head = path.back();
    std::string why = "top of the neck chain";
    if (t.kids(head).size() >= 2) {
      why = "where the face joints branch above the neck";
    } else if (m >= 2) {
      // A last segment as long as a head (more than half an upper arm) ends at the head's end joint.
      const double upper_arm = 0.5 * (t.dist(arms[0].upper, arms[0].lower) + t.dist(arms[1].upper, arms[1].lower));
      if (t.dist(path[m - 2], path[m - 1]) >= 0.55 * upper_arm)
        head = path[m - 2], why = "below the head's end joint, at the top of the neck chain";
    }
    set(B::kHead, head, why);
    if (head != neck_root) set(B::kNeck, neck_root, "first joint above where the arms branch");
    mark(t, out.part, neck_root, RigPart::kHead);
  } else {
    quality -= 0.2;
    out.notes.push_back("no neck or head chain above where the arms branch");
  }

  const char* finger_names[5] = {"thumb", "index", "middle", "ring", "little"};
  for (int side = 0; side < 2; ++side) {
    const bool is_left = side == 0;
    const Arm& a = arms[side];
    const char* label = is_left ? "left" : "right";
    auto lb = [&](B l) { return is_left ? l : mirrored_bone(l); };
    mark(t, out.part, a.root, is_left ? RigPart::kLeftArm : RigPart::kRightArm);
    mark(t, out.part, a.hand, is_left ? RigPart::kLeftHand : RigPart::kRightHand);
    const std::string ratio = printed("forearm / upper arm length %.2f", a.ratio);
    set(lb(B::kLeftShoulder), a.shoulder, "first joint of the arm chain, before the upper arm");
    set(lb(B::kLeftUpperArm), a.upper, "arm chain by length ratios (" + ratio + ")");
    set(lb(B::kLeftLowerArm), a.lower, "arm chain by length ratios (" + ratio + ")");
    set(lb(B::kLeftHand), a.hand, a.hand_why);
    out.hand_folded[size_t(side)] = a.folded;
    quality -= std::min(0.15, 0.5 * a.cost);
    if (a.folded) {
      quality -= 0.05;
      out.notes.push_back(std::string(label) + " hand: " + a.hand_why);
    }
    if (a.fingers.empty()) {
      quality -= 0.05;
      out.notes.push_back(std::string(label) + " hand: no finger chains, fingers kept at rest");
    }
    if (a.stubs) out.notes.push_back(std::string(label) + " hand: " + std::to_string(a.stubs) + " single-joint ends left out");
    const std::vector<HumanoidBone> fb = finger_bones(is_left);
    const size_t first_other = a.has_thumb ? 1 : 0;
    const size_t others = a.fingers.size() - std::min(a.fingers.size(), first_other);
    // Which of index, middle, ring, little the other fingers are, across the palm.
    std::vector<int> slots = others >= 4 ? std::vector<int>{1, 2, 3, 4}
                             : others == 3 ? std::vector<int>{1, 2, 4}
                             : others == 2 ? std::vector<int>{1, 4}
                                           : std::vector<int>{1};
    if (others > 4) {
      out.notes.push_back(std::string(label) + " hand: " + std::to_string(others - 4) + " finger chains beyond five left out");
      quality -= 0.05;
    }
    for (size_t f = 0; f < a.fingers.size(); ++f) {
      int slot = 0;
      std::string why;
      if (f < first_other) {
        why = "thumb: its base nearest the wrist and it points away from the other fingers";
      } else {
        if (f - first_other >= slots.size()) break;
        slot = slots[f - first_other];
        why = std::string(finger_names[slot]) + " finger: chain " + std::to_string(f - first_other + 1) + " of " +
              std::to_string(others) + (a.has_thumb ? " across the palm from the thumb" : " (no thumb told apart)");
      }
      for (size_t k = 0; k < 3 && k < a.fingers[f].size(); ++k) set(fb[size_t(3 * slot) + k], a.fingers[f][k], why);
    }
    if (a.metacarpals)
      out.notes.push_back(std::string(label) + " hand: " + std::to_string(a.metacarpals) + " finger metacarpals left out");
    if (legs_ok) {
      const Leg& l = legs[side];
      set(lb(B::kLeftUpperLeg), l.upper, "leg chain: thigh and shin by length ratio and straightness");
      set(lb(B::kLeftLowerLeg), l.lower, "leg chain: thigh and shin by length ratio and straightness");
      set(lb(B::kLeftFoot), l.foot, "leg chain: where it comes down to the floor");
      set(lb(B::kLeftToes), l.toes, "leg chain: the joint after the foot");
    }
  }
  if (legs_ok)  // the parts of the legs, by the side each upper leg was given
    for (int side = 0; side < 2; ++side) {
      const int upper = out.joint[size_t(side == 0 ? B::kLeftUpperLeg : B::kRightUpperLeg)];
      const int root = t.under(body.legs.a, upper) ? body.legs.a : body.legs.b;
      mark(t, out.part, root, side == 0 ? RigPart::kLeftLeg : RigPart::kRightLeg);
    }
  const double left_len = t.dist(arms[0].root, arms[0].hand), right_len = t.dist(arms[1].root, arms[1].hand);
  if (std::abs(left_len - right_len) > 0.05 * std::max(left_len, right_len)) {
    quality -= 0.1;
    out.notes.push_back("the arms differ in length by more than 5%");
  }
  out.quality = std::clamp(quality, 0.0, 1.0);
  out.found = true;
  return out;
}

}  // namespace c2g2
