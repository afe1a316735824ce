// Parsing outside JSON safely. Every JSON file or buffer the SDK, the plugin
// and the viewer read goes through here: the nesting depth is checked on the
// raw text before nlohmann::json builds (and later copies, dumps or destroys)
// anything, because each of those recurses once per level and a few hundred
// kilobytes of brackets would otherwise overflow a host thread's stack.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace c2g2 {

// How deep arrays and objects may nest in any JSON the SDK reads. Our formats
// need fewer than 10 levels; 64 leaves room for user extras and keeps the
// recursion within a small stack (host worker threads may have 256 KiB).
constexpr int kMaxJsonDepth = 64;

// Throws kParse "<label>: JSON nests deeper than 64 levels (at byte N)" when
// `text` does. Strings and escapes are skipped, so brackets inside strings do
// not count; malformed text is left for the parser to report.
void check_json_depth(std::string_view text, const std::string& label);

// check_json_depth, then the parse; a syntax error becomes kParse
// "<label>: not valid JSON (<parser's message>)".
nlohmann::json parse_json_document(std::string_view text, const std::string& label);
nlohmann::ordered_json parse_ordered_json_document(std::string_view text, const std::string& label);

}  // namespace c2g2
