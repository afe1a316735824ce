# Tests of sdk/offline/training/: training every stage.
c2g2_add_test(test_training SOURCES test_training.cpp OFFLINE LABELS unit LIBS c2g2_test_training)
target_compile_definitions(test_training PRIVATE C2G2_RECIPES_DIR="${PROJECT_SOURCE_DIR}/recipes")
c2g2_add_test(test_training_latents SOURCES test_training_latents.cpp OFFLINE TORCH LABELS unit LIBS c2g2_test_training)
c2g2_add_test(test_parameter_average SOURCES test_parameter_average.cpp OFFLINE TORCH LABELS unit)
c2g2_add_test(test_training_statistics SOURCES test_training_statistics.cpp OFFLINE TORCH LABELS unit LIBS c2g2_test_training)
