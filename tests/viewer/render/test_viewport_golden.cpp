// Headless renders of fixed frames against the goldens in golden/: the
// mannequin posed by a retargeted motion, the TED stick figure alone, over
// the mannequin and beside it.
#include <gtest/gtest.h>

#include "render/png_file.h"
#include "render/sdk_sources.h"
#include "render_golden_test.h"
#include "test_scenes.h"

namespace c2g2::viewer::testing {
namespace {

class ViewportGolden : public RenderGoldenTest {
 protected:
  void SetUp() override {
    RenderGoldenTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    motion_ = make_test_motion(TestPose::kLeftForearmRaised);
    mannequin_ = make_posed_mannequin(motion_.get());
    stick_figure_ = test_stick_figure(motion_.get());
  }

  ViewportScene scene(ViewportLayout layout, bool with_character = true) {
    if (with_character) renderer_->set_character(mannequin_.model, mannequin_.joint_names);
    else renderer_->clear_character();
    ViewportScene result;
    result.layout = layout;
    result.character_pose = mannequin_.pose;
    result.stick_figure = stick_figure_;
    frame_camera(result);
    return result;
  }

  MotionHandle motion_;
  PosedCharacter mannequin_;
  StickFigureFrame stick_figure_;
};

TEST_F(ViewportGolden, MannequinInAPose) {
  expect_matches_golden(render(scene(ViewportLayout::kCharacter)), "mannequin_posed");
}

TEST_F(ViewportGolden, StickFigureAlone) {
  expect_matches_golden(render(scene(ViewportLayout::kStickFigure, false)), "stick_figure");
}

TEST_F(ViewportGolden, StickFigureOverTheMannequin) {
  expect_matches_golden(render(scene(ViewportLayout::kOverlaid)), "overlaid");
}

TEST_F(ViewportGolden, StickFigureBesideTheMannequin) {
  expect_matches_golden(render(scene(ViewportLayout::kSideBySide)), "side_by_side");
}

TEST_F(ViewportGolden, RenderingTwiceGivesTheSamePixels) {
  const ViewportScene overlaid = scene(ViewportLayout::kOverlaid);
  const RgbaImage first = render(overlaid);
  render(scene(ViewportLayout::kSideBySide));
  EXPECT_EQ(render(overlaid).pixels, first.pixels);
}

// The tolerance is tight enough to notice a different pose.
TEST_F(ViewportGolden, ADifferentPoseFailsTheMannequinGolden) {
  if (update_goldens_requested()) GTEST_SKIP() << "goldens are being regenerated";
  MotionHandle arms_out = make_test_motion(TestPose::kBothArmsOut);
  const PosedCharacter other = make_posed_mannequin(arms_out.get());
  ViewportScene posed = scene(ViewportLayout::kCharacter);
  posed.character_pose = other.pose;
  const ImageDifference difference =
      compare_images(render(posed), read_png_file(golden_path("mannequin_posed")), kSceneTolerance.max_channel_difference);
  EXPECT_GT(static_cast<double>(difference.differing_pixels),
            4.0 * kSceneTolerance.allowed_differing_fraction * static_cast<double>(difference.total_pixels));
}

// The capsules retargeting keeps the hands out of, drawn on request over the
// posed mannequin: the outlines change the picture where the body is, and
// nothing when not asked for.
TEST_F(ViewportGolden, BodyCapsulesAreDrawnOverTheCharacterOnRequest) {
  const std::vector<c2g2_body_capsule> capsules = character_body_capsules(mannequin_.character.get());
  ASSERT_EQ(capsules.size(), 11u);
  ViewportScene posed = scene(ViewportLayout::kCharacter);
  const RgbaImage plain = render(posed);
  renderer_->set_character(mannequin_.model, mannequin_.joint_names, capsules);
  EXPECT_EQ(render(posed).pixels, plain.pixels);
  posed.show_body_capsules = true;
  const RgbaImage outlined = render(posed);
  const ImageDifference difference = compare_images(outlined, plain, kSceneTolerance.max_channel_difference);
  EXPECT_GT(static_cast<double>(difference.differing_pixels), 0.01 * static_cast<double>(difference.total_pixels));
  // A capsule naming a joint the character lacks is refused, and the character stays.
  std::vector<c2g2_body_capsule> bad = capsules;
  bad[0].joint = 1000;
  EXPECT_THROW(renderer_->set_character(mannequin_.model, mannequin_.joint_names, bad), std::runtime_error);
  EXPECT_EQ(render(posed).pixels, outlined.pixels);
}

TEST_F(ViewportGolden, APoseForAnotherSkeletonIsRefused) {
  ViewportScene bad = scene(ViewportLayout::kCharacter);
  bad.character_pose.rotations.resize(8);
  EXPECT_THROW(render(bad), std::runtime_error);
  EXPECT_THROW(renderer_->set_character(mannequin_.model, {"hips", "no_such_joint"}), std::runtime_error);
  EXPECT_NE(renderer_->character(), nullptr);  // the earlier character stays
}

}  // namespace
}  // namespace c2g2::viewer::testing
