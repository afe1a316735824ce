/* The C ABI from a C99 translation unit: the header compiles as C, the public
 * structs have the documented layout, and the error contract holds without a
 * model (NULL handles, bad arguments, out-params untouched on failure,
 * destroy(NULL), the last-error message). Exit 0 = pass. */
#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* C99 has no _Static_assert: a negative array size fails the compile. */
#define C2G2_TEST_STATIC_ASSERT(cond, name) typedef char c2g2_static_assert_##name[(cond) ? 1 : -1]

C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_model_reader, struct_size) == 0, reader_struct_size);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_model_reader, reserved) == 4, reader_reserved);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_model_reader, user_data) == 8 || sizeof(void*) != 8, reader_user_data);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_model_reader, size) == 8 + sizeof(void*) || sizeof(void*) != 8, reader_size);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_model_reader, read) == 8 + 2 * sizeof(void*) || sizeof(void*) != 8, reader_read);
C2G2_TEST_STATIC_ASSERT(sizeof(c2g2_model_reader) == 8 + 3 * sizeof(void*) || sizeof(void*) != 8, reader_sizeof);
C2G2_TEST_STATIC_ASSERT(sizeof(c2g2_status) == 4, status_is_int32);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_retarget_options, struct_size) == 0, retarget_struct_size);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_retarget_options, reserved) == 4, retarget_reserved);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_retarget_options, mask) == 8 || sizeof(void*) != 8, retarget_mask);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_retarget_options, base_clip) == 16 || sizeof(void*) != 8, retarget_base_clip);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_retarget_options, weight) == 24 || sizeof(void*) != 8, retarget_weight);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_retarget_options, body_correction) == 32 || sizeof(void*) != 8,
                        retarget_body_correction);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_retarget_options, proportions) == 36 || sizeof(void*) != 8, retarget_proportions);
C2G2_TEST_STATIC_ASSERT(sizeof(c2g2_retarget_options) == 40 || sizeof(void*) != 8, retarget_sizeof);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_export_options, struct_size) == 0, export_struct_size);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_export_options, reserved) == 4, export_reserved);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_export_options, animation_name) == 8 || sizeof(void*) != 8, export_name);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_export_options, markers) == 16 || sizeof(void*) != 8, export_markers);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_export_options, marker_count) == 24 || sizeof(void*) != 8, export_marker_count);
C2G2_TEST_STATIC_ASSERT(sizeof(c2g2_export_options) == 32 || sizeof(void*) != 8, export_sizeof);
C2G2_TEST_STATIC_ASSERT(sizeof(c2g2_marker) == 24 || sizeof(void*) != 8, marker_sizeof);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, struct_size) == 0, run_struct_size);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, sampler) == 8, run_sampler);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, threads) == 12, run_threads);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, steps) == 16, run_steps);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, ddim_eta) == 24, run_eta);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, guidance_scale) == 32, run_guidance);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, seed) == 40, run_seed);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, as_run) == 48, run_as_run);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, fast_kernels) == 52, run_fast_kernels);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, pin_radius) == 56, run_pin_radius);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, isa) == 64, run_isa);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, precision) == 68, run_precision);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_run_options, device) == 72, run_device);
C2G2_TEST_STATIC_ASSERT(sizeof(c2g2_run_options) == 80, run_sizeof);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_option_limits, default_sampler) == 8, limits_sampler);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_option_limits, default_ddpm_steps) == 16, limits_ddpm_steps);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_option_limits, default_ddim_eta) == 48, limits_eta);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_option_limits, default_seed) == 80, limits_seed);
C2G2_TEST_STATIC_ASSERT(offsetof(c2g2_option_limits, max_pin_radius) == 104, limits_pin_radius);
C2G2_TEST_STATIC_ASSERT(sizeof(c2g2_option_limits) == 112, limits_sizeof);

static int failures = 0;

#define CHECK(cond)                                                   \
  do {                                                                \
    if (!(cond)) {                                                    \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                     \
    }                                                                 \
  } while (0)

/* The call failed with `status` and left a message mentioning `word`. */
static void expect_error(c2g2_status got, c2g2_status want, const char* word, int line) {
  const char* message = c2g2_last_error_message();
  if (got != want || strstr(message, word) == NULL) {
    fprintf(stderr, "line %d: status %d (want %d), message '%s' (want it to mention '%s')\n", line, (int)got,
            (int)want, message, word);
    ++failures;
  }
}
#define EXPECT_ERROR(call, want, word) expect_error((call), (want), (word), __LINE__)

static void versions(void) {
  CHECK(c2g2_version_number() == C2G2_VERSION_NUMBER);
  CHECK(c2g2_abi_version() == C2G2_ABI_VERSION);
  CHECK(strcmp(c2g2_version_string(), "0.1.0") == 0 || c2g2_version_number() != 1000);
  CHECK(C2G2_CHECK_ABI() == C2G2_OK);
  /* Every growing struct: its own size and an older, smaller one are taken,
   * a newer (larger) one or an unknown struct is refused. */
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_RUN_OPTIONS, sizeof(c2g2_run_options)) == C2G2_OK);
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_RUN_OPTIONS, offsetof(c2g2_run_options, pin_radius)) == C2G2_OK);
  EXPECT_ERROR(c2g2_check_struct_size(C2G2_STRUCT_RUN_OPTIONS, sizeof(c2g2_run_options) + 8), C2G2_INVALID_ARGUMENT,
               "newer");
  EXPECT_ERROR(c2g2_check_struct_size(C2G2_STRUCT_RUN_OPTIONS, 4), C2G2_INVALID_ARGUMENT, "c2g2_run_options");
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_OPTION_LIMITS, sizeof(c2g2_option_limits)) == C2G2_OK);
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_RETARGET_OPTIONS, sizeof(c2g2_retarget_options)) == C2G2_OK);
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_RETARGET_OPTIONS, offsetof(c2g2_retarget_options, weight)) == C2G2_OK);
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_EXPORT_OPTIONS, sizeof(c2g2_export_options)) == C2G2_OK);
  EXPECT_ERROR(c2g2_check_struct_size(C2G2_STRUCT_EXPORT_OPTIONS, sizeof(c2g2_export_options) + 8),
               C2G2_INVALID_ARGUMENT, "c2g2_export_options");
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_CHARACTER_LOAD_OPTIONS, sizeof(c2g2_character_load_options)) == C2G2_OK);
  EXPECT_ERROR(c2g2_check_struct_size(C2G2_STRUCT_CHARACTER_LOAD_OPTIONS, sizeof(c2g2_character_load_options) + 4),
               C2G2_INVALID_ARGUMENT, "c2g2_character_load_options");
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_MODEL_READER, sizeof(c2g2_model_reader)) == C2G2_OK);
  EXPECT_ERROR(c2g2_check_struct_size(99, 8), C2G2_INVALID_ARGUMENT, "struct id 99");
  EXPECT_ERROR(c2g2_check_abi(C2G2_ABI_VERSION + 1, sizeof(c2g2_model_reader)), C2G2_INVALID_ARGUMENT, "ABI");
  EXPECT_ERROR(c2g2_check_abi(C2G2_ABI_VERSION, sizeof(c2g2_model_reader) - 4), C2G2_INVALID_ARGUMENT,
               "c2g2_model_reader");
  CHECK(strcmp(c2g2_status_string(C2G2_CANCELLED), "cancelled") == 0);
  CHECK(strcmp(c2g2_status_string(12345), "unknown status") == 0);
}

static void null_handles_and_untouched_out_params(void) {
  c2g2_model* model = (c2g2_model*)(void*)&failures; /* sentinels: must stay as they are */
  c2g2_session* session = (c2g2_session*)(void*)&failures;
  c2g2_motion* motion = (c2g2_motion*)(void*)&failures;
  int64_t frames = -7;
  int32_t value = -7;
  double fps = -7.0;
  const char* text = "untouched";
  size_t written = 77;

  EXPECT_ERROR(c2g2_model_load_from_file(NULL, &model), C2G2_INVALID_ARGUMENT, "pack_dir");
  EXPECT_ERROR(c2g2_model_load_from_file("/nonexistent/pack.c2g2", &model), C2G2_IO, "/nonexistent/pack.c2g2");
  EXPECT_ERROR(c2g2_model_load_from_file("/nonexistent/pack.c2g2", NULL), C2G2_INVALID_ARGUMENT, "out_model");
  EXPECT_ERROR(c2g2_model_load_from_memory("{}", 2, "", 0, "bad pack", &model), C2G2_PARSE, "bad pack");
  EXPECT_ERROR(c2g2_model_load_from_reader(NULL, NULL, &model), C2G2_INVALID_ARGUMENT, "reader");
  CHECK(model == (c2g2_model*)(void*)&failures);

  EXPECT_ERROR(c2g2_session_create(NULL, &session), C2G2_INVALID_ARGUMENT, "model");
  CHECK(session == (c2g2_session*)(void*)&failures);
  EXPECT_ERROR(c2g2_session_set_seed(NULL, 3), C2G2_INVALID_ARGUMENT, "session");
  EXPECT_ERROR(c2g2_session_generate(NULL, &motion, NULL), C2G2_INVALID_ARGUMENT, "session");
  EXPECT_ERROR(c2g2_session_cancel(NULL), C2G2_INVALID_ARGUMENT, "session");
  EXPECT_ERROR(c2g2_model_fps(NULL, &fps), C2G2_INVALID_ARGUMENT, "model");
  CHECK(fps == -7.0);

  EXPECT_ERROR(c2g2_motion_frame_count(NULL, &frames), C2G2_INVALID_ARGUMENT, "motion");
  EXPECT_ERROR(c2g2_motion_representation(NULL, &value), C2G2_INVALID_ARGUMENT, "motion");
  EXPECT_ERROR(c2g2_motion_skeleton(NULL, &text), C2G2_INVALID_ARGUMENT, "motion");
  EXPECT_ERROR(c2g2_motion_copy_dirs(NULL, NULL, 0, &written), C2G2_INVALID_ARGUMENT, "motion");
  EXPECT_ERROR(c2g2_motion_read_file("/nonexistent/take.json", &motion), C2G2_IO, "/nonexistent/take.json");
  EXPECT_ERROR(c2g2_motion_read_file("take.txt", &motion), C2G2_INVALID_ARGUMENT, "take.txt");
  EXPECT_ERROR(c2g2_motion_decode("{not json", 9, C2G2_MOTION_FORMAT_JSON, &motion), C2G2_PARSE, "motion buffer");
  EXPECT_ERROR(c2g2_motion_decode("x", 1, 9, &motion), C2G2_INVALID_ARGUMENT, "format");
  CHECK(frames == -7 && value == -7 && strcmp(text, "untouched") == 0 && written == 77);
  CHECK(motion == (c2g2_motion*)(void*)&failures);

  /* A handle of the wrong type is refused, not misread. */
  {
    c2g2_motion* real = NULL;
    float dirs[126];
    int i;
    memset(dirs, 0, sizeof dirs);
    for (i = 1; i < 126; i += 3) dirs[i] = 1.0f; /* every bone down */
    CHECK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, 1, dirs, 126, &real) == C2G2_OK);
    EXPECT_ERROR(c2g2_session_set_seed((c2g2_session*)(void*)real, 1), C2G2_INVALID_ARGUMENT, "c2g2_session");
    c2g2_motion_destroy(real);
  }

  c2g2_model_destroy(NULL);
  c2g2_session_destroy(NULL);
  c2g2_motion_destroy(NULL);
  CHECK(c2g2_set_compute_threads(-1) == C2G2_INVALID_ARGUMENT);
}

static void motions_round_trip(void) {
  enum { kFrames = 3, kWidth = 126 };
  static float dirs[kFrames * kWidth];
  float back[kFrames * kWidth];
  c2g2_motion* m = NULL;
  c2g2_motion* decoded = NULL;
  size_t written = 0, size = 0;
  unsigned char* bytes;
  int i;
  int64_t frames = 0;
  int32_t bones = 0, representation = -1;
  const char* skeleton = NULL;
  for (i = 0; i < kFrames * kWidth; ++i) dirs[i] = (float)((i % 3) == 1 ? 1.0 : 0.01 * (i % 7));

  EXPECT_ERROR(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, kFrames, dirs, 5, &m),
               C2G2_INVALID_ARGUMENT, "count");
  EXPECT_ERROR(c2g2_motion_create("no_such_skeleton", C2G2_REPRESENTATION_UNIT, 15.0, 1, dirs, kWidth, &m),
               C2G2_INVALID_ARGUMENT, "no_such_skeleton");
  EXPECT_ERROR(c2g2_motion_create("ted_expressive", 5, 15.0, 1, dirs, kWidth, &m), C2G2_INVALID_ARGUMENT,
               "representation");
  EXPECT_ERROR(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 0.0, 1, dirs, kWidth, &m),
               C2G2_INVALID_ARGUMENT, "fps");
  EXPECT_ERROR(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, -1, dirs, kWidth, &m),
               C2G2_INVALID_ARGUMENT, "frames");
  EXPECT_ERROR(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, 1, NULL, kWidth, &m),
               C2G2_INVALID_ARGUMENT, "dirs");
  CHECK(m == NULL);
  CHECK(c2g2_motion_create("ted_expressive", C2G2_REPRESENTATION_UNIT, 15.0, kFrames, dirs, kFrames * kWidth, &m) ==
        C2G2_OK);
  CHECK(c2g2_motion_frame_count(m, &frames) == C2G2_OK && frames == kFrames);
  CHECK(c2g2_motion_bone_count(m, &bones) == C2G2_OK && bones == 42);
  CHECK(c2g2_motion_representation(m, &representation) == C2G2_OK && representation == C2G2_REPRESENTATION_UNIT);
  CHECK(c2g2_motion_skeleton(m, &skeleton) == C2G2_OK && strcmp(skeleton, "ted_expressive") == 0);

  /* Query, then fill; a short buffer is refused and left alone. */
  CHECK(c2g2_motion_copy_dirs(m, NULL, 0, &written) == C2G2_OK && written == kFrames * kWidth);
  back[0] = 42.0f;
  written = 1;
  EXPECT_ERROR(c2g2_motion_copy_dirs(m, back, 10, &written), C2G2_INVALID_ARGUMENT, "capacity");
  CHECK(back[0] == 42.0f && written == 1);
  CHECK(c2g2_motion_copy_dirs(m, back, kFrames * kWidth, &written) == C2G2_OK);
  CHECK(memcmp(back, dirs, sizeof back) == 0);

  CHECK(c2g2_motion_encode(m, C2G2_MOTION_FORMAT_C2M, NULL, 0, &size) == C2G2_OK && size > 0);
  bytes = (unsigned char*)malloc(size);
  CHECK(c2g2_motion_encode(m, C2G2_MOTION_FORMAT_C2M, bytes, size, &written) == C2G2_OK && written == size);
  CHECK(c2g2_motion_decode(bytes, size, C2G2_MOTION_FORMAT_C2M, &decoded) == C2G2_OK);
  CHECK(c2g2_motion_copy_dirs(decoded, back, kFrames * kWidth, &written) == C2G2_OK);
  CHECK(memcmp(back, dirs, sizeof back) == 0);
  bytes[size / 2] ^= 0xff; /* the CRC catches it */
  EXPECT_ERROR(c2g2_motion_decode(bytes, size, C2G2_MOTION_FORMAT_C2M, &decoded), C2G2_PARSE, "motion buffer");
  free(bytes);
  c2g2_motion_destroy(decoded);
  c2g2_motion_destroy(m);
}

#ifdef C2G2_TEST_WITH_PLUGIN
static void plugin_error_contract(void) {
  c2g2_character* character = NULL;
  c2g2_clip* clip = (c2g2_clip*)(void*)&failures;
  c2g2_retarget_options options;
  int32_t joints = -7;
  float rotations[4] = {9, 9, 9, 9};
  EXPECT_ERROR(c2g2_character_load_file(NULL, &character), C2G2_INVALID_ARGUMENT, "path");
  EXPECT_ERROR(c2g2_character_joint_count(NULL, &joints), C2G2_INVALID_ARGUMENT, "character");
  CHECK(joints == -7);
  CHECK(c2g2_character_create_mannequin(0, &character) == C2G2_OK);
  CHECK(c2g2_character_joint_count(character, &joints) == C2G2_OK && joints > 0);
  EXPECT_ERROR(c2g2_retarget(character, NULL, NULL, NULL, &clip), C2G2_INVALID_ARGUMENT, "motion");
  c2g2_retarget_options_init(&options);
  CHECK(options.struct_size == sizeof options && options.weight == 1.0 && options.mask == NULL);
  CHECK(options.body_correction == 1 && options.proportions == C2G2_PROPORTIONS_AUTO);
  EXPECT_ERROR(c2g2_clip_sample_pose(NULL, 0.0, C2G2_PLAYBACK_CLAMP, rotations, 4, NULL, 0), C2G2_INVALID_ARGUMENT,
               "clip");
  CHECK(rotations[0] == 9 && clip == (c2g2_clip*)(void*)&failures);
  c2g2_character_destroy(character);
  c2g2_clip_destroy(NULL);
}
#endif

int main(void) {
  versions();
  null_handles_and_untouched_out_params();
  motions_round_trip();
#ifdef C2G2_TEST_WITH_PLUGIN
  plugin_error_contract();
#endif
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
