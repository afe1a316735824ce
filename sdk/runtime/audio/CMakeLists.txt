# Speech input: decoding (libsndfile), mixing and resampling to 16 kHz mono
# (libsamplerate), the official long-sequence windowing, and the speech onsets
# (librosa-exact) that the Beat Consistency metric and the viewer's timeline use.
c2g2_sources(c2g2_runtime
  audio_report.cpp
  audio_windows.cpp
  onset_detection.cpp
  real_fft.cpp
  resampler.cpp
  sound_file.cpp
  speech_audio.cpp
  speech_converter.cpp
  waveform.cpp
)
target_link_libraries(c2g2_runtime PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE)
