// The owning handles and check(): failures become exceptions that carry the
// SDK's message, and objects made through the handles work together.
#include <gtest/gtest.h>

#include "document/motion_data.h"
#include "document/sdk_handles.h"
#include "document_test_support.h"

namespace c2g2::viewer {
namespace {

std::string error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(SdkHandles, CheckCarriesTheLibrarysMessage) {
  EXPECT_NO_THROW(check(C2G2_OK, "nothing"));
  int64_t frames = 0;
  const std::string message = error_of([&] { check(c2g2_motion_frame_count(nullptr, &frames), "counting frames"); });
  EXPECT_EQ(message.rfind("counting frames: ", 0), 0u) << message;
  EXPECT_GT(message.size(), std::string("counting frames: ").size()) << "no SDK message after the prefix";
}

TEST(SdkHandles, LoadErrorsNameTheFile) {
  EXPECT_NE(error_of([] { load_model("/no/such/pack"); }).find("/no/such/pack"), std::string::npos);
  EXPECT_NE(error_of([] { read_motion("/no/such/take.c2m"); }).find("/no/such/take.c2m"), std::string::npos);
  EXPECT_NE(error_of([] { load_character("/no/such/hero.glb"); }).find("/no/such/hero.glb"), std::string::npos);
  EXPECT_NE(error_of([] { create_session(nullptr); }).find("no model"), std::string::npos);
}

TEST(SdkHandles, RetargetsATakeOntoTheMannequin) {
  const CharacterHandle mannequin = load_character("");
  const MotionHandle take = test::make_motion(12, 1);
  const ClipHandle detected = retarget(mannequin, nullptr, take);
  c2g2_retarget_map* raw_map = nullptr;
  check(c2g2_retarget_map_detect(mannequin.get(), &raw_map), "detecting the mannequin's map");
  const RetargetMapHandle map = adopt(raw_map);
  const ClipHandle mapped = retarget(mannequin, map, take);
  int64_t frames = 0;
  check(c2g2_clip_frame_count(mapped.get(), &frames), "counting clip frames");
  EXPECT_EQ(frames, 12);
  check(c2g2_clip_frame_count(detected.get(), &frames), "counting clip frames");
  EXPECT_EQ(frames, 12);
  EXPECT_THROW(retarget(mannequin, map, nullptr), std::runtime_error);
}

TEST(SdkHandles, SharedMotionsOutliveTheirFirstOwner) {
  MotionHandle first = test::make_motion(5, 2);
  const MotionHandle second = first;
  first.reset();
  EXPECT_EQ(motion_info(second.get()).frames, 5);
  EXPECT_EQ(motion_pose(second.get(), 4).size(), static_cast<size_t>(test::kPoseDim));
  EXPECT_THROW(motion_pose(second.get(), 5), std::runtime_error);
}

}  // namespace
}  // namespace c2g2::viewer
