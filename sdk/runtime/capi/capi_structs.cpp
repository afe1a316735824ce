#include "capi/capi_structs.h"

#include <cstddef>
#include <string>

#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"

namespace c2g2::capi {
namespace {

constexpr size_t kHeader = offsetof(c2g2_run_options, sampler);  // struct_size and reserved
static_assert(kHeader == 8, "every growing struct starts with struct_size and reserved");

// Indexed by C2G2_STRUCT_*; a reader needs every callback of its first version.
const StructLayout kLayouts[] = {
    {"c2g2_model_reader", sizeof(c2g2_model_reader), sizeof(c2g2_model_reader)},
    {"c2g2_run_options", kHeader, sizeof(c2g2_run_options)},
    {"c2g2_option_limits", kHeader, sizeof(c2g2_option_limits)},
    {"c2g2_retarget_options", kHeader, sizeof(c2g2_retarget_options)},
    {"c2g2_export_options", kHeader, sizeof(c2g2_export_options)},
    {"c2g2_character_load_options", kHeader, sizeof(c2g2_character_load_options)},
    {"c2g2_stream_options", kHeader, sizeof(c2g2_stream_options)},
};
static_assert(C2G2_STRUCT_MODEL_READER == 0 && C2G2_STRUCT_RUN_OPTIONS == 1 && C2G2_STRUCT_OPTION_LIMITS == 2 &&
                  C2G2_STRUCT_RETARGET_OPTIONS == 3 && C2G2_STRUCT_EXPORT_OPTIONS == 4 &&
                  C2G2_STRUCT_CHARACTER_LOAD_OPTIONS == 5 && C2G2_STRUCT_STREAM_OPTIONS == 6,
              "kLayouts follows the C2G2_STRUCT_* ids");

}  // namespace

const StructLayout& struct_layout(int32_t id) {
  if (id < 0 || id >= static_cast<int32_t>(sizeof kLayouts / sizeof kLayouts[0]))
    fail(ErrorCode::kInvalidArgument, "struct id " + std::to_string(id) + " is not a C2G2_STRUCT_* of this library");
  return kLayouts[id];
}

void require_struct_size(size_t struct_size, int32_t id, const char* argument) {
  const StructLayout& layout = struct_layout(id);
  if (struct_size < layout.min_size || struct_size > layout.size)
    fail(ErrorCode::kInvalidArgument,
         std::string(argument) + ": struct_size " + std::to_string(struct_size) + " is not a size of " + layout.name +
             " this library takes (" + std::to_string(layout.min_size) + " .. " + std::to_string(layout.size) +
             (struct_size > layout.size ? "; the program's header is newer than the library)" : ")"));
}

}  // namespace c2g2::capi
