# c2g2_viewer_io: whole-file reads with a size limit and atomic writes (temp
# file + rename), shared by sessions, PNG files and scripts.
add_library(c2g2_viewer_io STATIC file_io.cpp)
target_include_directories(c2g2_viewer_io PUBLIC ${C2G2_VIEWER_ROOT}/viewer/src)
target_compile_options(c2g2_viewer_io PRIVATE -Wall -Wextra)
