// The GL function loader against a fake get-proc-address (no GL needed).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "gl/gl_functions.h"

namespace c2g2::viewer {
namespace {

void fake_function() {}

TEST(GlLoader, NamesEveryMissingFunctionAndKeepsTheTable) {
  const std::set<std::string> missing = {"glBindSampler", "glDrawElementsBaseVertex"};
  try {
    load_gl_functions([&missing](const char* name) -> GlProc {
      return missing.count(name) ? nullptr : &fake_function;
    });
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("2 function(s)"), std::string::npos) << message;
    EXPECT_NE(message.find("glBindSampler"), std::string::npos) << message;
    EXPECT_NE(message.find("glDrawElementsBaseVertex"), std::string::npos) << message;
    EXPECT_EQ(message.find("glBindBuffer"), std::string::npos) << message;
  }
  EXPECT_FALSE(gl_functions_loaded());
  EXPECT_EQ(gl_functions.BindBuffer, nullptr);
}

TEST(GlLoader, FillsTheTableThatTheGlMacrosCall) {
  std::set<std::string> asked;
  load_gl_functions([&asked](const char* name) -> GlProc {
    asked.insert(name);
    return &fake_function;
  });
  EXPECT_TRUE(gl_functions_loaded());
  EXPECT_TRUE(asked.count("glBindBuffer"));
  EXPECT_TRUE(asked.count("glGetStringi"));
  EXPECT_TRUE(asked.count("glVertexAttribIPointer"));
  // glBindBuffer in GL code is the table's entry.
  EXPECT_EQ(reinterpret_cast<GlProc>(glBindBuffer), &fake_function);
  EXPECT_EQ(reinterpret_cast<GlProc>(gl_functions.Viewport), &fake_function);
}

TEST(GlLoader, RefusesAnEmptyGetProc) { EXPECT_THROW(load_gl_functions(GetProc()), std::runtime_error); }

}  // namespace
}  // namespace c2g2::viewer
