# c2g2_viewer_document: what the viewer edits and keeps (takes, pins, speaker,
# undo history, session files), the background generation worker and live
# mode's stream driver. Plain C++ over the public C ABI: no GL, no ImGui.
add_library(c2g2_viewer_document STATIC
  sdk_handles.cpp
  motion_data.cpp
  document.cpp
  precision_words.cpp
  run_precision.cpp
  history.cpp
  session_file_reader.cpp
  session_file.cpp
  generation_job.cpp
  session_configuration.cpp
  generation_worker.cpp
  live_stream_job.cpp)
target_include_directories(c2g2_viewer_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(c2g2_viewer_document
  PUBLIC c2g2::c2g2 Threads::Threads
  PRIVATE c2g2_viewer_io c2g2_file_io)
target_compile_options(c2g2_viewer_document PRIVATE -Wall -Wextra -Wpedantic)
