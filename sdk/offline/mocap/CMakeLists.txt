# Motion-capture import: BVH and SMPL-X .npz → TED Expressive motions.
c2g2_sources(c2g2_offline
  bvh_reader.cpp
  joint_map.cpp
  mocap_import.cpp
  npy_array.cpp
  npz_archive.cpp
  resample.cpp
  smplx_npz.cpp
)
target_link_libraries(c2g2_offline PRIVATE PkgConfig::LIBZIP)
