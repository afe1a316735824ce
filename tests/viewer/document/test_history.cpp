// Undo and redo over sequences of document edits.
#include <gtest/gtest.h>

#include <stdexcept>

#include "document/history.h"
#include "document_test_support.h"

namespace c2g2::viewer {
namespace {

using test::document_with_shape;
using test::make_pose;
using test::make_take;

constexpr int64_t kFrames = 30;

History history_with_speech() { return History(document_with_shape(kFrames)); }

void add_take(History& history, const std::string& name, uint32_t seed) {
  history.apply("Add take", [&](Document& d) { d.set_current_take(d.add_take(make_take(name, kFrames, seed))); });
}

TEST(History, UndoesAndRedoesWithTheEditsLabels) {
  History history = history_with_speech();
  EXPECT_FALSE(history.can_undo());
  EXPECT_EQ(history.undo_label(), "");
  add_take(history, "Take 1", 1);
  history.apply("Rename take", [](Document& d) { d.rename_take(1, "Opening"); });
  EXPECT_EQ(history.undo_label(), "Rename take");

  EXPECT_TRUE(history.undo());
  EXPECT_EQ(history.document().take(1).name, "Take 1");
  EXPECT_EQ(history.undo_label(), "Add take");
  EXPECT_EQ(history.redo_label(), "Rename take");
  EXPECT_TRUE(history.undo());
  EXPECT_TRUE(history.document().data().takes.empty());
  EXPECT_FALSE(history.undo());

  EXPECT_TRUE(history.redo());
  EXPECT_TRUE(history.redo());
  EXPECT_EQ(history.document().take(1).name, "Opening");
  EXPECT_FALSE(history.redo());
  EXPECT_EQ(history.redo_label(), "");
}

TEST(History, AnEditAfterUndoDropsTheRedoTail) {
  History history = history_with_speech();
  add_take(history, "Take 1", 1);
  add_take(history, "Take 2", 2);
  add_take(history, "Take 3", 3);
  history.undo();
  history.undo();
  EXPECT_EQ(history.redo_depth(), 2u);
  history.apply("Set pin radius", [](Document& d) { d.set_pin_radius(4); });
  EXPECT_FALSE(history.can_redo());
  EXPECT_EQ(history.document().data().takes.size(), 1u);
  EXPECT_EQ(history.document().data().pin_radius, 4);
  history.undo();
  EXPECT_EQ(history.document().data().pin_radius, 0);  // the model's default
  EXPECT_EQ(history.document().data().takes.size(), 1u);
}

TEST(History, ARefusedEditRecordsNothing) {
  History history = history_with_speech();
  add_take(history, "Take 1", 1);
  history.undo();
  const Document before = history.document();
  EXPECT_THROW(history.apply("Set pin", [](Document& d) { d.set_pin(kFrames, make_pose(1)); }), std::runtime_error);
  EXPECT_TRUE(history.document() == before);
  EXPECT_EQ(history.undo_depth(), 0u);
  EXPECT_EQ(history.redo_depth(), 1u);  // the redo tail survives a refused edit
}

TEST(History, AnEditThatChangesNothingRecordsNothing) {
  History history = history_with_speech();
  add_take(history, "Take 1", 1);
  EXPECT_FALSE(history.apply("Select take", [](Document& d) { d.set_current_take(1); }));
  EXPECT_EQ(history.undo_depth(), 1u);
  EXPECT_EQ(history.undo_label(), "Add take");
}

TEST(History, KeepsABoundedNumberOfSteps) {
  History history(document_with_shape(kFrames), 3);
  for (int64_t radius = 1; radius <= 5; ++radius)
    history.apply("Set pin radius", [&](Document& d) { d.set_pin_radius(radius); });
  EXPECT_EQ(history.undo_depth(), 3u);
  while (history.undo()) {
  }
  EXPECT_EQ(history.document().data().pin_radius, 2);  // steps to 1 and 2 were dropped, the oldest first
  EXPECT_THROW(History(Document(), 0), std::runtime_error);
}

TEST(History, KnowsWhetherTheSavedStateIsShown) {
  History history = history_with_speech();
  EXPECT_FALSE(history.is_modified());
  add_take(history, "Take 1", 1);
  EXPECT_TRUE(history.is_modified());
  history.mark_saved();
  EXPECT_FALSE(history.is_modified());
  history.apply("Set pin", [](Document& d) { d.set_pin(2, make_pose(1)); });
  EXPECT_TRUE(history.is_modified());
  history.undo();
  EXPECT_FALSE(history.is_modified());
  history.undo();
  EXPECT_TRUE(history.is_modified());
  history.redo();
  EXPECT_FALSE(history.is_modified());
}

TEST(History, ResetStartsOver) {
  History history = history_with_speech();
  add_take(history, "Take 1", 1);
  history.undo();
  history.reset(Document());
  EXPECT_FALSE(history.can_undo());
  EXPECT_FALSE(history.can_redo());
  EXPECT_FALSE(history.is_modified());
  EXPECT_TRUE(history.document() == Document());
}

// Every kind of edit the viewer makes, undone to the start and redone to the end.
TEST(History, UndoesEveryKindOfEditInSequence) {
  History history = history_with_speech();
  std::vector<Document> states{history.document()};
  auto edit = [&](const std::string& label, const std::function<void(Document&)>& change) {
    ASSERT_TRUE(history.apply(label, change)) << label;
    states.push_back(history.document());
  };
  edit("Add take", [](Document& d) { d.add_take(make_take("Take 1", kFrames, 1)); });
  edit("Select take", [](Document& d) { d.set_current_take(1); });
  edit("Rename take", [](Document& d) { d.rename_take(1, "First"); });
  edit("Add pin", [](Document& d) { d.set_pin(5, make_pose(1)); });
  edit("Move pin", [](Document& d) { d.move_pin(5, 12); });
  edit("Set pin radius", [](Document& d) { d.set_pin_radius(5); });
  edit("Set speaker", [](Document& d) { d.set_speaker({SpeakerChoice::Kind::kCharacterBones, "", 0}); });
  edit("In-between", [](Document& d) {
    Take take = make_take("First in-between 1", kFrames, 2);
    take.origin = TakeOrigin{TakeOrigin::Kind::kInbetween, 1, 8, 16};
    d.set_current_take(d.add_take(take));
  });
  edit("Compare takes", [](Document& d) { d.set_comparison_take(1); });
  edit("Remove pin", [](Document& d) { d.remove_pin(12); });
  edit("Remove take", [](Document& d) { d.remove_take(1); });
  edit("Set character", [](Document& d) { d.set_character("/data/hero.glb"); });

  for (size_t i = states.size() - 1; i > 0; --i) {
    ASSERT_TRUE(history.undo());
    EXPECT_TRUE(history.document() == states[i - 1]) << "after undoing step " << i;
  }
  EXPECT_FALSE(history.can_undo());
  for (size_t i = 1; i < states.size(); ++i) {
    ASSERT_TRUE(history.redo());
    EXPECT_TRUE(history.document() == states[i]) << "after redoing step " << i;
  }
  EXPECT_EQ(history.undo_label(), "Set character");
}

}  // namespace
}  // namespace c2g2::viewer
