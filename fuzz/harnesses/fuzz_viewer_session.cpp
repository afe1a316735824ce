// A viewer session file's JSON text. Its take files are .c2m motions, which
// fuzz_motion_c2m covers; here every well-formed take reference reads as an
// empty motion, so the rest of the document is still reached.
#include "document/session_file_reader.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse<std::runtime_error>([&] {
    c2g2::viewer::read_session_data(c2g2::fuzz::input_bytes(data, size), "/fuzz/session.json",
                                    [](const std::string&) { return c2g2::viewer::MotionHandle(); });
  });
  return 0;
}
