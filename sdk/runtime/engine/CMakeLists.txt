# The C++ front door: load a pack, generate, in-between (torch-free header).
c2g2_sources(c2g2_runtime TORCH
  gesture_engine.cpp
)
