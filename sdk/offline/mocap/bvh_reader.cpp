#include "mocap/bvh_reader.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "core/error.h"
#include "io/atomic_file.h"
#include "motion/rotations.h"

namespace c2g2 {
namespace {

constexpr const char* kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                         "Xrotation", "Yrotation", "Zrotation"};
// Deeper nesting than any real skeleton; bounds the parser's recursion.
constexpr int kMaxDepth = 256;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Whitespace-separated tokens with line numbers for error messages.
class Lexer {
 public:
  Lexer(const std::string& text, const std::string& label) : text_(text), label_(label) {}

  [[noreturn]] void error(const std::string& message) const {
    fail(ErrorCode::kParse, label_ + ": line " + std::to_string(line_) + ": " + message);
  }

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }

  std::string_view next(const std::string& expected) {
    if (at_end()) error("the file ends where " + expected + " should follow");
    const size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }

  void expect(std::string_view keyword) {
    const std::string_view got = next("'" + std::string(keyword) + "'");
    if (got != keyword) error("expected '" + std::string(keyword) + "', found '" + std::string(got) + "'");
  }

  double number(const std::string& what) {
    const std::string_view token = next(what);
    std::string_view digits = token;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec != std::errc() || end != digits.data() + digits.size())
      error(what + " '" + std::string(token) + "' is not a number");
    if (!std::isfinite(value)) error(what + " is " + std::string(token) + ", not a finite number");
    return value;
  }

  int64_t integer(const std::string& what) {
    const std::string_view token = next(what);
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
      error(what + " '" + std::string(token) + "' is not an integer");
    return value;
  }

  // Moves to the start of the next line; the rest of this one must be blank.
  // False when the file ends without a line end.
  bool end_line(const std::string& what) {
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      if (!is_space(text_[pos_])) error("unexpected text after " + what);
      ++pos_;
    }
    if (pos_ == text_.size()) return false;
    ++pos_;
    ++line_;
    return true;
  }

  size_t pos() const { return pos_; }
  int64_t line() const { return line_; }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  const std::string& text_;
  const std::string& label_;
  size_t pos_ = 0;
  int64_t line_ = 1;
};

class HierarchyParser {
 public:
  HierarchyParser(Lexer& lex, Bvh& bvh) : lex_(lex), bvh_(bvh) {}

  void parse() {
    lex_.expect("HIERARCHY");
    lex_.expect("ROOT");
    joint(-1, 0);
    const std::string_view next = lex_.next("'MOTION'");
    if (next == "ROOT") lex_.error("more than one ROOT; only single-skeleton files are supported");
    if (next != "MOTION") lex_.error("expected 'MOTION' after the hierarchy, found '" + std::string(next) + "'");
  }

 private:
  void add_name(const std::string& name) {
    if (name.empty() || name == "{" || name == "}") lex_.error("a joint needs a name");
    for (const BvhJoint& j : bvh_.joints)
      if (j.name == name) lex_.error("two joints are named '" + name + "'");
    if (static_cast<int>(bvh_.joints.size()) >= Bvh::kMaxJoints)
      lex_.error("more than " + std::to_string(Bvh::kMaxJoints) + " joints");
  }

  // After ROOT/JOINT: "<name> { OFFSET … CHANNELS … children }".
  void joint(int parent, int depth) {
    if (depth > kMaxDepth) lex_.error("joints nested more than " + std::to_string(kMaxDepth) + " deep");
    const std::string name(lex_.next("a joint name"));
    add_name(name);
    const int index = static_cast<int>(bvh_.joints.size());
    bvh_.joints.push_back({name, parent, false, glm::dvec3(0.0), {}, bvh_.channel_count});
    lex_.expect("{");
    bool has_offset = false, has_channels = false;
    for (;;) {
      const std::string_view key = lex_.next("'}' closing joint '" + name + "'");
      if (key == "}") break;
      if (key == "OFFSET") {
        if (has_offset) lex_.error("joint '" + name + "' has two OFFSETs");
        has_offset = true;
        bvh_.joints[index].offset = offset(name);
      } else if (key == "CHANNELS") {
        if (has_channels) lex_.error("joint '" + name + "' has two CHANNELS lines");
        has_channels = true;
        channels(index);
      } else if (key == "JOINT") {
        require_header(name, has_offset, has_channels);
        joint(index, depth + 1);
      } else if (key == "End") {
        require_header(name, has_offset, has_channels);
        end_site(index);
      } else {
        lex_.error("unknown keyword '" + std::string(key) + "' in joint '" + name + "'");
      }
    }
    require_header(name, has_offset, has_channels);
  }

  void require_header(const std::string& name, bool has_offset, bool has_channels) {
    if (!has_offset) lex_.error("joint '" + name + "' has no OFFSET before its children or '}'");
    if (!has_channels) lex_.error("joint '" + name + "' has no CHANNELS before its children or '}'");
  }

  glm::dvec3 offset(const std::string& name) {
    glm::dvec3 v;
    for (int k = 0; k < 3; ++k) v[k] = lex_.number("OFFSET " + std::string(1, "xyz"[k]) + " of '" + name + "'");
    return v;
  }

  void channels(int index) {
    BvhJoint& j = bvh_.joints[static_cast<size_t>(index)];
    const int64_t n = lex_.integer("channel count of '" + j.name + "'");
    if (n < 0 || n > 6) lex_.error("joint '" + j.name + "' has " + std::to_string(n) + " channels; at most 6");
    for (int64_t i = 0; i < n; ++i) {
      const std::string_view token = lex_.next("channel " + std::to_string(i + 1) + " of '" + j.name + "'");
      int found = -1;
      for (int c = 0; c < 6; ++c)
        if (token == kChannelNames[c]) found = c;
      if (found < 0) lex_.error("unknown channel '" + std::string(token) + "' in joint '" + j.name + "'");
      for (BvhChannel have : j.channels)
        if (static_cast<int>(have) == found) lex_.error("joint '" + j.name + "' lists " + kChannelNames[found] + " twice");
      j.channels.push_back(static_cast<BvhChannel>(found));
    }
    j.first_channel = bvh_.channel_count;
    bvh_.channel_count += static_cast<int>(n);
  }

  // After "End": "Site { OFFSET x y z }".
  void end_site(int parent) {
    lex_.expect("Site");
    const std::string name = bvh_.joints[static_cast<size_t>(parent)].name + "_EndSite";
    add_name(name);
    lex_.expect("{");
    lex_.expect("OFFSET");
    const glm::dvec3 off = offset(name);
    const std::string_view close = lex_.next("'}' closing the End Site of '" + bvh_.joints[parent].name + "'");
    if (close != "}") lex_.error("an End Site holds only an OFFSET; found '" + std::string(close) + "'");
    bvh_.joints.push_back({name, parent, true, off, {}, bvh_.channel_count});
  }

  Lexer& lex_;
  Bvh& bvh_;
};

void parse_motion(Lexer& lex, Bvh& bvh, const std::string& text) {
  // Frame lines are counted by their values, so there must be some.
  if (bvh.channel_count == 0) lex.error("the hierarchy has no channels, so there is no motion to read");
  lex.end_line("'MOTION'");
  lex.expect("Frames:");
  const int64_t frames = lex.integer("the frame count");
  if (frames < 1) lex.error("Frames: " + std::to_string(frames) + "; a motion needs at least one frame");
  if (frames > Bvh::kMaxFrames)
    lex.error("Frames: " + std::to_string(frames) + " is more than the limit of " + std::to_string(Bvh::kMaxFrames));
  lex.end_line("the frame count");
  lex.expect("Frame");
  lex.expect("Time:");
  bvh.frame_time = lex.number("the frame time");
  // (0.1 ms, 1 min]: anything outside is a damaged header, not a capture rate.
  if (!(bvh.frame_time >= 1e-4 && bvh.frame_time <= 60))
    lex.error("Frame Time " + std::to_string(bvh.frame_time) + " s is outside [0.0001, 60]");
  lex.end_line("the frame time");

  // Every value takes at least two bytes ("0 "); a frame count the rest of
  // the file cannot hold is rejected before anything is allocated for it.
  const uint64_t needed = static_cast<uint64_t>(frames) * static_cast<uint64_t>(bvh.channel_count);
  const uint64_t left = text.size() - lex.pos();
  if (needed > 0 && needed > left / 2 + 1)
    lex.error("Frames: " + std::to_string(frames) + " × " + std::to_string(bvh.channel_count) +
              " channels cannot fit in the " + std::to_string(left) + " bytes left in the file (truncated?)");
  bvh.frames = frames;
  bvh.values.reserve(needed);

  int64_t frame = 0;
  while (!lex.at_end()) {
    if (frame == frames) lex.error("more frame lines than Frames: " + std::to_string(frames));
    const int64_t line = lex.line();
    for (int c = 0; c < bvh.channel_count; ++c) {
      if (lex.at_end() || lex.line() != line)
        lex.error("frame " + std::to_string(frame) + " has " + std::to_string(c) + " values, expected " +
                  std::to_string(bvh.channel_count));
      bvh.values.push_back(lex.number("value " + std::to_string(c) + " of frame " + std::to_string(frame)));
    }
    // A frame line cut short inside its last number would still parse; the
    // line end is what proves the line complete.
    if (!lex.end_line("the " + std::to_string(bvh.channel_count) + " values of frame " + std::to_string(frame)))
      lex.error("frame " + std::to_string(frame) + " has no line end (truncated file?)");
    ++frame;
  }
  if (frame < frames)
    lex.error("the file ends after " + std::to_string(frame) + " of Frames: " + std::to_string(frames) + " frames");
}

}  // namespace

const char* bvh_channel_name(BvhChannel channel) { return kChannelNames[static_cast<int>(channel)]; }

SourceSkeleton Bvh::skeleton() const {
  SourceSkeleton s;
  for (const BvhJoint& j : joints) {
    s.joint_names.push_back(j.name);
    s.parents.push_back(j.parent);
  }
  return s;
}

Bvh parse_bvh(const std::string& text, const std::string& label) {
  Lexer lex(text, label);
  Bvh bvh;
  HierarchyParser(lex, bvh).parse();
  parse_motion(lex, bvh, text);
  return bvh;
}

Bvh read_bvh(const std::string& path) { return parse_bvh(read_file(path, Bvh::kMaxFileBytes), path); }

void bvh_pose(const Bvh& bvh, int64_t frame, SourcePose& pose) {
  if (frame < 0 || frame >= bvh.frames)
    fail(ErrorCode::kInvalidArgument, "bvh_pose: frame " + std::to_string(frame) + " is outside [0, " +
                                          std::to_string(bvh.frames) + ")");
  const size_t n = bvh.joints.size();
  pose.positions.resize(n);
  pose.rotations.resize(n);
  const double* row = bvh.values.data() + static_cast<size_t>(frame) * static_cast<size_t>(bvh.channel_count);
  for (size_t i = 0; i < n; ++i) {
    const BvhJoint& j = bvh.joints[i];
    glm::dvec3 translation = j.offset;
    glm::dmat3 rotation(1.0);
    for (size_t c = 0; c < j.channels.size(); ++c) {
      const int kind = static_cast<int>(j.channels[c]);
      const double v = row[j.first_channel + static_cast<int>(c)];
      if (kind < 3)
        translation[kind] = v;
      else
        rotation = rotation * axis_rotation(kind - 3, v * (M_PI / 180.0));
    }
    if (j.parent < 0) {
      pose.positions[i] = translation;
      pose.rotations[i] = rotation;
    } else {
      const size_t p = static_cast<size_t>(j.parent);
      pose.positions[i] = pose.positions[p] + pose.rotations[p] * translation;
      pose.rotations[i] = pose.rotations[p] * rotation;
    }
  }
}

std::vector<double> bvh_world_positions(const Bvh& bvh) {
  const size_t n = bvh.joints.size();
  std::vector<double> out(static_cast<size_t>(bvh.frames) * n * 3);
  SourcePose pose;
  for (int64_t f = 0; f < bvh.frames; ++f) {
    bvh_pose(bvh, f, pose);
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) out[(static_cast<size_t>(f) * n + i) * 3 + k] = pose.positions[i][k];
  }
  return out;
}

}  // namespace c2g2
