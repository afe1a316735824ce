# The evaluation metrics of the paper: Beat Consistency (its onsets come from
# runtime/audio), Fréchet distances, Diversity.
c2g2_sources(c2g2_offline
  beat_consistency.cpp
  diversity.cpp
  frechet_distance.cpp
  symmetric_eigen.cpp
)
