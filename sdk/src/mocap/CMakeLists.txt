# Motion-capture import: BVH and SMPL-X .npz → TED Expressive motions.
target_sources(c2g2_core PRIVATE
  bvh_reader.cpp
  joint_map.cpp
  mocap_import.cpp
  npy_array.cpp
  npz_archive.cpp
  resample.cpp
  rotations.cpp
  smplx_npz.cpp
)
# glm is header-only and appears in the mocap headers (source poses).
target_link_libraries(c2g2_core PUBLIC glm::glm PRIVATE PkgConfig::LIBZIP)
