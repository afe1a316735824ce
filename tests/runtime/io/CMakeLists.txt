# Tests of sdk/runtime/io/: safetensors, files read in place, model-pack manifests, the shipped model's files.
c2g2_add_test(test_safetensors SOURCES test_safetensors.cpp LABELS unit TEST_LABELS Golden golden)
c2g2_add_test(test_model_pack_manifest SOURCES test_model_pack_manifest.cpp LABELS unit)
c2g2_add_test(test_default_model_files SOURCES test_default_model_files.cpp LABELS unit)
target_compile_definitions(test_default_model_files PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
c2g2_add_test(test_mapped_file SOURCES test_mapped_file.cpp LABELS unit)
