// The document's invariants: every edit that would break one throws a clear
// error and leaves the document as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "document/document.h"
#include "document/motion_data.h"
#include "document_test_support.h"

namespace c2g2::viewer {
namespace {

using test::document_with_shape;
using test::kPoseDim;
using test::make_motion;
using test::make_pose;
using test::make_take;

constexpr int64_t kFrames = 40;

// Runs `edit` on `document`, expects it to throw a message containing
// `expected`, and expects the document unchanged.
template <typename Edit>
void expect_refused(Document& document, Edit edit, const std::string& expected) {
  const Document before = document;
  try {
    edit(document);
    ADD_FAILURE() << "expected an error containing '" << expected << "'";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
  EXPECT_TRUE(document == before) << "a refused edit changed the document";
}

TEST(Document, StartsEmptyWithTheSdkDefaults) {
  const Document document;
  EXPECT_TRUE(document.data().takes.empty());
  EXPECT_EQ(document.data().current_take, kNoTake);
  EXPECT_EQ(document.data().pin_radius, 0) << "the model's default";
  EXPECT_EQ(document.data().speaker.kind, SpeakerChoice::Kind::kNone);
  EXPECT_NO_THROW(Document(document.data()));
}

TEST(Document, NumbersTakesInOrderAndNeverReusesANumber) {
  Document document = document_with_shape(kFrames);
  const TakeId first = document.add_take(make_take("Take 1", kFrames, 1));
  const TakeId second = document.add_take(make_take("Take 2", kFrames, 2));
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 2);
  document.remove_take(second);
  EXPECT_EQ(document.add_take(make_take("Take 2", kFrames, 3)), 3);
  EXPECT_EQ(document.find_take(2), nullptr);
  EXPECT_EQ(document.take(3).name, "Take 2");
  Take copy = document.take(3);
  copy.name = "Copy of Take 2";
  EXPECT_EQ(document.add_take(copy), 4);  // a copy is numbered anew
  expect_refused(document, [](Document& d) { d.take(2); }, "take 2 is not a take");
}

TEST(Document, SuggestsTheFirstUnusedName) {
  Document document = document_with_shape(kFrames);
  EXPECT_EQ(document.unused_take_name("Take"), "Take 1");
  document.add_take(make_take("Take 1", kFrames, 1));
  document.add_take(make_take("Take 3", kFrames, 2));
  EXPECT_EQ(document.unused_take_name("Take"), "Take 2");
}

TEST(Document, RefusesTakesThatDoNotFit) {
  Document empty;
  expect_refused(empty, [](Document& d) { d.add_take(make_take("Take 1", kFrames, 1)); }, "need speech and a model");

  Document document = document_with_shape(kFrames);
  expect_refused(document, [](Document& d) { d.add_take(make_take("Take 1", kFrames + 1, 1)); },
                 "has 41 frames of 126 floats, the takes of this speech and model have 40 frames");
  Take real_as_unit = make_take("Take 1", kFrames, 1);
  real_as_unit.unit = make_motion(kFrames, 1, C2G2_REPRESENTATION_REAL_LENGTH);
  expect_refused(document, [&](Document& d) { d.add_take(real_as_unit); }, "is a real-length motion, expected a unit");
  Take no_motion = make_take("Take 1", kFrames, 1);
  no_motion.unit.reset();
  expect_refused(document, [&](Document& d) { d.add_take(no_motion); }, "has no unit motion");
  Take unit_as_real = make_take("Take 1", kFrames, 1);
  unit_as_real.real = make_motion(kFrames, 2);
  expect_refused(document, [&](Document& d) { d.add_take(unit_as_real); }, "real-length motion is a unit motion");
  Take bad_eta = make_take("Take 1", kFrames, 1);
  bad_eta.settings.ddim_eta = std::numeric_limits<double>::quiet_NaN();
  expect_refused(document, [&](Document& d) { d.add_take(bad_eta); }, "DDIM eta");
  Take bad_guidance = make_take("Take 1", kFrames, 1);
  bad_guidance.settings.guidance_scale = -0.5;
  expect_refused(document, [&](Document& d) { d.add_take(bad_guidance); }, "guidance scale");
  Take bad_steps = make_take("Take 1", kFrames, 1);
  bad_steps.settings.steps = -1;
  expect_refused(document, [&](Document& d) { d.add_take(bad_steps); }, "-1 sampler steps is negative");
  Take bad_seed = make_take("Take 1", kFrames, 1);
  bad_seed.settings.seed = uint64_t{1} << 63;
  expect_refused(document, [&](Document& d) { d.add_take(bad_seed); }, "seed 9223372036854775808 is above");
  Take bad_precision = make_take("Take 1", kFrames, 1);
  bad_precision.settings.precision = static_cast<Precision>(7);
  expect_refused(document, [&](Document& d) { d.add_take(bad_precision); }, "unknown precision 7");
  // The model's ranges are the run's to check: a take made with another model's may be kept.
  Take many_steps = make_take("Take 1", kFrames, 1);
  many_steps.settings.steps = 100001;
  many_steps.settings.guidance_scale = 150.0;
  EXPECT_NO_THROW(document.add_take(many_steps));
}

TEST(Document, ChecksTheOriginOfInbetweens) {
  Document document = document_with_shape(kFrames);
  document.add_take(make_take("Take 1", kFrames, 1));
  Take inbetween = make_take("Take 1 in-between 1", kFrames, 2);
  inbetween.origin = TakeOrigin{TakeOrigin::Kind::kInbetween, 1, 10, 20};
  EXPECT_EQ(document.add_take(inbetween), 2);

  Take later_source = inbetween;
  later_source.name = "later";
  later_source.origin.source = 7;
  expect_refused(document, [&](Document& d) { d.add_take(later_source); }, "not an earlier take");
  Take outside = inbetween;
  outside.name = "outside";
  outside.origin.end = kFrames + 1;
  expect_refused(document, [&](Document& d) { d.add_take(outside); }, "is not inside the take's 40 frames");
  Take empty_interval = inbetween;
  empty_interval.name = "empty";
  empty_interval.origin.begin = empty_interval.origin.end = 5;
  expect_refused(document, [&](Document& d) { d.add_take(empty_interval); }, "[5, 5)");
  Take generated_with_interval = make_take("generated", kFrames, 3);
  generated_with_interval.origin.begin = 3;
  expect_refused(document, [&](Document& d) { d.add_take(generated_with_interval); }, "no source take or interval");
}

TEST(Document, KeepsTakeNamesUniqueAndPrintable) {
  Document document = document_with_shape(kFrames);
  const TakeId first = document.add_take(make_take("Take 1", kFrames, 1));
  const TakeId second = document.add_take(make_take("Take 2", kFrames, 2));
  expect_refused(document, [](Document& d) { d.add_take(make_take("Take 1", kFrames, 3)); },
                 "'Take 1' is already used by take 1");
  expect_refused(document, [&](Document& d) { d.rename_take(second, "Take 1"); }, "already used by take 1");
  expect_refused(document, [&](Document& d) { d.rename_take(second, ""); }, "must not be empty");
  expect_refused(document, [&](Document& d) { d.rename_take(second, "tab\there"); }, "control character");
  expect_refused(document, [&](Document& d) { d.rename_take(second, std::string(129, 'x')); }, "longer than 128");
  expect_refused(document, [](Document& d) { d.rename_take(9, "nine"); }, "take 9 is not a take");
  document.rename_take(first, "Take 1");  // its own name is not a clash
  document.rename_take(first, "Opening");
  EXPECT_EQ(document.take(first).name, "Opening");
}

TEST(Document, RemovingTheCurrentTakeSelectsItsNeighbour) {
  Document document = document_with_shape(kFrames);
  for (uint32_t i = 1; i <= 3; ++i) document.add_take(make_take("Take " + std::to_string(i), kFrames, i));
  document.set_current_take(2);
  document.set_comparison_take(3);
  document.remove_take(2);
  EXPECT_EQ(document.data().current_take, 3);  // the next one
  EXPECT_EQ(document.data().comparison_take, 3);
  document.remove_take(3);
  EXPECT_EQ(document.data().current_take, 1);  // the previous one, at the end
  EXPECT_EQ(document.data().comparison_take, kNoTake);
  document.remove_take(1);
  EXPECT_EQ(document.data().current_take, kNoTake);
  expect_refused(document, [](Document& d) { d.remove_take(1); }, "no such take");
}

TEST(Document, CurrentAndComparisonTakesMustExist) {
  Document document = document_with_shape(kFrames);
  document.add_take(make_take("Take 1", kFrames, 1));
  expect_refused(document, [](Document& d) { d.set_current_take(5); }, "current take 5 is not a take");
  expect_refused(document, [](Document& d) { d.set_comparison_take(5); }, "comparison take 5 is not a take");
  document.set_current_take(1);
  document.set_current_take(kNoTake);
  EXPECT_EQ(document.data().current_take, kNoTake);
}

TEST(Document, PinsLieInsideTheTakeAndKeepTheirPoseAsGiven) {
  Document document = document_with_shape(kFrames);
  // Generated frames are not exactly unit length; a pin taken from one must
  // stay that frame, bit for bit.
  Pose scaled = make_pose(1);
  for (float& value : scaled) value *= 1.03f;
  document.set_pin(0, scaled);
  EXPECT_EQ(document.data().pins.at(0), scaled);

  document.set_pin(kFrames - 1, make_pose(2));
  expect_refused(document, [](Document& d) { d.set_pin(kFrames, make_pose(3)); }, "outside the take's frames 0..39");
  expect_refused(document, [](Document& d) { d.set_pin(-1, make_pose(3)); }, "pin at frame -1");
  expect_refused(document, [](Document& d) { d.set_pin(5, Pose(kPoseDim - 3, 0.5f)); }, "has 123 floats");
  Pose zero_bone = make_pose(3);
  zero_bone[6] = zero_bone[7] = zero_bone[8] = 0.0f;
  expect_refused(document, [&](Document& d) { d.set_pin(5, zero_bone); }, "bone 2 has zero length");
  Pose nan_bone = make_pose(3);
  nan_bone[4] = std::numeric_limits<float>::quiet_NaN();
  expect_refused(document, [&](Document& d) { d.set_pin(5, nan_bone); }, "bone 1 is not a finite vector");

  Document no_speech;
  expect_refused(no_speech, [](Document& d) { d.set_pin(0, make_pose(1)); }, "no speech");
}

TEST(Document, MovesAndRemovesPins) {
  Document document = document_with_shape(kFrames);
  document.set_pin(4, make_pose(1));
  const Pose pinned = document.data().pins.at(4);
  document.move_pin(4, 9);
  EXPECT_EQ(document.data().pins.count(4), 0u);
  EXPECT_EQ(document.data().pins.at(9), pinned);
  expect_refused(document, [](Document& d) { d.move_pin(4, 5); }, "no pin there");
  expect_refused(document, [](Document& d) { d.move_pin(9, kFrames); }, "outside the take's frames");
  expect_refused(document, [](Document& d) { d.remove_pin(4); }, "no pin there");
  document.remove_pin(9);
  EXPECT_TRUE(document.data().pins.empty());
}

TEST(Document, PinRadiusIsTheModelsDefaultOrAFrameCount) {
  Document document;
  document.set_pin_radius(1);
  document.set_pin_radius(0);
  // The model's upper bound is not the document's to know: the run checks it.
  document.set_pin_radius(61);
  EXPECT_EQ(document.data().pin_radius, 61);
  expect_refused(document, [](Document& d) { d.set_pin_radius(-1); }, "pin radius -1 is negative");
}

TEST(Document, SpeakerChoicesCarryWhatTheyNeed) {
  Document document;
  document.set_speaker({SpeakerChoice::Kind::kCharacterBones, "", 0});
  document.set_speaker({SpeakerChoice::Kind::kMotionFrame, "/data/speaker.c2m", 12});
  document.set_speaker({SpeakerChoice::Kind::kProfile, "/data/speaker.json", 0});
  EXPECT_EQ(document.data().speaker.path, "/data/speaker.json");
  expect_refused(document, [](Document& d) { d.set_speaker({SpeakerChoice::Kind::kMotionFrame, "", 0}); },
                 "needs a real-length motion file");
  expect_refused(document, [](Document& d) { d.set_speaker({SpeakerChoice::Kind::kMotionFrame, "/a.c2m", -1}); },
                 "motion frame -1");
  expect_refused(document, [](Document& d) { d.set_speaker({SpeakerChoice::Kind::kProfile, "", 0}); },
                 "needs a speaker profile file");
  expect_refused(document, [](Document& d) { d.set_speaker({SpeakerChoice::Kind::kNone, "/x.json", 0}); },
                 "takes no file");
}

TEST(Document, NewSpeechDropsTakesAndPins) {
  Document document = document_with_shape(kFrames);
  document.add_take(make_take("Take 1", kFrames, 1));
  document.set_current_take(1);
  document.set_pin(3, make_pose(1));
  document.set_audio("/data/speech/other.wav", TakeShape{kFrames, kPoseDim});
  EXPECT_TRUE(document.data().takes.empty());
  EXPECT_TRUE(document.data().pins.empty());
  EXPECT_EQ(document.data().current_take, kNoTake);
  EXPECT_EQ(document.data().next_take_id, 2);  // numbers stay used
  expect_refused(document, [](Document& d) { d.set_audio("/a.wav", TakeShape{kMaxTakeFrames + 1, kPoseDim}); },
                 "540001 frames is outside");
}

TEST(Document, AModelKeepsTakesOfTheSameShapeOnly) {
  Document document = document_with_shape(kFrames);
  document.add_take(make_take("Take 1", kFrames, 1));
  document.set_model("/data/models/other", TakeShape{kFrames, kPoseDim});
  EXPECT_EQ(document.data().takes.size(), 1u);
  document.set_model("/data/models/gesture", TakeShape{kFrames, 27});
  EXPECT_TRUE(document.data().takes.empty());
  expect_refused(document, [](Document& d) { d.set_model("/m", TakeShape{kFrames, 10}); }, "not a multiple of 3");
}

TEST(Document, ConstructionFromDataChecksEveryInvariant) {
  Document valid = document_with_shape(kFrames);
  valid.add_take(make_take("Take 1", kFrames, 1));
  valid.add_take(make_take("Take 2", kFrames, 2));
  const DocumentData good = valid.data();
  EXPECT_NO_THROW(Document{good});

  auto expect_invalid = [](DocumentData data, const std::string& expected) {
    try {
      Document{std::move(data)};
      ADD_FAILURE() << "expected an error containing '" << expected << "'";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  };
  DocumentData swapped = good;
  std::swap(swapped.takes[0], swapped.takes[1]);
  expect_invalid(swapped, "unique and ascending");
  DocumentData low_next = good;
  low_next.next_take_id = 2;
  expect_invalid(low_next, "next take id 2");
  DocumentData unknown_current = good;
  unknown_current.current_take = 4;
  expect_invalid(unknown_current, "current take 4");
  DocumentData pin_outside = good;
  pin_outside.pins[kFrames] = make_pose(1);
  expect_invalid(pin_outside, "pin at frame 40 is outside");
  DocumentData zero_bone = good;
  zero_bone.pins[2] = Pose(kPoseDim, 0.0f);
  expect_invalid(zero_bone, "bone 0 has zero length");
  DocumentData same_names = good;
  same_names.takes[1].name = "Take 1";
  expect_invalid(same_names, "already used by take 1");
  DocumentData too_long = good;
  too_long.take_shape.frames = kMaxTakeFrames + 1;
  expect_invalid(too_long, "540001 frames is outside");
  DocumentData radius = good;
  radius.pin_radius = -3;
  expect_invalid(radius, "pin radius -3");
}

TEST(Document, ComparesMotionsByContent) {
  Document a = document_with_shape(kFrames);
  Document b = document_with_shape(kFrames);
  a.add_take(make_take("Take 1", kFrames, 1));
  b.add_take(make_take("Take 1", kFrames, 1));  // same numbers, another handle
  EXPECT_NE(a.data().takes[0].unit.get(), b.data().takes[0].unit.get());
  EXPECT_TRUE(a == b);
  Document c = document_with_shape(kFrames);
  Take other = make_take("Take 1", kFrames, 2);
  other.settings.seed = 1;
  c.add_take(other);
  EXPECT_FALSE(a == c);
  Document d = document_with_shape(kFrames);
  Take asked_bf16 = make_take("Take 1", kFrames, 1);
  asked_bf16.settings.precision = Precision::kBf16;
  d.add_take(asked_bf16);
  EXPECT_FALSE(a == d) << "the precision asked for is one of a take's settings";
}

}  // namespace
}  // namespace c2g2::viewer
