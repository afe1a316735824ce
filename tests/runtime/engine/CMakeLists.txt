# Tests of sdk/runtime/engine/: the session (the front door) on the shipped
# model pack, with generated speech.
c2g2_add_test(test_gesture_session SOURCES test_gesture_session.cpp TORCH LABELS unit)
target_compile_definitions(test_gesture_session PRIVATE C2G2_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
