/* engine_host_stream: a talking character in a game loop, through the C ABI
 * loaded at run time (dlopen). An audio thread pushes speech as a voice chat
 * or a text-to-speech engine would deliver it (48 kHz stereo int16, 20 ms
 * chunks, at the clock's pace); the game thread runs at 60 Hz and reads the
 * character's pose for the moment it plays, the stream's playback delay
 * behind the speech, and
 * puts it on the built-in mannequin's joints (local rotations, as an engine
 * sets them on its skeleton); the stream's own worker thread computes the
 * gestures in between.
 *
 *   engine_host_stream LIBRARY MODEL_PACK [SECONDS]
 *
 * Prints what the game saw (poses read, underruns); exit status 0 on success,
 * 1 with the SDK's message on failure. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "c2g2/c2g2_plugin.h"
#include "dl_symbol.h"

struct stream_api {
  const char* (*last_error_message)(void);
  c2g2_status (*model_load_from_file)(const char*, c2g2_model**);
  void (*model_destroy)(c2g2_model*);
  c2g2_status (*model_pose_dim)(const c2g2_model*, int32_t*);
  void (*stream_options_init)(c2g2_stream_options*);
  c2g2_status (*stream_create)(const c2g2_model*, const c2g2_stream_options*, c2g2_stream**);
  void (*stream_destroy)(c2g2_stream*);
  c2g2_status (*stream_push_int16)(c2g2_stream*, const int16_t*, int64_t, int32_t, int32_t);
  c2g2_status (*stream_end_speech)(c2g2_stream*);
  c2g2_status (*stream_finished)(const c2g2_stream*, int32_t*);
  c2g2_status (*stream_latency_seconds)(const c2g2_stream*, double*);
  c2g2_status (*stream_playback_delay_seconds)(const c2g2_stream*, double*);
  c2g2_status (*stream_read_time)(const c2g2_stream*, double, float*, size_t, size_t*);
  c2g2_status (*character_create_mannequin)(int32_t, c2g2_character**);
  void (*character_destroy)(c2g2_character*);
  c2g2_status (*pose_retargeter_create)(const c2g2_character*, const c2g2_retarget_map*,
                                        const c2g2_retarget_options*, c2g2_pose_retargeter**);
  void (*pose_retargeter_destroy)(c2g2_pose_retargeter*);
  c2g2_status (*pose_retargeter_joint_count)(const c2g2_pose_retargeter*, int32_t*);
  c2g2_status (*pose_retargeter_apply)(c2g2_pose_retargeter*, const float*, size_t, float*, size_t, float*, size_t);
};

static struct stream_api api;

/* The audio thread's work: `seconds` of voiced sound, pushed chunk by chunk. */
struct audio_source {
  c2g2_stream* stream;
  double seconds;
  struct timespec start;
  int failed;
};

static double seconds_since(const struct timespec* start) {
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (double)(now.tv_sec - start->tv_sec) + 1e-9 * (double)(now.tv_nsec - start->tv_nsec);
}

static void sleep_until(const struct timespec* start, double at) {
  const double wait = at - seconds_since(start);
  if (wait > 0) {
    struct timespec t;
    t.tv_sec = (time_t)wait;
    t.tv_nsec = (long)((wait - (double)t.tv_sec) * 1e9);
    nanosleep(&t, NULL);
  }
}

static void* audio_thread(void* arg) {
  struct audio_source* source = (struct audio_source*)arg;
  const double pi = 3.14159265358979323846;
  enum { kRate = 48000, kChunk = 960 }; /* 20 ms */
  int16_t chunk[2 * kChunk];
  const int64_t total = (int64_t)(source->seconds * kRate);
  int64_t at = 0;
  while (at < total && !source->failed) {
    int64_t i, n = total - at < kChunk ? total - at : kChunk;
    for (i = 0; i < n; ++i) {
      const double t = (double)(at + i) / kRate;
      const double syllables = 0.5 - 0.5 * cos(2 * pi * 4.0 * t);
      const int16_t v = (int16_t)(9000.0 * syllables * sin(2 * pi * (150.0 + 30.0 * sin(t)) * t));
      chunk[2 * i] = chunk[2 * i + 1] = v;
    }
    sleep_until(&source->start, (double)at / kRate);
    if (api.stream_push_int16(source->stream, chunk, n, 2, kRate) != C2G2_OK) {
      fprintf(stderr, "engine_host_stream: push failed: %s\n", api.last_error_message());
      source->failed = 1;
    }
    at += n;
  }
  if (!source->failed && api.stream_end_speech(source->stream) != C2G2_OK) source->failed = 1;
  return NULL;
}

int main(int argc, char** argv) {
  void* lib;
  c2g2_model* model = NULL;
  c2g2_stream* stream = NULL;
  c2g2_stream_options options;
  struct audio_source source;
  pthread_t audio;
  int audio_started = 0, ok = 1, status = 1;
  int32_t pose_dim = 0, finished = 0;
  double latency = 0, delay = 0;
  long reads = 0, underruns = 0, tick;
  float* pose = NULL;
  float* rotations = NULL;
  c2g2_character* character = NULL;
  c2g2_pose_retargeter* retargeter = NULL;
  int32_t joints = 0;

  if (argc < 3) {
    fprintf(stderr, "usage: engine_host_stream LIBRARY MODEL_PACK [SECONDS]\n");
    return 2;
  }
  lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    fprintf(stderr, "engine_host_stream: %s\n", dlerror());
    return 1;
  }
#define C2G2_RESOLVE(field) ok &= resolve(lib, "engine_host_stream", "c2g2_" #field, &api.field)
  C2G2_RESOLVE(last_error_message);
  C2G2_RESOLVE(model_load_from_file);
  C2G2_RESOLVE(model_destroy);
  C2G2_RESOLVE(model_pose_dim);
  C2G2_RESOLVE(stream_options_init);
  C2G2_RESOLVE(stream_create);
  C2G2_RESOLVE(stream_destroy);
  C2G2_RESOLVE(stream_push_int16);
  C2G2_RESOLVE(stream_end_speech);
  C2G2_RESOLVE(stream_finished);
  C2G2_RESOLVE(stream_latency_seconds);
  C2G2_RESOLVE(stream_playback_delay_seconds);
  C2G2_RESOLVE(stream_read_time);
  C2G2_RESOLVE(character_create_mannequin);
  C2G2_RESOLVE(character_destroy);
  C2G2_RESOLVE(pose_retargeter_create);
  C2G2_RESOLVE(pose_retargeter_destroy);
  C2G2_RESOLVE(pose_retargeter_joint_count);
  C2G2_RESOLVE(pose_retargeter_apply);
#undef C2G2_RESOLVE
  if (!ok) return 1;

  if (api.model_load_from_file(argv[2], &model) != C2G2_OK || api.model_pose_dim(model, &pose_dim) != C2G2_OK) {
    fprintf(stderr, "engine_host_stream: %s\n", api.last_error_message());
    goto done;
  }
  api.stream_options_init(&options);
  options.worker_thread = 1; /* the stream computes on its own thread */
  if (api.stream_create(model, &options, &stream) != C2G2_OK ||
      api.stream_latency_seconds(stream, &latency) != C2G2_OK) {
    fprintf(stderr, "engine_host_stream: %s\n", api.last_error_message());
    goto done;
  }
  /* The game thread's retargeter: each pose read goes onto the character's joints. */
  if (api.character_create_mannequin(0, &character) != C2G2_OK ||
      api.pose_retargeter_create(character, NULL, NULL, &retargeter) != C2G2_OK ||
      api.pose_retargeter_joint_count(retargeter, &joints) != C2G2_OK) {
    fprintf(stderr, "engine_host_stream: %s\n", api.last_error_message());
    goto done;
  }
  pose = (float*)malloc((size_t)pose_dim * sizeof(float));
  rotations = (float*)malloc((size_t)joints * 4 * sizeof(float));
  if (!pose || !rotations) goto done;

  source.stream = stream;
  source.seconds = argc > 3 ? atof(argv[3]) : 3.0;
  source.failed = 0;
  clock_gettime(CLOCK_MONOTONIC, &source.start);
  if (pthread_create(&audio, NULL, audio_thread, &source) != 0) goto done;
  audio_started = 1;

  /* The game loop: play the character the stream's playback delay (the latency, a frame, the chunks'
   * length and the hops' compute) behind the speech, read until the line starts playing and then kept. */
  for (tick = 0; !source.failed; ++tick) {
    double play;
    size_t written = 0;
    c2g2_status read;
    sleep_until(&source.start, (double)tick / 60.0);
    if (!reads && !underruns && api.stream_playback_delay_seconds(stream, &delay) != C2G2_OK) {
      fprintf(stderr, "engine_host_stream: %s\n", api.last_error_message());
      goto done;
    }
    play = (double)tick / 60.0 - delay;
    if (play < 0) continue;
    if (play > source.seconds) break;
    read = api.stream_read_time(stream, play, pose, (size_t)pose_dim, &written);
    if (read == C2G2_OK) {
      if (api.pose_retargeter_apply(retargeter, pose, written, rotations, (size_t)joints * 4, NULL, 0) != C2G2_OK) {
        fprintf(stderr, "engine_host_stream: retargeting failed: %s\n", api.last_error_message());
        goto done;
      }
      ++reads; /* here an engine sets `rotations` (x, y, z, w per joint) on its skeleton */
    } else if (read == C2G2_NOT_READY) {
      ++underruns; /* keep showing the last pose */
    } else {
      fprintf(stderr, "engine_host_stream: read failed: %s\n", api.last_error_message());
      goto done;
    }
  }
  /* Every pose of the line was played: the stream has finished it. */
  if (api.stream_finished(stream, &finished) != C2G2_OK || !finished) {
    fprintf(stderr, "engine_host_stream: the stream did not finish the line\n");
    goto done;
  }
  printf("engine_host_stream: %.1f s of speech in 20 ms chunks, latency %.0f ms, played %.0f ms behind, %ld poses read "
         "at 60 Hz onto %d joints, %ld underruns\n",
         source.seconds, latency * 1000, delay * 1000, reads, (int)joints, underruns);
  status = source.failed ? 1 : 0;

done:
  if (audio_started) {
    if (status != 0) source.failed = 1;
    pthread_join(audio, NULL);
  }
  free(pose);
  free(rotations);
  if (api.pose_retargeter_destroy) api.pose_retargeter_destroy(retargeter);
  if (api.character_destroy) api.character_destroy(character);
  api.stream_destroy(stream);
  if (api.model_destroy) api.model_destroy(model);
  return status;
}
