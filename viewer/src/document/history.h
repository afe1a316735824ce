// Undo and redo of document edits, by whole snapshots: a document copy only
// copies handles to its immutable motions, so a snapshot is cheap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "document/document.h"

namespace c2g2::viewer {

class History {
 public:
  static constexpr size_t kDefaultDepth = 100;

  // `max_depth` (at least 1) bounds the undo steps kept; the oldest go first.
  explicit History(Document initial = Document(), size_t max_depth = kDefaultDepth);

  const Document& document() const { return document_; }

  // Runs `edit` on a copy of the document and, when it succeeds and changes
  // something, makes the copy current with `label` ("Rename take") as its
  // undo step and drops the redo steps. An edit that throws changes nothing
  // (the exception propagates); one that changes nothing records no step.
  // Returns whether a step was recorded.
  bool apply(const std::string& label, const std::function<void(Document&)>& edit);

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // The label of the step undo / redo would revert or repeat ("" when none):
  // a menu shows "Undo " + undo_label().
  const std::string& undo_label() const;
  const std::string& redo_label() const;
  // Both return false (and do nothing) when there is no step.
  bool undo();
  bool redo();
  size_t undo_depth() const { return undo_.size(); }
  size_t redo_depth() const { return redo_.size(); }

  // A new starting point (a loaded or new session): clears both stacks.
  void reset(Document document);

  // Whether the document differs from the state last marked saved (a state
  // undone past, or dropped from the history, counts as different).
  void mark_saved() { saved_revision_ = revision_; }
  bool is_modified() const { return revision_ != saved_revision_; }

 private:
  struct Step {
    std::string label;
    Document document;
    uint64_t revision;
  };

  Document document_;
  uint64_t revision_ = 0;
  uint64_t next_revision_ = 1;
  uint64_t saved_revision_ = 0;
  size_t max_depth_;
  std::deque<Step> undo_;  // oldest first
  std::vector<Step> redo_;  // next redo last
};

}  // namespace c2g2::viewer
