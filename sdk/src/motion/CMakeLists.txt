# sources of sdk/src/motion: skeleton tables, direction-vector maths, motion files
target_sources(c2g2_core PRIVATE
  crc32.cpp
  dir_vec.cpp
  motion.cpp
  motion_c2m.cpp
  motion_io.cpp
  motion_json.cpp
  provenance_json.cpp
  skeleton.cpp
  speaker_profile.cpp
  ted_expressive_tables.cpp
  ted_gesture_tables.cpp
)
