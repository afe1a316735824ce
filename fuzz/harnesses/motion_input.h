// The motion harnesses' one step: decode the input with the format's decoder
// and use an accepted motion as the SDK does (its own check, joint positions).
#pragma once

#include "fuzz_input.h"
#include "motion/motion_io.h"

namespace c2g2::fuzz {

using MotionDecoder = Motion (*)(const std::string& bytes, const std::string& label);

inline void read_motion_input(const uint8_t* data, size_t size, MotionDecoder decode, const std::string& label) {
  read_or_refuse([&] {
    const Motion m = decode(input_bytes(data, size), label);
    m.validate("decoded " + label);
    m.joint_positions();
  });
}

}  // namespace c2g2::fuzz
