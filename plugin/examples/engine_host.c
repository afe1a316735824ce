/* engine_host: how a game engine drives the SDK through the C ABI. It loads
 * libc2g2.so at run time (dlopen, as engines load plugins), then runs a whole
 * take: speech -> gestures, in-betweens an interval, retargets the take onto a
 * character, samples the character's pose every engine frame at 60 Hz (the
 * engine plays the clip itself) and exports the animated character.
 *
 *   engine_host LIBRARY MODEL_PACK OUT_DIR [CHARACTER.glb]
 *
 * The speech is made by code (a few seconds of gliding, pulsing tone), so the
 * example needs no audio file. Without CHARACTER the built-in mannequin is
 * used. Exit status 0 on success; on failure the SDK's message is printed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"
#include "dl_symbol.h"

/* The functions this host uses, looked up by name. */
struct c2g2_functions {
  const char* (*version_string)(void);
  c2g2_status (*check_abi)(int32_t, size_t);
  const char* (*last_error_message)(void);
  c2g2_status (*model_load_from_file)(const char*, c2g2_model**);
  void (*model_destroy)(c2g2_model*);
  c2g2_status (*session_create)(const c2g2_model*, c2g2_session**);
  void (*session_destroy)(c2g2_session*);
  c2g2_status (*session_set_sampler)(c2g2_session*, int32_t);
  c2g2_status (*session_set_steps)(c2g2_session*, int64_t);
  c2g2_status (*session_set_seed)(c2g2_session*, uint64_t);
  c2g2_status (*session_set_progress_callback)(c2g2_session*, c2g2_progress_fn, void*);
  c2g2_status (*session_set_speech_samples)(c2g2_session*, const float*, int64_t, int32_t, int32_t);
  c2g2_status (*session_generate)(c2g2_session*, c2g2_motion**, c2g2_motion**);
  c2g2_status (*session_inbetween)(c2g2_session*, const c2g2_motion*, int64_t, int64_t, c2g2_motion**, c2g2_motion**);
  c2g2_status (*motion_frame_count)(const c2g2_motion*, int64_t*);
  void (*motion_destroy)(c2g2_motion*);
  c2g2_status (*character_load_file)(const char*, c2g2_character**);
  c2g2_status (*character_create_mannequin)(int32_t, c2g2_character**);
  void (*character_destroy)(c2g2_character*);
  void (*retarget_options_init)(c2g2_retarget_options*);
  c2g2_status (*retarget)(const c2g2_character*, const c2g2_retarget_map*, const c2g2_motion*,
                          const c2g2_retarget_options*, c2g2_clip**);
  c2g2_status (*clip_joint_count)(const c2g2_clip*, int32_t*);
  c2g2_status (*clip_duration)(const c2g2_clip*, double*);
  c2g2_status (*clip_sample_pose)(const c2g2_clip*, double, int32_t, float*, size_t, float*, size_t);
  c2g2_status (*clip_export_file)(const c2g2_clip*, const char*, const c2g2_export_options*);
  void (*clip_destroy)(c2g2_clip*);
};

static int load_functions(void* lib, struct c2g2_functions* f) {
  int ok = 1;
#define C2G2_RESOLVE(field) ok &= resolve(lib, "engine_host", "c2g2_" #field, &f->field)
  C2G2_RESOLVE(version_string);
  C2G2_RESOLVE(check_abi);
  C2G2_RESOLVE(last_error_message);
  C2G2_RESOLVE(model_load_from_file);
  C2G2_RESOLVE(model_destroy);
  C2G2_RESOLVE(session_create);
  C2G2_RESOLVE(session_destroy);
  C2G2_RESOLVE(session_set_sampler);
  C2G2_RESOLVE(session_set_steps);
  C2G2_RESOLVE(session_set_seed);
  C2G2_RESOLVE(session_set_progress_callback);
  C2G2_RESOLVE(session_set_speech_samples);
  C2G2_RESOLVE(session_generate);
  C2G2_RESOLVE(session_inbetween);
  C2G2_RESOLVE(motion_frame_count);
  C2G2_RESOLVE(motion_destroy);
  C2G2_RESOLVE(character_load_file);
  C2G2_RESOLVE(character_create_mannequin);
  C2G2_RESOLVE(character_destroy);
  C2G2_RESOLVE(retarget_options_init);
  C2G2_RESOLVE(retarget);
  C2G2_RESOLVE(clip_joint_count);
  C2G2_RESOLVE(clip_duration);
  C2G2_RESOLVE(clip_sample_pose);
  C2G2_RESOLVE(clip_export_file);
  C2G2_RESOLVE(clip_destroy);
#undef C2G2_RESOLVE
  return ok;
}

/* A static callback with user data, as engine bindings need. */
struct progress_state {
  int64_t reports;
  int64_t last_done;
};

static int32_t on_progress(int64_t done, int64_t total, void* user_data) {
  struct progress_state* state = (struct progress_state*)user_data;
  ++state->reports;
  state->last_done = done;
  (void)total;
  return 0; /* keep going */
}

/* Speech-like sound: a gliding tone whose loudness pulses at syllable rate. */
static float* make_speech(int64_t samples) {
  const double pi = 3.14159265358979323846;
  float* s = (float*)malloc((size_t)samples * sizeof(float));
  int64_t i;
  if (!s) return NULL;
  for (i = 0; i < samples; ++i) {
    const double t = (double)i / 16000.0;
    const double envelope = 0.5 + 0.5 * sin(2 * pi * 4.0 * t);
    s[i] = (float)(0.3 * envelope * sin(2 * pi * (140.0 + 40.0 * sin(t)) * t));
  }
  return s;
}

#define CALL(expr)                                                                  \
  do {                                                                              \
    if ((expr) != C2G2_OK) {                                                        \
      fprintf(stderr, "engine_host: %s failed: %s\n", #expr, f.last_error_message()); \
      goto done;                                                                    \
    }                                                                               \
  } while (0)

int main(int argc, char** argv) {
  struct c2g2_functions f;
  struct progress_state progress = {0, -1};
  void* lib;
  c2g2_model* model = NULL;
  c2g2_session* session = NULL;
  c2g2_motion* take = NULL;
  c2g2_motion* edited = NULL;
  c2g2_character* character = NULL;
  c2g2_clip* clip = NULL;
  c2g2_retarget_options options;
  float* speech = NULL;
  float* rotations = NULL;
  float* translations = NULL;
  const int64_t samples = 6 * 16000;
  int64_t frames = 0, engine_frames = 0;
  int32_t joints = 0;
  double duration = 0.0, t;
  char out_path[4096];
  int status = 1;

  if (argc < 4) {
    fprintf(stderr, "usage: engine_host LIBRARY MODEL_PACK OUT_DIR [CHARACTER.glb]\n");
    return 2;
  }
  lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    fprintf(stderr, "engine_host: %s\n", dlerror());
    return 1;
  }
  memset(&f, 0, sizeof f);
  if (!load_functions(lib, &f)) return 1;
  if (f.check_abi(C2G2_ABI_VERSION, sizeof(c2g2_model_reader)) != C2G2_OK) {
    fprintf(stderr, "engine_host: %s\n", f.last_error_message());
    return 1;
  }
  printf("c2g2 %s\n", f.version_string());

  /* Generate a take, then regenerate one interval of it. */
  speech = make_speech(samples);
  if (!speech) return 1;
  CALL(f.model_load_from_file(argv[2], &model));
  CALL(f.session_create(model, &session));
  CALL(f.session_set_sampler(session, C2G2_SAMPLER_DDIM));
  CALL(f.session_set_steps(session, 4));
  CALL(f.session_set_seed(session, 1));
  CALL(f.session_set_progress_callback(session, on_progress, &progress));
  CALL(f.session_set_speech_samples(session, speech, samples, 1, 16000));
  CALL(f.session_generate(session, &take, NULL));
  CALL(f.motion_frame_count(take, &frames));
  printf("generated %lld frames (%lld progress reports)\n", (long long)frames, (long long)progress.reports);
  CALL(f.session_set_seed(session, 2));
  CALL(f.session_inbetween(session, take, frames / 3, frames / 2, &edited, NULL));
  printf("in-betweened frames %lld..%lld\n", (long long)(frames / 3), (long long)(frames / 2 - 1));

  /* Onto a character. */
  if (argc > 4)
    CALL(f.character_load_file(argv[4], &character));
  else
    CALL(f.character_create_mannequin(1, &character));
  f.retarget_options_init(&options);
  options.mask = "upper";
  CALL(f.retarget(character, NULL, edited, &options, &clip));
  CALL(f.clip_joint_count(clip, &joints));
  CALL(f.clip_duration(clip, &duration));

  /* The engine's loop: one pose per 60 Hz frame, from the clip's start to its end. */
  rotations = (float*)malloc((size_t)joints * 4 * sizeof(float));
  translations = (float*)malloc((size_t)joints * 3 * sizeof(float));
  if (!rotations || !translations) goto done;
  for (engine_frames = 0, t = 0.0; t <= duration; t = (double)++engine_frames / 60.0) {
    int32_t j;
    CALL(f.clip_sample_pose(clip, t, C2G2_PLAYBACK_CLAMP, rotations, (size_t)joints * 4, translations,
                            (size_t)joints * 3));
    for (j = 0; j < joints; ++j) {
      const float* q = rotations + 4 * j;
      const double norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (fabs(norm - 1.0) > 1e-4) {
        fprintf(stderr, "engine_host: joint %d at t=%.4f has a quaternion of norm %f\n", (int)j, t, norm);
        goto done;
      }
    }
  }
  printf("sampled %lld engine frames at 60 Hz over %.3f s, %d joints\n", (long long)engine_frames, duration,
         (int)joints);

  snprintf(out_path, sizeof out_path, "%s/engine_host.glb", argv[3]);
  CALL(f.clip_export_file(clip, out_path, NULL));
  printf("wrote %s\n", out_path);
  status = 0;

done:
  free(rotations);
  free(translations);
  free(speech);
  if (f.clip_destroy) f.clip_destroy(clip);
  if (f.character_destroy) f.character_destroy(character);
  if (f.motion_destroy) {
    f.motion_destroy(edited);
    f.motion_destroy(take);
  }
  if (f.session_destroy) f.session_destroy(session);
  if (f.model_destroy) f.model_destroy(model);
  dlclose(lib);
  return status;
}
