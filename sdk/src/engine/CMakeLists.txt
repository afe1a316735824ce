target_sources(c2g2_engine PRIVATE
  gesture_engine.cpp
)
