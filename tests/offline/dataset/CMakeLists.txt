# Tests of sdk/offline/dataset/: clip datasets.
c2g2_add_test(test_dataset SOURCES test_dataset_sampler.cpp test_dataset_files.cpp OFFLINE LABELS unit)
c2g2_add_test(test_dataset_assets SOURCES test_dataset_assets.cpp OFFLINE LABELS unit assets)
