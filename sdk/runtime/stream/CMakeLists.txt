# Live streams: speech pushed in chunks, gestures read back within a set
# latency. Torch-free; the hops' sampling is sampler/rolling_window.
c2g2_sources(c2g2_runtime live_speech.cpp stream_plan.cpp gesture_stream.cpp)
