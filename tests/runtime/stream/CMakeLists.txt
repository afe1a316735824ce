# Tests of sdk/runtime/stream/: live speech input, the stream's plan, and
# streams on the shipped model (chunking, threads, joins, silence, reads,
# bad input).
c2g2_add_test(test_stream_input SOURCES test_live_speech.cpp test_stream_plan.cpp LABELS unit)
c2g2_add_test(test_gesture_stream SOURCES test_gesture_stream.cpp TORCH LABELS unit LIBS c2g2_test_speech)
target_compile_definitions(test_gesture_stream PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
