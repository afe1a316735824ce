# Tests of sdk/runtime/motion/: skeletons, direction vectors, motion files, speaker profiles.
c2g2_add_test(test_skeleton SOURCES test_skeleton.cpp LABELS unit)
c2g2_add_test(test_motion SOURCES test_motion.cpp LABELS unit)
c2g2_add_test(test_motion_io SOURCES test_motion_io.cpp LABELS unit)
c2g2_add_test(test_motion_golden SOURCES test_motion_golden.cpp LABELS golden)
c2g2_add_test(test_speaker_profile SOURCES test_speaker_profile.cpp LABELS unit)
