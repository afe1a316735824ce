// TED Expressive (43 joints, 42 bones): values of the official
// data_utils_expressive.py, transcribed from reference spec §2.1 and §2.3
// digit for digit. Joint order is the ExPose/SMPL-X selection of §10.3.
#include "motion/skeleton_tables.h"

namespace c2g2::detail {

SkeletonSpec make_ted_expressive_spec() {
  SkeletonSpec s;
  s.kind = SkeletonKind::kTedExpressive;
  s.name = "ted_expressive";
  s.joint_names = {"spine",         "neck",           "left_shoulder",  "right_shoulder", "left_elbow",
                   "right_elbow",   "left_wrist",     "right_wrist",    "left_index_1",   "left_index_2",
                   "left_index_3",  "left_middle_1",  "left_middle_2",  "left_middle_3",  "left_pinky_1",
                   "left_pinky_2",  "left_pinky_3",   "left_ring_1",    "left_ring_2",    "left_ring_3",
                   "left_thumb_1",  "left_thumb_2",   "left_thumb_3",   "right_index_1",  "right_index_2",
                   "right_index_3", "right_middle_1", "right_middle_2", "right_middle_3", "right_pinky_1",
                   "right_pinky_2", "right_pinky_3",  "right_ring_1",   "right_ring_2",   "right_ring_3",
                   "right_thumb_1", "right_thumb_2",  "right_thumb_3",  "nose",           "right_eye",
                   "left_eye",      "right_ear",      "left_ear"};
  s.bones = {
      {0, 1, 0.26},     // 0 spine → neck
      {1, 2, 0.22},     // 1 neck → left_shoulder
      {1, 3, 0.22},     // 2 neck → right_shoulder
      {2, 4, 0.36},     // 3 left_shoulder → left_elbow
      {4, 6, 0.33},     // 4 left_elbow → left_wrist
      {6, 8, 0.137},    // 5 left_wrist → left_index_1
      {8, 9, 0.044},    // 6 left_index_1 → left_index_2
      {9, 10, 0.031},   // 7 left_index_2 → left_index_3
      {6, 11, 0.144},   // 8 left_wrist → left_middle_1
      {11, 12, 0.042},  // 9 left_middle_1 → left_middle_2
      {12, 13, 0.033},  // 10 left_middle_2 → left_middle_3
      {6, 14, 0.127},   // 11 left_wrist → left_pinky_1
      {14, 15, 0.027},  // 12 left_pinky_1 → left_pinky_2
      {15, 16, 0.026},  // 13 left_pinky_2 → left_pinky_3
      {6, 17, 0.134},   // 14 left_wrist → left_ring_1
      {17, 18, 0.039},  // 15 left_ring_1 → left_ring_2
      {18, 19, 0.033},  // 16 left_ring_2 → left_ring_3
      {6, 20, 0.068},   // 17 left_wrist → left_thumb_1
      {20, 21, 0.042},  // 18 left_thumb_1 → left_thumb_2
      {21, 22, 0.036},  // 19 left_thumb_2 → left_thumb_3
      {3, 5, 0.36},     // 20 right_shoulder → right_elbow
      {5, 7, 0.33},     // 21 right_elbow → right_wrist
      {7, 23, 0.137},   // 22 right_wrist → right_index_1
      {23, 24, 0.044},  // 23 right_index_1 → right_index_2
      {24, 25, 0.031},  // 24 right_index_2 → right_index_3
      {7, 26, 0.144},   // 25 right_wrist → right_middle_1
      {26, 27, 0.042},  // 26 right_middle_1 → right_middle_2
      {27, 28, 0.033},  // 27 right_middle_2 → right_middle_3
      {7, 29, 0.127},   // 28 right_wrist → right_pinky_1
      {29, 30, 0.027},  // 29 right_pinky_1 → right_pinky_2
      {30, 31, 0.026},  // 30 right_pinky_2 → right_pinky_3
      {7, 32, 0.134},   // 31 right_wrist → right_ring_1
      {32, 33, 0.039},  // 32 right_ring_1 → right_ring_2
      {33, 34, 0.033},  // 33 right_ring_2 → right_ring_3
      {7, 35, 0.068},   // 34 right_wrist → right_thumb_1
      {35, 36, 0.042},  // 35 right_thumb_1 → right_thumb_2
      {36, 37, 0.036},  // 36 right_thumb_2 → right_thumb_3
      {1, 38, 0.18},    // 37 neck → nose
      {38, 39, 0.14},   // 38 nose → right_eye
      {38, 40, 0.14},   // 39 nose → left_eye
      {39, 41, 0.15},   // 40 right_eye → right_ear
      {40, 42, 0.15},   // 41 left_eye → left_ear
  };
  s.mean_dir_vec = {
      -0.0737964f, -0.9968923f, -0.1082858f,  // 0 spine → neck
      0.9111595f,  0.2399522f,  -0.102547f,   // 1 neck → left_shoulder
      -0.8936886f, 0.3131501f,  -0.1039348f,  // 2 neck → right_shoulder
      0.2093927f,  0.958293f,   0.0824881f,   // 3 left_shoulder → left_elbow
      -0.1689021f, -0.0353824f, -0.7588258f,  // 4 left_elbow → left_wrist
      -0.2794763f, -0.2495191f, -0.614666f,   // 5 left_wrist → left_index_1
      -0.3877234f, 0.005006f,   -0.5301695f,  // 6 left_index_1 → left_index_2
      -0.5098616f, 0.2257808f,  0.0053111f,   // 7 left_index_2 → left_index_3
      -0.2393621f, -0.1022204f, -0.6583039f,  // 8 left_wrist → left_middle_1
      -0.4992898f, 0.1228059f,  -0.3292085f,  // 9 left_middle_1 → left_middle_2
      -0.4753748f, 0.2132857f,  0.1742853f,   // 10 left_middle_2 → left_middle_3
      -0.2062069f, 0.2305175f,  -0.5897119f,  // 11 left_wrist → left_pinky_1
      -0.5452555f, 0.1303197f,  -0.2181693f,  // 12 left_pinky_1 → left_pinky_2
      -0.5221036f, 0.1211322f,  0.1337591f,   // 13 left_pinky_2 → left_pinky_3
      -0.2164441f, 0.0743345f,  -0.6464546f,  // 14 left_wrist → left_ring_1
      -0.5284583f, 0.0457585f,  -0.319634f,   // 15 left_ring_1 → left_ring_2
      -0.5074904f, 0.1537192f,  0.1365934f,   // 16 left_ring_2 → left_ring_3
      -0.4354402f, -0.3836682f, -0.3850554f,  // 17 left_wrist → left_thumb_1
      -0.4927187f, -0.2417618f, -0.3054556f,  // 18 left_thumb_1 → left_thumb_2
      -0.3556116f, -0.281753f,  -0.5164358f,  // 19 left_thumb_2 → left_thumb_3
      -0.3064435f, 0.9284261f,  -0.067134f,   // 20 right_shoulder → right_elbow
      0.2764367f,  0.006997f,   -0.7365526f,  // 21 right_elbow → right_wrist
      0.2421269f,  -0.225798f,  -0.6387642f,  // 22 right_wrist → right_index_1
      0.3788997f,  0.0283412f,  -0.5451686f,  // 23 right_index_1 → right_index_2
      0.5753376f,  0.1935219f,  0.0632555f,   // 24 right_index_2 → right_index_3
      0.2122412f,  -0.0624179f, -0.6755542f,  // 25 right_wrist → right_middle_1
      0.5212831f,  0.1043523f,  -0.345288f,   // 26 right_middle_1 → right_middle_2
      0.5443628f,  0.128029f,   0.2073687f,   // 27 right_middle_2 → right_middle_3
      0.2197118f,  0.2821399f,  -0.580695f,   // 28 right_wrist → right_pinky_1
      0.573988f,   0.0786667f,  -0.2133071f,  // 29 right_pinky_1 → right_pinky_2
      0.5532452f,  -0.0006157f, 0.1598754f,   // 30 right_pinky_2 → right_pinky_3
      0.2093099f,  0.124119f,   -0.6504359f,  // 31 right_wrist → right_ring_1
      0.5465003f,  0.0114155f,  -0.3203954f,  // 32 right_ring_1 → right_ring_2
      0.5512083f,  0.0489287f,  0.1676814f,   // 33 right_ring_2 → right_ring_3
      0.4190787f,  -0.4018607f, -0.3912126f,  // 34 right_wrist → right_thumb_1
      0.4841548f,  -0.2668508f, -0.3557675f,  // 35 right_thumb_1 → right_thumb_2
      0.3416916f,  -0.2419564f, -0.5509825f,  // 36 right_thumb_2 → right_thumb_3
      0.0485515f,  -0.6343101f, -0.6817347f,  // 37 neck → nose
      -0.4705639f, -0.6380668f, 0.4641643f,   // 38 nose → right_eye
      0.4540192f,  -0.6486361f, 0.4604001f,   // 39 nose → left_eye
      -0.3256226f, 0.1883097f,  0.8057457f,   // 40 right_eye → right_ear
      0.3257385f,  0.1292366f,  0.815372f,    // 41 left_eye → left_ear
  };
  s.mean_pose = {
      -0.0046788f, -0.5397806f, 0.007695f,    // 0 spine
      -0.0171913f, -0.7060388f, -0.0107034f,  // 1 neck
      0.1550734f,  -0.6823077f, -0.0303645f,  // 2 left_shoulder
      -0.1514748f, -0.6819547f, -0.0268262f,  // 3 right_shoulder
      0.2094328f,  -0.469447f,  -0.0096073f,  // 4 left_elbow
      -0.2318253f, -0.4680838f, -0.0444074f,  // 5 right_elbow
      0.1667382f,  -0.4643363f, -0.1895118f,  // 6 left_wrist
      -0.1648597f, -0.4552845f, -0.2159728f,  // 7 right_wrist
      0.1387546f,  -0.4859474f, -0.2506667f,  // 8 left_index_1
      0.1263615f,  -0.4856088f, -0.2675801f,  // 9 left_index_2
      0.1149031f,  -0.4804542f, -0.267329f,   // 10 left_index_3
      0.1414847f,  -0.4727709f, -0.2583424f,  // 11 left_middle_1
      0.1262482f,  -0.4686185f, -0.2682536f,  // 12 left_middle_2
      0.1150217f,  -0.4633611f, -0.2640182f,  // 13 left_middle_3
      0.1475897f,  -0.4415648f, -0.2438853f,  // 14 left_pinky_1
      0.1367996f,  -0.4383164f, -0.248248f,   // 15 left_pinky_2
      0.1267222f,  -0.435534f,  -0.2455436f,  // 16 left_pinky_3
      0.1455485f,  -0.4557491f, -0.2521977f,  // 17 left_ring_1
      0.1305471f,  -0.4535603f, -0.2611591f,  // 18 left_ring_2
      0.1184687f,  -0.4495366f, -0.257798f,   // 19 left_ring_3
      0.1451682f,  -0.4802511f, -0.2081622f,  // 20 left_thumb_1
      0.1301337f,  -0.4865308f, -0.2175783f,  // 21 left_thumb_2
      0.1208341f,  -0.4932623f, -0.2311025f,  // 22 left_thumb_3
      -0.1409241f, -0.4742868f, -0.2795303f,  // 23 right_index_1
      -0.1287992f, -0.4724431f, -0.2963172f,  // 24 right_index_2
      -0.1159225f, -0.4676439f, -0.2948754f,  // 25 right_index_3
      -0.1427748f, -0.4589126f, -0.2861245f,  // 26 right_middle_1
      -0.126862f,  -0.4547355f, -0.2962466f,  // 27 right_middle_2
      -0.1140265f, -0.451308f,  -0.2913815f,  // 28 right_middle_3
      -0.1447202f, -0.4260471f, -0.2697673f,  // 29 right_pinky_1
      -0.1333492f, -0.4239912f, -0.2738043f,  // 30 right_pinky_2
      -0.1226859f, -0.4238346f, -0.2706725f,  // 31 right_pinky_3
      -0.1446909f, -0.440342f,  -0.2789209f,  // 32 right_ring_1
      -0.1291436f, -0.4391063f, -0.2876539f,  // 33 right_ring_2
      -0.1160435f, -0.4376317f, -0.2836147f,  // 34 right_ring_3
      -0.1441438f, -0.4729031f, -0.2355619f,  // 35 right_thumb_1
      -0.1293268f, -0.4793807f, -0.2468831f,  // 36 right_thumb_2
      -0.1204146f, -0.4847246f, -0.2613876f,  // 37 right_thumb_3
      -0.0056085f, -0.9224338f, -0.1677302f,  // 38 nose
      -0.0352157f, -0.963936f,  -0.1388849f,  // 39 right_eye
      0.0236298f,  -0.9650772f, -0.1385154f,  // 40 left_eye
      -0.0697098f, -0.9514691f, -0.055632f,   // 41 right_ear
      0.0568838f,  -0.9565502f, -0.0567985f,  // 42 left_ear
  };
  s.axes = {"left", "down", "back"};
  return s;
}

}  // namespace c2g2::detail
