# The bad-input suite: for each kind of input the SDK reads (model packs,
# motion, characters, audio, maps, profiles, pins, sessions, recipes,
# datasets, mocap), the classes of hostile input (empty, truncated, wrong
# type, NaN/Inf, absurd sizes, deep nesting, directories for files, missing
# files, unwritable outputs), each asserting a refusal, a message naming the
# file and the problem, no output file created and existing outputs left as
# they were. Label: robustness (plus unit or tool).
add_library(c2g2_robustness_support STATIC file_state.cpp)
target_include_directories(c2g2_robustness_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c2g2_robustness_support PUBLIC GTest::gtest)

c2g2_add_test(test_json_nesting SOURCES test_json_nesting.cpp OFFLINE TORCH LABELS robustness unit
              LIBS c2g2_robustness_support c2g2_plugin c2g2_capi)
c2g2_add_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp OFFLINE
              LIBS c2g2_plugin LABELS robustness unit)
