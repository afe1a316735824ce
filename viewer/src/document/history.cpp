#include "document/history.h"

#include <stdexcept>

namespace c2g2::viewer {
namespace {
const std::string kNoLabel;
}

History::History(Document initial, size_t max_depth) : document_(std::move(initial)), max_depth_(max_depth) {
  if (max_depth_ < 1) throw std::runtime_error("undo history depth must be at least 1");
}

bool History::apply(const std::string& label, const std::function<void(Document&)>& edit) {
  Document edited = document_;
  edit(edited);
  if (edited == document_) return false;
  undo_.push_back(Step{label, std::move(document_), revision_});
  if (undo_.size() > max_depth_) undo_.pop_front();
  redo_.clear();
  document_ = std::move(edited);
  revision_ = next_revision_++;
  return true;
}

const std::string& History::undo_label() const { return undo_.empty() ? kNoLabel : undo_.back().label; }
const std::string& History::redo_label() const { return redo_.empty() ? kNoLabel : redo_.back().label; }

// The step a stack holds carries the label of the edit between its document
// and the other side, so undo and redo hand the label across unchanged.
bool History::undo() {
  if (undo_.empty()) return false;
  Step step = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back(Step{step.label, std::move(document_), revision_});
  document_ = std::move(step.document);
  revision_ = step.revision;
  return true;
}

bool History::redo() {
  if (redo_.empty()) return false;
  Step step = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back(Step{step.label, std::move(document_), revision_});
  document_ = std::move(step.document);
  revision_ = step.revision;
  return true;
}

void History::reset(Document document) {
  document_ = std::move(document);
  undo_.clear();
  redo_.clear();
  revision_ = next_revision_++;
  saved_revision_ = revision_;
}

}  // namespace c2g2::viewer
