c2g2_add_test(test_safetensors SOURCES test_safetensors.cpp LABELS unit)
