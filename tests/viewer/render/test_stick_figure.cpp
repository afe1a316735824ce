// The TED stick figure: axes, the SDK's joints and parents, placement.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render/sdk_sources.h"
#include "render/stick_figure.h"
#include "render/stick_figure_renderer.h"
#include "test_scenes.h"

namespace c2g2::viewer::testing {
namespace {

TEST(StickFigure, TedAxesBecomeYUpFacingPlusZ) {
  // Expressive: +y is down, +z is back, +x the figure's left.
  const glm::vec3 up = ted_to_viewer_axes("ted_expressive", {0.0f, -1.0f, 0.0f});
  const glm::vec3 forward = ted_to_viewer_axes("ted_expressive", {0.0f, 0.0f, -1.0f});
  const glm::vec3 left = ted_to_viewer_axes("ted_expressive", {1.0f, 0.0f, 0.0f});
  EXPECT_EQ(up, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(forward, glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(left, glm::vec3(1.0f, 0.0f, 0.0f));  // facing +z, the left is +x
  // Gesture is Expressive turned 180° about y: its +z is forward, +x right.
  EXPECT_EQ(ted_to_viewer_axes("ted_gesture", {0.0f, 0.0f, 1.0f}), glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(ted_to_viewer_axes("ted_gesture", {1.0f, 0.0f, 0.0f}), glm::vec3(-1.0f, 0.0f, 0.0f));
  EXPECT_THROW(ted_to_viewer_axes("smpl", {0.0f, 0.0f, 0.0f}), std::runtime_error);
}

TEST(StickFigure, ReadsJointsAndParentsFromTheSdk) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const StickFigureMotion figure = stick_figure_motion(motion.get());
  EXPECT_EQ(figure.skeleton, "ted_expressive");
  EXPECT_FALSE(figure.real_length);
  EXPECT_EQ(figure.frame_count, 1);
  EXPECT_EQ(figure.joint_count, 43);
  ASSERT_EQ(figure.parents.size(), 43u);
  EXPECT_EQ(figure.parents[0], -1);
  EXPECT_EQ(figure.parents[1], 0);  // neck under spine
  const StickFigureFrame frame = figure.frame(0);
  ASSERT_EQ(frame.positions.size(), 43u);
  // Spine at the origin, the neck above it (the hand-written pose is upright).
  EXPECT_EQ(frame.positions[0], glm::vec3(0.0f));
  EXPECT_GT(frame.positions[1].y, 0.2f);
  // Every bone of the unit motion has its table length: the left forearm
  // points forward (+z) in the hand-written pose.
  for (std::size_t joint = 1; joint < frame.positions.size(); ++joint) {
    ASSERT_GE(frame.parents[joint], 0);
    EXPECT_GT(glm::length(frame.positions[joint] - frame.positions[frame.parents[joint]]), 0.0f) << joint;
  }
  EXPECT_EQ(figure.frame(5).positions, frame.positions);  // clamped
  EXPECT_EQ(figure.frame_at_time(10.0).positions, frame.positions);
}

TEST(StickFigure, PlacementSizesTheTrunkAndSetsTheNeckHeight) {
  MotionHandle motion = make_test_motion(TestPose::kLeftForearmRaised);
  const StickFigureFrame frame = test_stick_figure(motion.get());
  Bounds character;
  character.extend(glm::vec3(-0.3f, 0.0f, -0.2f));
  character.extend(glm::vec3(0.3f, 2.0f, 0.2f));
  const StickFigurePlacement over = place_stick_figure(frame, character, StickFigureSite::kOver);
  const glm::vec3 spine = over.apply(frame.positions[0]);
  const glm::vec3 neck = over.apply(frame.positions[1]);
  EXPECT_NEAR(glm::length(neck - spine), kTrunkPerHeight * 2.0f, 1e-4f);
  EXPECT_NEAR(neck.y, kNeckHeightPerHeight * 2.0f, 1e-4f);
  EXPECT_NEAR(neck.x, 0.0f, 1e-4f);
  const StickFigurePlacement beside = place_stick_figure(frame, character, StickFigureSite::kBeside);
  EXPECT_EQ(beside.scale, over.scale);
  EXPECT_GT(placed_bounds(frame, beside).min.x, character.max.x);
  // Without a character, a person of the default height.
  const StickFigurePlacement alone = place_stick_figure(frame, Bounds(), StickFigureSite::kOver);
  EXPECT_NEAR(alone.apply(frame.positions[1]).y, kNeckHeightPerHeight * kDefaultHumanHeight, 1e-4f);
  EXPECT_THROW(place_stick_figure(StickFigureFrame(), character, StickFigureSite::kOver), std::runtime_error);
}

TEST(StickFigure, GeometryHasABeamPerBoneAndADiamondPerJoint) {
  StickFigureFrame frame;
  frame.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}};
  frame.parents = {-1, 0, 1};
  const std::vector<LitVertex> triangles = stick_figure_triangles(frame, StickFigurePlacement(), 0.05f);
  EXPECT_EQ(triangles.size(), (2u * 8u + 3u * 8u) * 3u);  // beams: 8 triangles, diamonds: 8
  for (const LitVertex& vertex : triangles) EXPECT_NEAR(glm::length(vertex.normal), 1.0f, 1e-4f);
}

}  // namespace
}  // namespace c2g2::viewer::testing
