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

c2g2_add_test(test_values SOURCES test_values.cpp LABELS robustness unit LIBS c2g2_robustness_support)
# Loads models/default, through the C++ loader and the C ABI.
c2g2_add_test(test_model_values SOURCES test_model_values.cpp TORCH LABELS robustness unit
              LIBS c2g2_robustness_support c2g2_capi)
