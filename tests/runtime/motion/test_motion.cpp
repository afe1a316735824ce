#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "motion/dir_vec.h"
#include "motion/motion.h"

namespace c2g2 {
namespace {

const SkeletonSpec& ted() { return skeleton_spec(SkeletonKind::kTedGesture); }
const SkeletonSpec& expressive() { return skeleton_spec(SkeletonKind::kTedExpressive); }

// A deterministic, non-trivial set of frames (not unit length on purpose).
std::vector<float> wiggly_dirs(const SkeletonSpec& s, int64_t frames) {
  std::vector<float> d(static_cast<size_t>(frames) * s.dir_vec_width());
  for (size_t i = 0; i < d.size(); ++i) d[i] = static_cast<float>(std::sin(0.37 * double(i) + 0.5) * 0.9);
  return d;
}

Motion valid_motion() {
  Motion m;
  m.skeleton = SkeletonKind::kTedGesture;
  m.frames = 2;
  m.dirs = wiggly_dirs(ted(), 2);
  m.provenance = {{"generator", "unit test"}};
  return m;
}

std::string problem_of(const Motion& m) {
  try {
    m.validate("clip.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_EQ(std::string(e.what()).rfind("clip.json: ", 0), 0u) << e.what();
    return e.what();
  }
  return "";
}

TEST(DirVec, JointsFollowTheBonesFromTheOrigin) {
  // Every bone straight down: joint y = minus the summed lengths along its chain.
  std::vector<float> down(ted().dir_vec_width(), 0.0f);
  for (int b = 0; b < ted().bone_count(); ++b) down[b * 3 + 1] = -1.0f;
  const std::vector<float> j = dir_vec_to_joints(ted(), down.data(), 1);
  ASSERT_EQ(j.size(), 30u);
  EXPECT_EQ(j[0 * 3 + 1], 0.0f);
  EXPECT_FLOAT_EQ(j[1 * 3 + 1], -0.26f);                            // neck
  EXPECT_FLOAT_EQ(j[3 * 3 + 1], -(0.26f + 0.18f + 0.14f));          // head_top via nose
  EXPECT_FLOAT_EQ(j[6 * 3 + 1], -(0.26f + 0.22f + 0.36f + 0.33f));  // left_wrist
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(j[i * 3], 0.0f);
    EXPECT_EQ(j[i * 3 + 2], 0.0f);
  }
}

TEST(DirVec, VectorsAreUsedWithoutRenormalising) {
  std::vector<float> d = wiggly_dirs(expressive(), 3);
  const std::vector<float> once = dir_vec_to_joints(expressive(), d.data(), 3);
  for (float& v : d) v *= 2.0f;
  const std::vector<float> twice = dir_vec_to_joints(expressive(), d.data(), 3);
  for (size_t i = 0; i < once.size(); ++i) EXPECT_NEAR(twice[i], 2.0f * once[i], 1e-6) << i;
}

TEST(DirVec, RealLengthRoundTripsThroughJoints) {
  const std::vector<float> d = wiggly_dirs(expressive(), 4);
  const std::vector<float> joints = real_length_to_joints(expressive(), d.data(), 4);
  const std::vector<float> back = joints_to_dir_vec(expressive(), joints.data(), 4);
  ASSERT_EQ(back.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(back[i], d[i], 1e-5) << i;
  const std::vector<float> video = real_length_to_joints(expressive(), d.data(), 4, kTestVideoRealLengthMultiplier);
  for (size_t i = 0; i < joints.size(); ++i) EXPECT_NEAR(video[i], 1.2f * joints[i], 1e-5) << i;
  EXPECT_THROW(real_length_to_joints(expressive(), d.data(), 4, std::nan("")), Error);
}

TEST(DirVec, MeanIsAddedAndSubtractedPerBone) {
  std::vector<float> d(2 * ted().dir_vec_width(), 0.0f);
  add_mean_dir_vec(ted(), d.data(), 2);
  for (size_t i = 0; i < d.size(); ++i) EXPECT_EQ(d[i], ted().mean_dir_vec[i % 27]) << i;
  subtract_mean_dir_vec(ted(), d.data(), 2);
  for (float v : d) EXPECT_EQ(v, 0.0f);
}

TEST(DirVec, NormaliseBonesGivesUnitVectorsAndFallsBackToTheMean) {
  std::vector<float> d = wiggly_dirs(ted(), 2);
  d[0] = 3, d[1] = 4, d[2] = 0;                         // frame 0 bone 0
  d[3] = d[4] = d[5] = 0;                               // frame 0 bone 1: zero
  d[27 + 6] = std::numeric_limits<float>::quiet_NaN();  // frame 1 bone 2
  d[27 + 9] = d[27 + 10] = d[27 + 11] = 1e-30f;         // frame 1 bone 3: no direction
  normalise_bones(ted(), d.data(), 2);
  const std::vector<float> lengths = bone_lengths_of(ted(), d.data(), 2);
  for (float l : lengths) EXPECT_NEAR(l, 1.0f, 1e-6);
  EXPECT_FLOAT_EQ(d[0], 0.6f);
  EXPECT_FLOAT_EQ(d[1], 0.8f);
  auto expect_mean_direction = [&](size_t at, int bone) {
    const float* m = &ted().mean_dir_vec[bone * 3];
    const double n = std::sqrt(double(m[0]) * m[0] + double(m[1]) * m[1] + double(m[2]) * m[2]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(d[at + k], m[k] / n, 1e-6) << "bone " << bone;
  };
  expect_mean_direction(3, 1);
  expect_mean_direction(27 + 6, 2);
  expect_mean_direction(27 + 9, 3);
}

TEST(DirVec, UnitJointsHaveTheTableBoneLengths) {
  std::vector<float> d = wiggly_dirs(expressive(), 3);
  normalise_bones(expressive(), d.data(), 3);
  const std::vector<float> joints = dir_vec_to_joints(expressive(), d.data(), 3);
  const std::vector<float> offsets = joints_to_dir_vec(expressive(), joints.data(), 3);
  const std::vector<float> lengths = bone_lengths_of(expressive(), offsets.data(), 3);
  for (size_t i = 0; i < lengths.size(); ++i) EXPECT_NEAR(lengths[i], expressive().bones[i % 42].length, 1e-6) << i;
}

TEST(DirVec, RejectsBadArguments) {
  EXPECT_THROW(dir_vec_to_joints(ted(), nullptr, 1), Error);
  EXPECT_THROW(bone_lengths_of(ted(), nullptr, -1), Error);
  EXPECT_TRUE(dir_vec_to_joints(ted(), nullptr, 0).empty());
}

TEST(Motion, RepresentationNames) {
  EXPECT_STREQ(representation_name(DirRepresentation::kUnit), "unit");
  EXPECT_STREQ(representation_name(DirRepresentation::kRealLength), "real_length");
  EXPECT_EQ(find_representation("real_length"), DirRepresentation::kRealLength);
  EXPECT_FALSE(find_representation("model").has_value());
}

TEST(Motion, ValidMotionPasses) {
  EXPECT_EQ(problem_of(valid_motion()), "");
  EXPECT_FALSE(valid_motion().first_problem().has_value());
}

TEST(Motion, ValidationNamesTheProblem) {
  struct Case {
    const char* expect;
    void (*spoil)(Motion&);
  };
  const Case cases[] = {
      {"expected frames × bones × 3 = 2 × 9 × 3", [](Motion& m) { m.dirs.pop_back(); }},
      {"frame 1, bone 4, axis y is NaN", [](Motion& m) { m.dirs[27 + 13] = std::nanf(""); }},
      {"frame 0, bone 0, axis z is infinite", [](Motion& m) { m.dirs[2] = -INFINITY; }},
      {"fps", [](Motion& m) { m.fps = 0; }},
      {"fps", [](Motion& m) { m.fps = std::nan(""); }},
      {"at least one frame", [](Motion& m) { m.frames = 0, m.dirs.clear(); }},
      {"10 hours at 15 fps", [](Motion& m) { m.frames = Motion::kMaxFrames + 1; }},
      {"empty key", [](Motion& m) { m.provenance[""] = "x"; }},
      {"not valid UTF-8", [](Motion& m) { m.provenance["note"] = "\xff\xfe"; }},
      {"more than the limit", [](Motion& m) { m.provenance["big"] = std::string(Motion::kMaxProvenanceBytes, 'a'); }},
      {"invalid skeleton", [](Motion& m) { m.skeleton = static_cast<SkeletonKind>(7); }},
  };
  for (const Case& c : cases) {
    Motion m = valid_motion();
    c.spoil(m);
    const std::string message = problem_of(m);
    EXPECT_NE(message.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << message;
  }
}

TEST(Motion, JointPositionsFollowTheRepresentation) {
  Motion m = valid_motion();
  EXPECT_EQ(m.joint_positions(), dir_vec_to_joints(ted(), m.dirs.data(), 2));
  m.representation = DirRepresentation::kRealLength;
  EXPECT_EQ(m.joint_positions(1.2), real_length_to_joints(ted(), m.dirs.data(), 2, 1.2));
  m.dirs[0] = NAN;
  EXPECT_THROW(m.joint_positions(), Error);
}

}  // namespace
}  // namespace c2g2
