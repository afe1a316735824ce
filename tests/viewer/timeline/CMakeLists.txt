# Timeline and audio tests: pure view math and waveform pyramid, the widget
# driven headless through a bare ImGui context, OpenAL playback.
c2g2_viewer_add_test(c2g2_viewer_timeline_math_test
  SOURCES test_timeline_view.cpp test_ruler_ticks.cpp test_timeline_hit_test.cpp test_timeline_scrollbar.cpp
  LABELS timeline
  LIBS c2g2_viewer_timeline)
c2g2_viewer_add_test(c2g2_viewer_waveform_test
  SOURCES test_waveform_summary.cpp test_onset_markers.cpp test_onset_detection.cpp
  LABELS timeline
  LIBS c2g2_viewer_timeline)
c2g2_viewer_add_test(c2g2_viewer_timeline_widget_test
  SOURCES test_timeline_widget.cpp
  LABELS timeline
  LIBS c2g2_viewer_timeline)
c2g2_viewer_add_test(c2g2_viewer_audio_test
  SOURCES test_audio_player.cpp
  LABELS timeline audio
  LIBS c2g2_viewer_audio)
c2g2_viewer_add_test(c2g2_viewer_audio_wave_output_test
  SOURCES test_audio_wave_output.cpp
  LABELS timeline audio
  LIBS c2g2_viewer_audio)
foreach(test c2g2_viewer_timeline_math_test c2g2_viewer_waveform_test c2g2_viewer_timeline_widget_test
             c2g2_viewer_audio_test c2g2_viewer_audio_wave_output_test)
  target_compile_options(${test} PRIVATE -Wall -Wextra -Wpedantic)
endforeach()
