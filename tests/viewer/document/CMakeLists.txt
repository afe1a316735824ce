# Tests of the viewer's document component: the document and its invariants,
# undo/redo, session files (round trip, bad files, schema) and the background
# generation worker and live mode's stream driver on the real default model.
if(NOT TARGET valijson)
  find_package(valijson REQUIRED)
endif()

add_library(c2g2_viewer_document_test_support STATIC document_test_support.cpp)
target_link_libraries(c2g2_viewer_document_test_support PUBLIC c2g2_viewer_document GTest::gtest nlohmann_json::nlohmann_json
  PRIVATE valijson)
target_include_directories(c2g2_viewer_document_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(c2g2_viewer_document_test_support PRIVATE
  C2G2_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}" C2G2_TEST_SOURCE_DIR="${C2G2_VIEWER_ROOT}")

set(document_test_libs c2g2_viewer_document_test_support c2g2_viewer_document nlohmann_json::nlohmann_json)

c2g2_viewer_add_test(viewer_document_test
  SOURCES test_sdk_handles.cpp test_document.cpp test_history.cpp
  LABELS document
  LIBS ${document_test_libs})

c2g2_viewer_add_test(viewer_session_file_test
  SOURCES test_session_file.cpp test_session_schema.cpp
  LABELS document
  LIBS ${document_test_libs})
target_compile_definitions(viewer_session_file_test PRIVATE
  C2G2_SESSION_SCHEMA="${C2G2_VIEWER_ROOT}/assets_schema/viewer_session.schema.json")

c2g2_viewer_add_test(viewer_generation_worker_test
  SOURCES test_generation_worker.cpp
  LABELS document
  LIBS ${document_test_libs})

c2g2_viewer_add_test(viewer_live_stream_job_test
  SOURCES test_live_stream_job.cpp
  LABELS document
  LIBS ${document_test_libs})
