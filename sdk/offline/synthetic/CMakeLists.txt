# The synthetic co-speech corpus (docs/synthetic_corpus.md): espeak-ng speech
# with procedural gestures, for development, tests and the default model.
c2g2_sources(c2g2_offline
  corpus_generator.cpp
  procedural_gesture.cpp
  sentence_generator.cpp
  speech_synth.cpp
  synthetic_dataset.cpp
  synthetic_speaker.cpp
  take_writer.cpp
  upper_body_rig.cpp
)
target_link_libraries(c2g2_offline PRIVATE PkgConfig::ESPEAK_NG)
