// A viewer script's JSON text (c2g2-viewer --headless --script).
#include "app/viewer_script_reader.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse<std::runtime_error>(
      [&] { c2g2::viewer::read_viewer_script(c2g2::fuzz::input_bytes(data, size), "/fuzz/script.json"); });
  return 0;
}
