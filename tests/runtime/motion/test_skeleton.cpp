#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <string>

#include "core/error.h"
#include "motion/dir_vec.h"
#include "motion/skeleton.h"

namespace c2g2 {
namespace {

const SkeletonKind kKinds[] = {SkeletonKind::kTedGesture, SkeletonKind::kTedExpressive};

struct Vec3 {
  double x, y, z;
};
Vec3 at(const std::vector<float>& v, int i) { return {v[i * 3], v[i * 3 + 1], v[i * 3 + 2]}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

// +1 when the named axis direction is the positive one.
double sign_of(const char* axis_value, const char* positive) { return std::string(axis_value) == positive ? 1 : -1; }

Vec3 mean_dir(const SkeletonSpec& s, const std::string& parent, const std::string& child) {
  const int p = s.joint_index(parent), c = s.joint_index(child);
  for (int b = 0; b < s.bone_count(); ++b)
    if (s.bones[b].parent == p && s.bones[b].child == c) return at(s.mean_dir_vec, b);
  ADD_FAILURE() << s.name << " has no bone " << parent << " -> " << child;
  return {0, 0, 0};
}

TEST(Skeleton, SizesMatchTheSpec) {
  const SkeletonSpec& ted = skeleton_spec(SkeletonKind::kTedGesture);
  EXPECT_EQ(ted.name, "ted_gesture");
  EXPECT_EQ(ted.joint_count(), 10);
  EXPECT_EQ(ted.bone_count(), 9);
  EXPECT_EQ(ted.dir_vec_width(), 27);
  const SkeletonSpec& expr = skeleton_spec(SkeletonKind::kTedExpressive);
  EXPECT_EQ(expr.name, "ted_expressive");
  EXPECT_EQ(expr.joint_count(), 43);
  EXPECT_EQ(expr.bone_count(), 42);
  EXPECT_EQ(expr.dir_vec_width(), 126);
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    EXPECT_EQ(s.kind, kind);
    EXPECT_EQ(s.mean_dir_vec.size(), size_t(s.dir_vec_width()));
    EXPECT_EQ(s.mean_pose.size(), size_t(3 * s.joint_count()));
  }
}

TEST(Skeleton, LookupsByName) {
  for (SkeletonKind kind : kKinds) {
    EXPECT_EQ(skeleton_kind_from_name(skeleton_spec(kind).name), kind);
    EXPECT_EQ(find_skeleton_kind(skeleton_spec(kind).name), kind);
  }
  EXPECT_FALSE(find_skeleton_kind("TED_EXPRESSIVE").has_value());
  try {
    skeleton_kind_from_name("smplx");
    FAIL() << "unknown skeleton accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("'smplx'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ted_gesture, ted_expressive"), std::string::npos) << e.what();
  }
  // The filter of spec §2.4 uses joints 6/9 (TED) and 6/7 (Expressive) as the wrists.
  EXPECT_EQ(skeleton_spec(SkeletonKind::kTedGesture).joint_index("left_wrist"), 6);
  EXPECT_EQ(skeleton_spec(SkeletonKind::kTedGesture).joint_index("right_wrist"), 9);
  EXPECT_EQ(skeleton_spec(SkeletonKind::kTedExpressive).joint_index("left_wrist"), 6);
  EXPECT_EQ(skeleton_spec(SkeletonKind::kTedExpressive).joint_index("right_wrist"), 7);
  EXPECT_EQ(skeleton_spec(SkeletonKind::kTedExpressive).joint_index("left_ear"), 42);
  EXPECT_THROW(skeleton_spec(SkeletonKind::kTedGesture).joint_index("left_index_1"), Error);
}

TEST(Skeleton, JointNamesAreUniqueSnakeCaseAndPaired) {
  const std::regex snake("[a-z]+(_[a-z0-9]+)*");
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    std::set<std::string> seen;
    for (const std::string& name : s.joint_names) {
      EXPECT_TRUE(std::regex_match(name, snake)) << name;
      EXPECT_TRUE(seen.insert(name).second) << "duplicate " << name;
      for (const auto& [side, other] : {std::pair<std::string, std::string>{"left_", "right_"}, {"right_", "left_"}}) {
        if (name.rfind(side, 0) != 0) continue;
        EXPECT_EQ(std::count(s.joint_names.begin(), s.joint_names.end(), other + name.substr(side.size())), 1)
            << name << " has no twin on the other side";
      }
    }
    EXPECT_EQ(s.joint_names[0], "spine");
    EXPECT_EQ(s.joint_names[1], "neck");
  }
}

TEST(Skeleton, BonesFormATreeInTableOrder) {
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    EXPECT_EQ(s.bones[0].parent, s.joint_index("spine"));
    EXPECT_EQ(s.bones[0].child, s.joint_index("neck"));
    std::vector<bool> placed(s.joint_count(), false);
    placed[0] = true;  // the root
    for (int b = 0; b < s.bone_count(); ++b) {
      const Bone& bone = s.bones[b];
      ASSERT_GE(bone.parent, 0);
      ASSERT_LT(bone.child, s.joint_count());
      EXPECT_TRUE(placed[bone.parent]) << s.name << " bone " << b << ": parent not placed by an earlier bone";
      EXPECT_FALSE(placed[bone.child]) << s.name << " bone " << b << ": child placed twice";
      placed[bone.child] = true;
      EXPECT_GT(bone.length, 0.0f);
      EXPECT_LT(bone.length, 0.5f);
    }
    EXPECT_EQ(std::count(placed.begin(), placed.end(), true), s.joint_count()) << s.name;
  }
}

TEST(Skeleton, LeftAndRightBonesHaveEqualLengths) {
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    int mirrored = 0;
    auto mirror = [&](const std::string& n) {
      if (n.rfind("left_", 0) == 0) return s.joint_index("right_" + n.substr(5));
      if (n.rfind("right_", 0) == 0) return s.joint_index("left_" + n.substr(6));
      return s.joint_index(n);
    };
    for (const Bone& bone : s.bones) {
      const int mp = mirror(s.joint_names[bone.parent]), mc = mirror(s.joint_names[bone.child]);
      if (mc == bone.child) continue;
      const auto twin =
          std::find_if(s.bones.begin(), s.bones.end(), [&](const Bone& o) { return o.parent == mp && o.child == mc; });
      ASSERT_NE(twin, s.bones.end()) << s.name << ": no mirror of bone to " << s.joint_names[bone.child];
      EXPECT_EQ(twin->length, bone.length) << s.joint_names[bone.child];
      ++mirrored;
    }
    EXPECT_EQ(mirrored, kind == SkeletonKind::kTedGesture ? 6 : 40) << s.name;
  }
  // Reference spec §2.1 sums, a transcription check on the lengths.
  double ted = 0, expr = 0;
  for (const Bone& b : skeleton_spec(SkeletonKind::kTedGesture).bones) ted += b.length;
  for (const Bone& b : skeleton_spec(SkeletonKind::kTedExpressive).bones) expr += b.length;
  EXPECT_NEAR(ted, 2.40, 1e-5);
  EXPECT_NEAR(expr, 4.766, 1e-5);
}

TEST(Skeleton, MeanDirectionsAreShorterThanUnit) {
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    for (int b = 0; b < s.bone_count(); ++b) {
      // A mean of unit vectors; the Expressive spine vector is 1.0055 long in
      // the official table (its data were not exactly unit), hence 1.01.
      const double n = norm(at(s.mean_dir_vec, b));
      EXPECT_LE(n, 1.01) << s.name << " bone " << b;
      EXPECT_GE(n, 0.5) << s.name << " bone " << b;  // consistent directions, no stray zeros
    }
  }
}

// The axis convention documented in skeleton.h, checked against the data.
TEST(Skeleton, AxesMatchTheData) {
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    EXPECT_STREQ(s.axes.y, "down");
    const double left = sign_of(s.axes.x, "left"), forward = sign_of(s.axes.z, "forward");
    EXPECT_LT(mean_dir(s, "spine", "neck").y, -0.9) << s.name;  // y down
    EXPECT_GT(left * mean_dir(s, "neck", "left_shoulder").x, 0.9) << s.name;
    EXPECT_LT(left * mean_dir(s, "neck", "right_shoulder").x, -0.85) << s.name;
    // Gesturing forearms are in front of the body.
    EXPECT_GT(forward * mean_dir(s, "left_elbow", "left_wrist").z, 0.7) << s.name;
    EXPECT_GT(forward * mean_dir(s, "right_elbow", "right_wrist").z, 0.7) << s.name;
    EXPECT_GT(forward * mean_dir(s, "neck", "nose").z, 0.4) << s.name;
    // Right-handed: x × y = z in character terms (left × down = back, right × down = forward).
    EXPECT_EQ(left * forward, -1.0) << s.name << " axes are not right-handed";
  }
}

// mean_pose and mean_dir_vec are averages of different things (positions with
// each speaker's bone lengths, unit directions), so they agree in direction
// only: the official tables differ by at most 11° (Expressive neck → nose).
TEST(Skeleton, MeanPoseBonesPointLikeMeanDirections) {
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    for (int b = 0; b < s.bone_count(); ++b) {
      const Vec3 offset = at(s.mean_pose, s.bones[b].child) - at(s.mean_pose, s.bones[b].parent);
      const Vec3 dir = at(s.mean_dir_vec, b);
      const double degrees = std::acos(dot(offset, dir) / (norm(offset) * norm(dir))) * 180 / M_PI;
      EXPECT_LT(degrees, 15.0) << s.name << " bone " << b << " " << s.joint_names[s.bones[b].parent] << " -> "
                               << s.joint_names[s.bones[b].child];
    }
  }
}

// The mean pose rebuilt from mean_dir_vec is a plausible, nearly mirror-
// symmetric upper body about the neck. Real speakers are not symmetric: in
// the Expressive means the right hand is about 5 cm further forward, so the
// mirror tolerance is 6 cm; a wrong parent or length is off by tens of cm.
TEST(Skeleton, MeanDirectionsRebuildASymmetricBody) {
  for (SkeletonKind kind : kKinds) {
    const SkeletonSpec& s = skeleton_spec(kind);
    const std::vector<float> joints = dir_vec_to_joints(s, s.mean_dir_vec.data(), 1);
    const Vec3 neck = at(joints, s.joint_index("neck"));
    EXPECT_EQ(norm(at(joints, 0)), 0.0);  // root at the origin
    const double shoulders =
        norm(at(joints, s.joint_index("left_shoulder")) - at(joints, s.joint_index("right_shoulder")));
    EXPECT_NEAR(shoulders, 0.40, 0.02) << s.name;  // 2 × 0.22 × |mean dir| ≈ 0.40
    int pairs = 0;
    for (int j = 0; j < s.joint_count(); ++j) {
      const std::string& name = s.joint_names[j];
      if (name.rfind("left_", 0) != 0) continue;
      const Vec3 l = at(joints, j) - neck, r = at(joints, s.joint_index("right_" + name.substr(5))) - neck;
      EXPECT_NEAR(l.x, -r.x, 0.06) << s.name << " " << name;
      EXPECT_NEAR(l.y, r.y, 0.06) << s.name << " " << name;
      EXPECT_NEAR(l.z, r.z, 0.06) << s.name << " " << name;
      ++pairs;
    }
    EXPECT_EQ(pairs, kind == SkeletonKind::kTedGesture ? 3 : 20);
  }
}

}  // namespace
}  // namespace c2g2
