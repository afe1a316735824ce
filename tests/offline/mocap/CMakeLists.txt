# Tests of sdk/offline/mocap/: BVH and SMPL-X import.
c2g2_add_test(test_mocap_bvh SOURCES test_mocap_bvh.cpp OFFLINE LABELS unit)
c2g2_add_test(test_mocap_import SOURCES test_mocap_import.cpp OFFLINE LABELS unit)
c2g2_add_test(test_mocap_npz SOURCES test_mocap_npz.cpp OFFLINE LABELS unit LIBS PkgConfig::LIBZIP)
c2g2_add_test(test_mocap_assets SOURCES test_mocap_assets.cpp OFFLINE LABELS unit assets)
