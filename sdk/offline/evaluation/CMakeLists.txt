# `c2g2 eval`: the paper's table for a pack on a dataset split, and its
# streamed rows.
c2g2_sources(c2g2_offline TORCH model_evaluation.cpp streamed_clips.cpp)
