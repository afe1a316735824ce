// BVH parsing and forward kinematics on synthetic files with known answers,
// and rejection of malformed ones.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "mocap/bvh_reader.h"

namespace c2g2 {
namespace {

// Root with 6 channels in Z-X-Y rotation order, a chest with Z-Y-X and an
// arm with X-Y-Z; both children end in End Sites. Frame 1 turns the root by
// Z 90° then X 90° (R = Rz·Rx) and the arm by Y 90°.
const char* kSmall =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "\tOFFSET 1 2 3\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT Chest\n"
    "\t{\n"
    "\t\tOFFSET 0 10 0\n"
    "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 5 0\n"
    "\t\t}\n"
    "\t}\n"
    "\tJOINT Arm\n"
    "\t{\n"
    "\t\tOFFSET 4 0 0\n"
    "\t\tCHANNELS 3 Xrotation Yrotation Zrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 3 0 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.5\n"
    "0 0 0 0 0 0 0 0 0 0 0 0\n"
    "10 20 30 90 90 0 0 0 0 0 90 0\n";

void expect_near(const glm::dvec3& got, const glm::dvec3& want, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << what << " axis " << k;
}

TEST(BvhReader, ParsesHierarchyChannelsAndFrames) {
  const Bvh bvh = parse_bvh(kSmall, "small.bvh");
  ASSERT_EQ(bvh.joints.size(), 5u);
  const char* names[] = {"Hips", "Chest", "Chest_EndSite", "Arm", "Arm_EndSite"};
  const int parents[] = {-1, 0, 1, 0, 3};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(bvh.joints[i].name, names[i]);
    EXPECT_EQ(bvh.joints[i].parent, parents[i]);
  }
  EXPECT_TRUE(bvh.joints[2].end_site);
  EXPECT_EQ(bvh.channel_count, 12);
  EXPECT_EQ(bvh.joints[1].first_channel, 6);
  EXPECT_EQ(bvh.joints[3].first_channel, 9);
  EXPECT_EQ(bvh.joints[1].channels[0], BvhChannel::kZrotation);
  EXPECT_EQ(bvh.joints[1].channels[2], BvhChannel::kXrotation);
  EXPECT_EQ(bvh.frames, 2);
  EXPECT_DOUBLE_EQ(bvh.frame_time, 0.5);
  EXPECT_DOUBLE_EQ(bvh.fps(), 2.0);
  ASSERT_EQ(bvh.values.size(), 24u);
  EXPECT_EQ(bvh.values[12], 10);
  EXPECT_EQ(bvh.values[22], 90);
  const SourceSkeleton s = bvh.skeleton();
  EXPECT_EQ(s.find("Arm_EndSite"), 4);
  EXPECT_FALSE(s.find("arm"));
}

TEST(BvhReader, ForwardKinematicsFollowsTheChannelOrder) {
  const Bvh bvh = parse_bvh(kSmall, "small.bvh");
  SourcePose pose;
  bvh_pose(bvh, 0, pose);
  // Position channels replace the root OFFSET; rest pose otherwise.
  expect_near(pose.positions[0], {0, 0, 0}, "rest hips");
  expect_near(pose.positions[2], {0, 15, 0}, "rest chest end");
  expect_near(pose.positions[4], {7, 0, 0}, "rest arm end");

  bvh_pose(bvh, 1, pose);
  expect_near(pose.positions[0], {10, 20, 30}, "hips");
  // Rz(90)·Rx(90) takes +y to +z; the other order would give −x.
  expect_near(pose.positions[1], {10, 20, 40}, "chest");
  expect_near(pose.positions[2], {10, 20, 45}, "chest end");
  // Rx(90) keeps +x, Rz(90) turns it to +y.
  expect_near(pose.positions[3], {10, 24, 30}, "arm");
  // Ry(90) takes +x to −z, Rx(90) −z to +y, Rz(90) +y to −x.
  expect_near(pose.positions[4], {7, 24, 30}, "arm end");
  expect_near(pose.rotations[4] * glm::dvec3(1, 0, 0), {-1, 0, 0}, "arm end frame");

  const std::vector<double> all = bvh_world_positions(bvh);
  ASSERT_EQ(all.size(), 2u * 5 * 3);
  EXPECT_NEAR(all[(5 + 4) * 3 + 0], 7, 1e-9);
  EXPECT_THROW(bvh_pose(bvh, 2, pose), Error);
}

TEST(BvhReader, PositionChannelsReplaceOnlyTheirAxis) {
  const std::string text =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
      " JOINT Slider\n {\n  OFFSET 1 2 3\n  CHANNELS 1 Yposition\n  End Site\n  {\n   OFFSET 0 0 1\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 7\n";
  const Bvh bvh = parse_bvh(text, "slider.bvh");
  SourcePose pose;
  bvh_pose(bvh, 0, pose);
  expect_near(pose.positions[1], {1, 7, 3}, "slider");
  expect_near(pose.positions[2], {1, 7, 4}, "slider end");
}

TEST(BvhReader, AcceptsCrlfTabsAndBlankLines) {
  std::string text;
  for (const char* p = kSmall; *p; ++p) text += *p == '\n' ? std::string("\r\n") : std::string(1, *p);
  text += "\r\n\r\n";
  const Bvh bvh = parse_bvh(text, "crlf.bvh");
  EXPECT_EQ(bvh.frames, 2);
  EXPECT_EQ(bvh.values[23], 0);
}

void expect_rejected(const std::string& text, const std::string& fragment) {
  try {
    parse_bvh(text, "bad.bvh");
    ADD_FAILURE() << "accepted; expected an error containing '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("bad.bvh: line ", 0), 0u) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kSmall;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(BvhReader, RejectsEveryTruncation) {
  const std::string full = kSmall;
  for (size_t n = 0; n < full.size(); ++n) {
    try {
      parse_bvh(full.substr(0, n), "cut.bvh");
      ADD_FAILURE() << "a file cut to " << n << " bytes was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kParse) << n;
    }
  }
}

TEST(BvhReader, RejectsMalformedFiles) {
  expect_rejected(replaced("HIERARCHY", "HIERARCH"), "expected 'HIERARCHY'");
  expect_rejected(replaced("\tOFFSET 0 10 0", "\tOFFSETS 0 10 0"), "unknown keyword 'OFFSETS'");
  expect_rejected(replaced("JOINT Arm\n\t{", "JOINT Arm\n"), "expected '{'");
  expect_rejected(replaced("\t}\n}\nMOTION", "\t}\nMOTION"), "unknown keyword 'MOTION'");
  expect_rejected(replaced("}\nMOTION", "}\n}\nMOTION"), "found '}'");
  expect_rejected(replaced("JOINT Arm", "JOINT Chest"), "two joints are named 'Chest'");
  expect_rejected(replaced("CHANNELS 3 Xrotation", "CHANNELS 7 Xrotation"), "7 channels");
  expect_rejected(replaced("Yrotation Zrotation\n", "Yrotation Wrotation\n"), "unknown channel 'Wrotation'");
  expect_rejected(replaced("Xrotation Yrotation Zrotation", "Xrotation Yrotation Xrotation"), "Xrotation twice");
  expect_rejected(replaced("\t\t\tOFFSET 3 0 0\n", "\t\t\tOFFSET 3 0 0\n\t\t\tCHANNELS 0\n"), "End Site holds only");
  expect_rejected(replaced("OFFSET 4 0 0", "OFFSET 4 x 0"), "not a number");
  expect_rejected(replaced("OFFSET 4 0 0", "OFFSET 4 nan 0"), "not a finite number");
  expect_rejected(replaced("\tOFFSET 0 10 0\n\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n", "\tOFFSET 0 10 0\n"),
                  "no CHANNELS");
  expect_rejected(replaced("}\nMOTION", "}\nROOT Other\n{\n}\nMOTION"), "more than one ROOT");
  expect_rejected(replaced("Frames: 2", "Frames: 0"), "at least one frame");
  expect_rejected(replaced("Frames: 2", "Frames: -3"), "at least one frame");
  expect_rejected(replaced("Frames: 2", "Frames: 2.5"), "not an integer");
  expect_rejected(replaced("Frames: 2", "Frames: 3"), "cannot fit");
  expect_rejected(replaced("Frames: 2", "Frames: 999999999999"), "more than the limit");
  std::string padded = replaced("Frames: 2", "Frames: 3");
  padded.replace(padded.find("0 0 0 0 0 0 0 0 0 0 0 0\n"), 24, "0.000000000000000000 0 0 0 0 0 0 0 0 0 0 0\n");
  expect_rejected(padded, "ends after 2 of Frames: 3");
  expect_rejected(replaced("Frames: 2", "Frames: 1"), "more frame lines than Frames: 1");
  expect_rejected(replaced("Frame Time: 0.5", "Frame Time: 0"), "outside [0.0001, 60]");
  expect_rejected(replaced("Frame Time: 0.5", "Frame Time: inf"), "not a finite number");
  expect_rejected(replaced("Frame Time: 0.5\n", "Frame Time: 0.5 7\n"), "unexpected text after the frame time");
  expect_rejected(replaced("90 0 0 0 0 0 90 0\n", "90 0 0 0 0 0 90\n"), "frame 1 has 11 values, expected 12");
  expect_rejected(replaced("90 0 0 0 0 0 90 0\n", "90 0 0 0 0 0 90 0 0\n"), "unexpected text after the 12 values");
  expect_rejected(replaced("90 0 0 0 0 0 90 0\n", "90 0 0 0 0 0 nan 0\n"), "value 10 of frame 1");
  expect_rejected(replaced("90 0 0 0 0 0 90 0\n", "90 0 0 0 0 0 1e999 0\n"), "value 10 of frame 1");
}

TEST(BvhReader, RejectsExcessiveNesting) {
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 1; i < 300; ++i) text += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
  expect_rejected(text, "nested more than");
}

TEST(BvhReader, ReadBvhNamesTheMissingFile) {
  try {
    read_bvh("/nonexistent/take.bvh");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/take.bvh"), std::string::npos);
  }
}

}  // namespace
}  // namespace c2g2
