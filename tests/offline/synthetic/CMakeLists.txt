# Tests of sdk/offline/synthetic/: the synthetic corpus.
c2g2_add_test(test_synthetic SOURCES test_synthetic_corpus.cpp OFFLINE LABELS unit
              TEST_LABELS "^SyntheticCorpus.TextSpeakers" slow)
c2g2_add_test(test_synthetic_dataset SOURCES test_synthetic_dataset.cpp OFFLINE LABELS unit
              TEST_LABELS "AcrossProcesses" slow)
