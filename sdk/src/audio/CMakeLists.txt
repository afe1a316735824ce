# Speech input: decoding (libsndfile), mixing and resampling to 16 kHz mono
# (libsamplerate), and the official long-sequence windowing.
target_sources(c2g2_core PRIVATE
  audio_report.cpp
  audio_windows.cpp
  resampler.cpp
  sound_file.cpp
  speech_audio.cpp
  speech_converter.cpp
)
target_link_libraries(c2g2_core PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE)
