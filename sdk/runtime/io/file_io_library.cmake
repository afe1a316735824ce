# c2g2_file_io: whole-file reads, atomic writes and depth-checked JSON parsing.
# They need no torch, so torch-free code links them without the runtime: the
# plugin's glTF reader, the viewer, and the viewer's standalone build (which
# includes this file from the source tree to build just this library).
get_filename_component(c2g2_file_io_root ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
add_library(c2g2_file_io STATIC ${c2g2_file_io_root}/io/atomic_file.cpp ${c2g2_file_io_root}/io/json_document.cpp)
target_include_directories(c2g2_file_io PUBLIC ${c2g2_file_io_root})
target_link_libraries(c2g2_file_io PUBLIC nlohmann_json::nlohmann_json)
