// Hygiene of the public headers, read as text: they include nothing but
// <stdint.h>, <stddef.h> and each other, use no C++ and no bool, declare
// every function with C2G2_API inside extern "C", and never pass or return a
// struct by value.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The header without its comments, so prose cannot trip the checks.
std::string code_of(const std::string& text) {
  return std::regex_replace(std::regex_replace(text, std::regex(R"(/\*[\s\S]*?\*/)"), " "), std::regex(R"(//[^\n]*)"),
                            " ");
}

class PublicHeader : public ::testing::TestWithParam<const char*> {};

TEST_P(PublicHeader, IsPlainC) {
  const std::string text = read_text(GetParam());
  ASSERT_FALSE(text.empty()) << GetParam();
  const std::string code = code_of(text);
  const std::regex include_re(R"(#include\s*([<"][^>"]+[>"]))");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), include_re); it != std::sregex_iterator(); ++it) {
    const std::string inc = (*it)[1];
    EXPECT_TRUE(inc == "<stdint.h>" || inc == "<stddef.h>" || inc == "\"c2g2/c2g2.h\"") << GetParam() << ": " << inc;
  }
  for (const char* word : {"bool", "class", "namespace", "template", "std::", "nullptr", "true", "false"})
    EXPECT_FALSE(std::regex_search(code, std::regex(std::string("\\b") + word + "\\b")))
        << GetParam() << " uses '" << word << "'";
  EXPECT_NE(code.find("extern \"C\" {"), std::string::npos);
  // Every function is exported and returns a scalar or a pointer, never a
  // struct; the only others are the static inline helpers behind
  // C2G2_CHECK_ABI() (named with a trailing underscore, never exported).
  const std::regex declaration_re(R"(\n(\w[^\n(]*?)\b(c2g2_[a-z0-9_]+)\()");
  const std::regex allowed_re(R"(C2G2_API (void|c2g2_status|int32_t|const char\*) )");
  int declarations = 0;
  for (auto it = std::sregex_iterator(code.begin(), code.end(), declaration_re); it != std::sregex_iterator(); ++it) {
    const std::string head = (*it)[1], name = (*it)[2];
    if (head.rfind("typedef", 0) == 0 || head.rfind("#", 0) == 0) continue;
    if (head == "static inline c2g2_status " && name.back() == '_') continue;
    ++declarations;
    EXPECT_TRUE(std::regex_match(head, allowed_re)) << GetParam() << ": '" << head << "'";
  }
  EXPECT_GT(declarations, 20) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(CApi, PublicHeader, ::testing::Values(C2G2_HEADER, C2G2_PLUGIN_HEADER));

}  // namespace
