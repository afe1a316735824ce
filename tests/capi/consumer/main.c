/* An installed-package client: checks the ABI, then puts a made-up motion on
 * the built-in mannequin and samples one pose. Exit 0 = it all worked. */
#include <c2g2/c2g2.h>
#include <c2g2/c2g2_plugin.h>
#include <math.h>
#include <stdio.h>

int main(void) {
  enum { kFrames = 4, kWidth = 126 };
  static float dirs[kFrames * kWidth];
  float rotations[4 * 256];
  c2g2_motion* motion = NULL;
  c2g2_character* character = NULL;
  c2g2_clip* clip = NULL;
  int32_t joints = 0;
  int i, ok;
  if (C2G2_CHECK_ABI() != C2G2_OK) {
    fprintf(stderr, "consumer: %s\n", c2g2_last_error_message());
    return 1;
  }
  for (i = 0; i < kFrames * kWidth; i += 3) dirs[i + 1] = 1.0f; /* every bone down */
  ok = c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, kFrames, dirs, kFrames * kWidth, &motion) ==
           C2G2_OK &&
       c2g2_character_create_mannequin(0, &character) == C2G2_OK &&
       c2g2_retarget(character, NULL, motion, NULL, &clip) == C2G2_OK &&
       c2g2_clip_joint_count(clip, &joints) == C2G2_OK && joints <= 256 &&
       c2g2_clip_sample_pose(clip, 0.1, C2G2_PLAYBACK_CLAMP, rotations, 4 * 256, NULL, 0) == C2G2_OK;
  if (!ok) fprintf(stderr, "consumer: %s\n", c2g2_last_error_message());
  else printf("consumer: c2g2 %s, %d joints, first rotation w %.3f\n", c2g2_version_string(), (int)joints, rotations[3]);
  c2g2_clip_destroy(clip);
  c2g2_character_destroy(character);
  c2g2_motion_destroy(motion);
  return ok ? 0 : 1;
}
