# The viewer application: its controller on the real default model, scripted
# headless sessions of the c2g2-viewer executable (glTF exports, a golden UI
# screenshot, live mode, script errors) and a real window under Xvfb. The
# speech is made by the tests; only the golden UI screenshot reads
# ../shared/assets (its test has ThirdParty in the name).
find_package(TinyGLTF REQUIRED)
add_library(c2g2_viewer_app_test_support STATIC viewer_app_test_support.cpp)
target_link_libraries(c2g2_viewer_app_test_support PUBLIC GTest::gtest PRIVATE TinyGLTF::TinyGLTF)
target_include_directories(c2g2_viewer_app_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(c2g2_viewer_app_test_support PRIVATE
  C2G2_TEST_ASSETS_DIR="${C2G2_ASSETS_DIR}" C2G2_TEST_GOLDEN_DIR="${C2G2_GOLDEN_DIR}"
  C2G2_TEST_SOURCE_DIR="${C2G2_VIEWER_ROOT}"
  C2G2_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")

c2g2_viewer_add_test(viewer_app_controller_test SOURCES test_viewer_controller.cpp
  LABELS app LIBS c2g2_viewer_app c2g2_viewer_app_test_support)
c2g2_viewer_add_test(viewer_app_headless_test SOURCES test_viewer_headless.cpp
  LABELS app tool TEST_LABELS ThirdParty assets "^ViewerHeadless.ScriptMistakes" slow
  LIBS c2g2_viewer_app_test_support c2g2_viewer_golden_image c2g2_viewer_document_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(viewer_app_headless_test PRIVATE
  C2G2_SCRIPT_SCHEMA="${C2G2_VIEWER_ROOT}/assets_schema/viewer_script.schema.json")
c2g2_viewer_add_test(viewer_app_window_test SOURCES test_viewer_window.cpp
  LABELS app tool LIBS c2g2_viewer_app_test_support c2g2_viewer_render ENVIRONMENT "${c2g2_window_test_environment}")
foreach(test viewer_app_headless_test viewer_app_window_test)
  target_compile_definitions(${test} PRIVATE C2G2_VIEWER_EXE="$<TARGET_FILE:c2g2-viewer>")
  add_dependencies(${test} c2g2-viewer)
endforeach()
