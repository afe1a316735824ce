# sources of sdk/src/metrics: evaluation metrics of the paper (Beat
# Consistency with its librosa-compatible onset detection)
target_sources(c2g2_core PRIVATE
  beat_consistency.cpp
  diversity.cpp
  frechet_distance.cpp
  onset_detection.cpp
  real_fft.cpp
  symmetric_eigen.cpp
)
