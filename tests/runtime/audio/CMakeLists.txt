# Tests of sdk/runtime/audio/: speech loading, resampling, windowing, onset detection.
c2g2_add_test(test_audio SOURCES test_audio_load.cpp test_audio_windows.cpp LABELS unit LIBS PkgConfig::SNDFILE)
c2g2_add_test(test_audio_assets SOURCES test_audio_assets.cpp LABELS unit assets)
c2g2_add_test(test_onset_golden SOURCES test_onset_detection.cpp LABELS golden)
