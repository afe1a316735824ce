// TED Gesture (10 joints, 9 bones): values of the official data_utils.py,
// transcribed from reference spec §2.1 and §2.3 digit for digit.
#include "motion/skeleton_tables.h"

namespace c2g2::detail {

SkeletonSpec make_ted_gesture_spec() {
  SkeletonSpec s;
  s.kind = SkeletonKind::kTedGesture;
  s.name = "ted_gesture";
  // Joints 4–6 sit at −x: the character's left in this right-handed, y-down,
  // face-+z frame (see skeleton.h).
  s.joint_names = {"spine",      "neck",       "nose",           "head_top",    "left_shoulder",
                   "left_elbow", "left_wrist", "right_shoulder", "right_elbow", "right_wrist"};
  s.bones = {
      {0, 1, 0.26}, {1, 2, 0.18}, {2, 3, 0.14}, {1, 4, 0.22}, {4, 5, 0.36},
      {5, 6, 0.33}, {1, 7, 0.22}, {7, 8, 0.36}, {8, 9, 0.33},
  };
  s.mean_dir_vec = {
      0.0154009f,  -0.9690125f, -0.0884354f,  // 0 spine → neck
      -0.0022264f, -0.8655276f, 0.4342174f,   // 1 neck → nose
      -0.0035145f, -0.8755367f, -0.4121039f,  // 2 nose → head_top
      -0.9236511f, 0.3061306f,  -0.0012415f,  // 3 neck → left_shoulder
      -0.5155854f, 0.8129665f,  0.0871897f,   // 4 left_shoulder → left_elbow
      0.2348464f,  0.1846561f,  0.8091402f,   // 5 left_elbow → left_wrist
      0.9271948f,  0.2960011f,  -0.013189f,   // 6 neck → right_shoulder
      0.5233978f,  0.8092403f,  0.0725451f,   // 7 right_shoulder → right_elbow
      -0.2037076f, 0.1924306f,  0.8196916f,   // 8 right_elbow → right_wrist
  };
  s.mean_pose = {
      0.0000306f,  0.0004946f,  0.0008437f,   // 0 spine
      0.0033759f,  -0.2051629f, -0.0143453f,  // 1 neck
      0.0031566f,  -0.3054764f, 0.0411491f,   // 2 nose
      0.0029072f,  -0.4254303f, -0.001311f,   // 3 head_top
      -0.1458413f, -0.1505532f, -0.0138192f,  // 4 left_shoulder
      -0.2835603f, 0.0670333f,  0.0107002f,   // 5 left_elbow
      -0.2280813f, 0.112117f,   0.2087789f,   // 6 left_wrist
      0.1523502f,  -0.1521499f, -0.0161503f,  // 7 right_shoulder
      0.291909f,   0.0644232f,  0.0040145f,   // 8 right_elbow
      0.2452035f,  0.1115339f,  0.2051307f,   // 9 right_wrist
  };
  s.axes = {"right", "down", "forward"};
  return s;
}

}  // namespace c2g2::detail
