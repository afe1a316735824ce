/* reference_take: the C library's own results for the C# binding's test
 * (plugin/csharp/tests/BindingTest.cs), which makes the same calls through
 * the binding and compares.
 *
 *   reference_take MODEL_DIR SPEECH.wav OUT_DIR
 *
 * Generates a take of the speech (DDIM, 6 steps, seed 11, one thread) with the
 * mannequin's own bone lengths as the speaker reference, in-betweens frames
 * 12..23 of it (seed 12), retargets the unit take onto the mannequin (upper
 * body), and writes into OUT_DIR:
 *   unit.c2m real.c2m inbetween.c2m   the motions
 *   clip.glb                          the exported character, animation "talking"
 *   poses.txt                         "clip FRAMES JOINTS DURATION", then one line per
 *                                     sampled pose: "pose clamp|loop TIME" and the
 *                                     rotations and translations, and one "apply"
 *                                     line: a pose retargeter's pose of frame 5
 * Exit status 0 on success; on failure the library's message is printed. */
#include <stdio.h>
#include <stdlib.h>

#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"

#define CALL(expr)                                                                      \
  do {                                                                                  \
    if ((expr) != C2G2_OK) {                                                            \
      fprintf(stderr, "reference_take: %s failed: %s\n", #expr, c2g2_last_error_message()); \
      exit(1);                                                                          \
    }                                                                                   \
  } while (0)

static void path_in(char* out, size_t size, const char* dir, const char* name) { snprintf(out, size, "%s/%s", dir, name); }

static void print_floats(FILE* f, const float* values, size_t count) {
  size_t i;
  for (i = 0; i < count; ++i) fprintf(f, " %.9g", values[i]);
  fputc('\n', f);
}

int main(int argc, char** argv) {
  c2g2_model* model = NULL;
  c2g2_session* session = NULL;
  c2g2_motion *unit = NULL, *real = NULL, *edited = NULL;
  c2g2_character* mannequin = NULL;
  c2g2_clip* clip = NULL;
  c2g2_pose_retargeter* retargeter = NULL;
  c2g2_run_options options;
  c2g2_retarget_options retarget;
  c2g2_export_options export_options;
  float *reference, *rotations, *translations, *dirs;
  size_t reference_count = 0, dirs_count = 0;
  int64_t frames = 0, k;
  int32_t joints = 0, pose_dim = 0;
  double duration = 0.0;
  char path[4096];
  FILE* poses;

  if (argc != 4) {
    fprintf(stderr, "usage: reference_take MODEL_DIR SPEECH.wav OUT_DIR\n");
    return 2;
  }
  CALL(C2G2_CHECK_ABI());
  CALL(c2g2_model_load_from_file(argv[1], &model));
  CALL(c2g2_model_pose_dim(model, &pose_dim));
  CALL(c2g2_session_create(model, &session));
  CALL(c2g2_session_set_speech_file(session, argv[2]));
  CALL(c2g2_character_create_mannequin(1, &mannequin));
  CALL(c2g2_character_speaker_reference(mannequin, NULL, model, 1, NULL, 0, &reference_count));
  reference = (float*)malloc(reference_count * sizeof(float));
  if (!reference) return 1;
  CALL(c2g2_character_speaker_reference(mannequin, NULL, model, 1, reference, reference_count, &reference_count));
  CALL(c2g2_session_set_reference(session, reference, reference_count));

  c2g2_run_options_init(&options);
  options.sampler = C2G2_SAMPLER_DDIM;
  options.steps = 6;
  options.seed = 11;
  options.threads = 1;
  CALL(c2g2_session_generate_with_options(session, &options, &unit, &real));
  options.seed = 12;
  CALL(c2g2_session_inbetween_with_options(session, &options, unit, 12, 24, &edited, NULL));
  path_in(path, sizeof path, argv[3], "unit.c2m");
  CALL(c2g2_motion_write_file(unit, path, 0));
  path_in(path, sizeof path, argv[3], "real.c2m");
  CALL(c2g2_motion_write_file(real, path, 0));
  path_in(path, sizeof path, argv[3], "inbetween.c2m");
  CALL(c2g2_motion_write_file(edited, path, 0));

  c2g2_retarget_options_init(&retarget);
  retarget.mask = "upper";
  CALL(c2g2_retarget(mannequin, NULL, unit, &retarget, &clip));
  c2g2_export_options_init(&export_options);
  export_options.animation_name = "talking";
  path_in(path, sizeof path, argv[3], "clip.glb");
  CALL(c2g2_clip_export_file(clip, path, &export_options));

  CALL(c2g2_clip_frame_count(clip, &frames));
  CALL(c2g2_clip_joint_count(clip, &joints));
  CALL(c2g2_clip_duration(clip, &duration));
  rotations = (float*)malloc((size_t)joints * 4 * sizeof(float));
  translations = (float*)malloc((size_t)joints * 3 * sizeof(float));
  if (!rotations || !translations) return 1;
  path_in(path, sizeof path, argv[3], "poses.txt");
  poses = fopen(path, "w");
  if (!poses) return 1;
  fprintf(poses, "clip %lld %d %.17g\n", (long long)frames, (int)joints, duration);
  for (k = 0; (double)k / 5.0 <= duration + 0.5; ++k) {
    const double t = (double)k / 5.0;
    CALL(c2g2_clip_sample_pose(clip, t, C2G2_PLAYBACK_CLAMP, rotations, (size_t)joints * 4, translations,
                               (size_t)joints * 3));
    fprintf(poses, "pose clamp %.17g\n", t);
    print_floats(poses, rotations, (size_t)joints * 4);
    print_floats(poses, translations, (size_t)joints * 3);
  }
  CALL(c2g2_clip_sample_pose(clip, duration + 0.37, C2G2_PLAYBACK_LOOP, rotations, (size_t)joints * 4, translations,
                             (size_t)joints * 3));
  fprintf(poses, "pose loop %.17g\n", duration + 0.37);
  print_floats(poses, rotations, (size_t)joints * 4);
  print_floats(poses, translations, (size_t)joints * 3);

  /* A live pose: frame 5 of the take through a pose retargeter. */
  CALL(c2g2_motion_copy_dirs(unit, NULL, 0, &dirs_count));
  dirs = (float*)malloc(dirs_count * sizeof(float));
  if (!dirs) return 1;
  CALL(c2g2_motion_copy_dirs(unit, dirs, dirs_count, &dirs_count));
  CALL(c2g2_pose_retargeter_create(mannequin, NULL, &retarget, &retargeter));
  CALL(c2g2_pose_retargeter_apply(retargeter, dirs + 5 * pose_dim, (size_t)pose_dim, rotations, (size_t)joints * 4,
                                  translations, (size_t)joints * 3));
  fprintf(poses, "apply 5\n");
  print_floats(poses, rotations, (size_t)joints * 4);
  print_floats(poses, translations, (size_t)joints * 3);
  fclose(poses);

  free(dirs);
  free(rotations);
  free(translations);
  free(reference);
  c2g2_pose_retargeter_destroy(retargeter);
  c2g2_clip_destroy(clip);
  c2g2_character_destroy(mannequin);
  c2g2_motion_destroy(edited);
  c2g2_motion_destroy(real);
  c2g2_motion_destroy(unit);
  c2g2_session_destroy(session);
  c2g2_model_destroy(model);
  return 0;
}
