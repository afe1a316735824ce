# Skeleton tables, direction-vector maths, rotations, motion files.
c2g2_sources(c2g2_runtime
  bone_vector_check.cpp
  crc32.cpp
  dir_vec.cpp
  motion_beats.cpp
  frame_steps.cpp
  motion.cpp
  motion_c2m.cpp
  motion_io.cpp
  motion_json.cpp
  provenance_json.cpp
  rotations.cpp
  skeleton.cpp
  speaker_profile.cpp
  ted_expressive_tables.cpp
  ted_gesture_tables.cpp
)
