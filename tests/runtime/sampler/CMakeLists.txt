# Tests of sdk/runtime/sampler/: takes: windows, repainting, pins.
c2g2_add_test(test_take_generation SOURCES test_take_generation.cpp TORCH LABELS unit
              TEST_LABELS "^TakeGeneration.(PackBoneLengthBound|InbetweeningKeeps|LongTake|ProgressCovers)" slow)
c2g2_add_test(test_sampler_plan SOURCES test_repaint_regions.cpp test_generation_plan.cpp test_isa_setting.cpp
              test_precision_setting.cpp test_onednn_gemm.cpp LABELS unit)
