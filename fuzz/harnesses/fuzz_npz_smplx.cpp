// An SMPL-X .npz archive: the zip, its .npy members, the SMPL-X layout checks,
// then forward kinematics of its first frame.
#include "fuzz_input.h"
#include "mocap/smplx_npz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  c2g2::fuzz::read_or_refuse([&] {
    const c2g2::NpzFile npz = c2g2::parse_npz(c2g2::fuzz::input_bytes(data, size), "fuzz.npz",
                                              {"poses", "trans", "mocap_frame_rate", "mocap_framerate"});
    const c2g2::SmplxMotion motion = c2g2::smplx_motion_from_npz(npz, "fuzz.npz");
    c2g2::SourcePose pose;
    c2g2::smplx_pose(motion, 0, pose);
  });
  return 0;
}
