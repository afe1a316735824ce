// A one-line progress bar on stderr, drawn only when stderr is a terminal
// (scripts and logs get nothing); --quiet turns it off everywhere.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace c2g2::cli {

class ProgressBar {
 public:
  // `unit` names what the counts count.
  ProgressBar(std::string label, bool enabled, std::string unit = "steps");
  ~ProgressBar();
  // Redraws at most ~20 times a second; always returns true (never cancels).
  // `note` follows the counts (a training loss, say).
  bool update(int64_t done, int64_t total, const std::string& note = std::string());
  void finish();

 private:
  std::string label_, unit_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace c2g2::cli
