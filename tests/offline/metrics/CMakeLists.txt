# Tests of sdk/offline/metrics/: BC, Fréchet distances, Diversity.
c2g2_add_test(test_metrics SOURCES test_metrics.cpp OFFLINE LABELS unit)
c2g2_add_test(test_bc_golden SOURCES test_beat_consistency.cpp OFFLINE LABELS golden)
c2g2_add_test(test_frechet_distance SOURCES test_frechet_distance.cpp OFFLINE LABELS unit)
c2g2_add_test(test_diversity SOURCES test_diversity.cpp OFFLINE LABELS unit)
