# c2g2_viewer_audio: speech playback through OpenAL, the clock the playhead
# follows; silent (and still a clock) when no audio device opens.
find_package(OpenAL REQUIRED)
add_library(c2g2_viewer_audio STATIC audio_player.cpp)
target_include_directories(c2g2_viewer_audio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(c2g2_viewer_audio PRIVATE OpenAL::OpenAL)
target_compile_options(c2g2_viewer_audio PRIVATE -Wall -Wextra -Wpedantic)
