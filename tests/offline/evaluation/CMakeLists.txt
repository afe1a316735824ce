# Tests of sdk/offline/evaluation/: c2g2 eval.
c2g2_add_test(test_evaluation SOURCES test_evaluation.cpp OFFLINE TORCH LABELS unit LIBS c2g2_test_training)
