// Versions, the ABI checks and the compute threads of sessions that set none.
#include <string>

#include "c2g2/c2g2.h"
#include "capi/capi_guard.h"
#include "capi/capi_handles.h"
#include "capi/capi_structs.h"
#include "engine/gesture_session.h"

namespace c2g2::capi {
namespace {

static_assert(C2G2_INVALID_ARGUMENT == int(ErrorCode::kInvalidArgument) && C2G2_IO == int(ErrorCode::kIo) &&
                  C2G2_PARSE == int(ErrorCode::kParse) && C2G2_MODEL_INCOMPATIBLE == int(ErrorCode::kModelIncompatible) &&
                  C2G2_OUT_OF_MEMORY == int(ErrorCode::kOutOfMemory) && C2G2_CANCELLED == int(ErrorCode::kCancelled) &&
                  C2G2_INTERNAL == int(ErrorCode::kInternal) && C2G2_NOT_READY == int(ErrorCode::kNotReady),
              "C status codes map 1:1 onto c2g2::ErrorCode");

#define C2G2_STR2(x) #x
#define C2G2_STR(x) C2G2_STR2(x)
constexpr const char* kVersion =
    C2G2_STR(C2G2_VERSION_MAJOR) "." C2G2_STR(C2G2_VERSION_MINOR) "." C2G2_STR(C2G2_VERSION_PATCH);

}  // namespace
}  // namespace c2g2::capi

using namespace c2g2;
using namespace c2g2::capi;

extern "C" {

C2G2_API const char* c2g2_version_string(void) { return kVersion; }
C2G2_API int32_t c2g2_version_number(void) { return C2G2_VERSION_NUMBER; }
C2G2_API int32_t c2g2_abi_version(void) { return C2G2_ABI_VERSION; }

C2G2_API c2g2_status c2g2_check_abi(int32_t abi_version, size_t sizeof_model_reader) {
  return guarded("c2g2_check_abi", [&] {
    if (abi_version != C2G2_ABI_VERSION)
      fail(ErrorCode::kInvalidArgument, "the program was built for C2G2 ABI " + std::to_string(abi_version) +
                                            ", this library has ABI " + std::to_string(C2G2_ABI_VERSION) + " (" +
                                            kVersion + ")");
    require_struct_size(sizeof_model_reader, C2G2_STRUCT_MODEL_READER, "c2g2_model_reader");
  });
}

C2G2_API c2g2_status c2g2_check_struct_size(int32_t struct_id, size_t struct_size) {
  return guarded("c2g2_check_struct_size",
                 [&] { require_struct_size(struct_size, struct_id, struct_layout(struct_id).name); });
}

C2G2_API c2g2_status c2g2_set_compute_threads(int32_t threads) {
  return guarded("c2g2_set_compute_threads", [&] {
    set_default_session_threads(threads);
  });
}

}  // extern "C"
