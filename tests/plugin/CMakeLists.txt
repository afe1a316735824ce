# plugin/: retargeting, glTF / BVH export, mannequin, previews. Tests marked
# assets read the characters in ../shared/assets/characters and skip without
# them; where an executable mixes both, those tests have ThirdParty in their
# names and the others use the built-in mannequin.
add_library(c2g2_plugin_test_support STATIC plugin_test_support.cpp)
target_link_libraries(c2g2_plugin_test_support PUBLIC c2g2_plugin c2g2_offline c2g2_test_support)

c2g2_add_test(test_retarget_map SOURCES test_retarget_map.cpp LABELS unit LIBS c2g2_plugin_test_support)
c2g2_add_test(test_pose_capture SOURCES test_pose_capture.cpp LABELS unit LIBS c2g2_plugin_test_support)
c2g2_add_test(test_body_correction SOURCES test_body_correction.cpp LABELS unit TEST_LABELS ThirdParty assets LIBS c2g2_plugin_test_support)
c2g2_add_test(test_proportion_fit SOURCES test_proportion_fit.cpp LABELS unit TEST_LABELS ThirdParty assets LIBS c2g2_plugin_test_support)
c2g2_add_test(test_map_detection SOURCES test_map_detection.cpp LABELS unit LIBS c2g2_plugin_test_support)
c2g2_add_test(test_retarget_characters SOURCES test_retarget_characters.cpp LABELS unit assets LIBS c2g2_plugin_test_support)

# The glTF-Validator runner; the test skips when tools/setup.sh has not installed it.
add_library(c2g2_gltf_validator STATIC gltf_validator.cpp)
target_link_libraries(c2g2_gltf_validator PUBLIC c2g2_plugin_test_support nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(c2g2_gltf_validator PRIVATE
  C2G2_GLTF_VALIDATOR_DIR="${PROJECT_SOURCE_DIR}/tools/node_modules/gltf-validator"
  C2G2_GLTF_VALIDATOR_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/gltf_validate.js")
c2g2_add_test(test_gltf_export SOURCES test_gltf_export.cpp LABELS unit tool TEST_LABELS ThirdParty assets
              LIBS c2g2_plugin_test_support c2g2_gltf_validator TinyGLTF::TinyGLTF)
c2g2_add_test(test_gltf_reader SOURCES test_gltf_reader.cpp LABELS unit LIBS c2g2_plugin)
c2g2_add_test(test_bvh_export SOURCES test_bvh_export.cpp LABELS unit TEST_LABELS ThirdParty assets LIBS c2g2_plugin_test_support)
c2g2_add_test(test_mannequin SOURCES test_mannequin.cpp LABELS unit tool LIBS c2g2_plugin_test_support c2g2_gltf_validator)
c2g2_add_test(test_pose_layering SOURCES test_pose_layering.cpp LABELS unit TEST_LABELS ThirdParty assets LIBS c2g2_plugin_test_support)
c2g2_add_test(test_retarget_job SOURCES test_retarget_job.cpp LABELS unit LIBS c2g2_plugin_test_support PkgConfig::STB)

# `c2g2 retarget` end to end; needs the c2g2 binary (which links libtorch).
c2g2_add_test(test_retarget_cli SOURCES test_retarget_cli.cpp LABELS tool TEST_LABELS ThirdParty assets LIBS c2g2_plugin_test_support)
target_compile_definitions(test_retarget_cli PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>")
add_dependencies(test_retarget_cli c2g2)

# `c2g2 generate --character` end to end on the shipped model pack.
c2g2_add_test(test_generate_character_cli SOURCES test_generate_character_cli.cpp LABELS tool
              TEST_LABELS "ThirdParty|HandsOutOfTheBody" assets "HandsOutOfTheBody" slow
              LIBS c2g2_plugin_test_support c2g2_test_speech)
target_compile_definitions(test_generate_character_cli PRIVATE C2G2_CLI_PATH="$<TARGET_FILE:c2g2>")
add_dependencies(test_generate_character_cli c2g2)
