// Shared by the viewer app tests: where the default model, speech and
// characters are, and reading an exported glTF animation back. The tests
// make the speech they need (speech_like_wav); only the tests on the
// third-party recordings and characters read ../shared/assets.
#pragma once

#include <string>
#include <vector>

namespace c2g2::viewer::testing {

std::string default_model_dir();
// ../shared/assets/<relative> (C2G2_ASSETS_DIR in the environment names
// ../shared/assets), or "" when the assets are absent.
std::string asset(const std::string& relative);
// Writes `seconds` of speech-like sound as DIR/speech.wav and returns its path.
std::string speech_like_wav(const std::string& dir, double seconds);
// A fresh folder under the test binary dir.
std::string fresh_dir(const std::string& name);

// One animation of an exported glTF: per channel (node, path) the output
// values, frames × components.
struct ExportedChannel {
  int node = -1;
  std::string path;  // "rotation", "translation"
  int components = 0;
  std::vector<float> values;
};
struct ExportedMarker {
  double time = 0;
  std::string kind;  // "stroke", "speech_onset"
};
struct ExportedAnimation {
  std::string name;
  int64_t frames = 0;
  std::vector<ExportedChannel> channels;
  std::vector<ExportedMarker> markers;  // extras.c2g2_markers, in file order
};
// The animation named `name` of a .glb; fails the test (and returns empty)
// when there is none.
ExportedAnimation read_exported_animation(const std::string& glb_path, const std::string& name);

// Runs a command line; returns its exit code, with stdout and stderr in `output`.
int run_command(const std::string& command, std::string& output);

}  // namespace c2g2::viewer::testing
