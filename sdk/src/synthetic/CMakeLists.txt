# The synthetic co-speech corpus (docs/synthetic_corpus.md): espeak-ng speech
# with procedural gestures, for development, tests and the default model.
target_sources(c2g2_core PRIVATE
  corpus_generator.cpp
  procedural_gesture.cpp
  sentence_generator.cpp
  speech_synth.cpp
  synthetic_dataset.cpp
  synthetic_speaker.cpp
  take_writer.cpp
  upper_body_rig.cpp
)
target_link_libraries(c2g2_core PRIVATE PkgConfig::ESPEAK_NG)
