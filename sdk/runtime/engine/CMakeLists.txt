# The C++ front door: load a pack, plan and run generation and in-betweening
# (torch-free headers), and the session the C ABI and the CLI use.
c2g2_sources(c2g2_runtime TORCH gesture_engine.cpp)
c2g2_sources(c2g2_runtime gesture_session.cpp)
