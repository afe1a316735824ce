# Timeline and audio tests: pure view math and waveform pyramid, the widget
# driven headless through a bare ImGui context, OpenAL playback.
c2g2_viewer_add_test(c2g2_viewer_timeline_math_test
  SOURCES timeline_view_test.cpp ruler_ticks_test.cpp timeline_hit_test_test.cpp timeline_scrollbar_test.cpp
  LABELS timeline
  LIBS c2g2_viewer_timeline)
c2g2_viewer_add_test(c2g2_viewer_waveform_test
  SOURCES waveform_summary_test.cpp onset_markers_test.cpp onset_detection_test.cpp
  LABELS timeline
  LIBS c2g2_viewer_timeline)
c2g2_viewer_add_test(c2g2_viewer_timeline_widget_test
  SOURCES timeline_widget_test.cpp
  LABELS timeline
  LIBS c2g2_viewer_timeline)
c2g2_viewer_add_test(c2g2_viewer_audio_test
  SOURCES audio_player_test.cpp
  LABELS timeline audio
  LIBS c2g2_viewer_audio)
c2g2_viewer_add_test(c2g2_viewer_audio_wave_output_test
  SOURCES audio_wave_output_test.cpp
  LABELS timeline audio
  LIBS c2g2_viewer_audio)
foreach(test c2g2_viewer_timeline_math_test c2g2_viewer_waveform_test c2g2_viewer_timeline_widget_test
             c2g2_viewer_audio_test c2g2_viewer_audio_wave_output_test)
  target_compile_options(${test} PRIVATE -Wall -Wextra -Wpedantic)
endforeach()
