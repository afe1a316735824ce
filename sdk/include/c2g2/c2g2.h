/*
 * c2g2.h: the C ABI of the C2G2 co-speech gesture SDK (speech in, gestures out).
 * C99 and C++; depends on <stdint.h> and <stddef.h> only. Retargeting and
 * export are declared in c2g2/c2g2_plugin.h.
 *
 * USAGE
 *   c2g2_model* model = NULL;
 *   c2g2_session* session = NULL;
 *   c2g2_motion* take = NULL;
 *   if (c2g2_model_load_from_file("pack.c2g2", &model) != C2G2_OK) puts(c2g2_last_error_message());
 *   c2g2_run_options options;
 *   c2g2_run_options_init(&options);
 *   options.sampler = C2G2_SAMPLER_DDIM;
 *   c2g2_session_create(model, &session);
 *   c2g2_session_set_speech_file(session, "speech.wav");
 *   c2g2_session_generate_with_options(session, &options, &take, NULL);
 *   c2g2_motion_write_file(take, "take.json", 0);
 *   c2g2_motion_destroy(take);
 *   c2g2_session_destroy(session);
 *   c2g2_model_destroy(model);
 *
 * OBJECTS AND LIFETIMES
 *   c2g2_model    loaded weights; immutable. Any number of threads and sessions
 *                 may use one model at the same time.
 *   c2g2_session  generation state (options, speech, progress callback). Used
 *                 by one thread at a time; c2g2_session_cancel is the one
 *                 function that may be called on a session from any thread.
 *   c2g2_motion   a gesture clip (direction vectors); immutable once made, so
 *                 it may be read from several threads.
 *   A session keeps its model alive, and motions own their data: objects may be
 *   destroyed in any order, on any thread. Every *_destroy accepts NULL.
 *
 * ERRORS
 *   Fallible functions return c2g2_status (C2G2_OK = 0). On failure the
 *   calling thread's last error message (c2g2_last_error_message) names the
 *   argument, file or field at fault, and no out-parameter has been written.
 *   No C++ exception ever leaves the library.
 *
 * CONVENTIONS
 *   Booleans are int32_t (0 = false, anything else = true). Strings are UTF-8,
 *   paths included. Arrays come through caller buffers with element counts:
 *   call with dst = NULL (or capacity too small) to learn the count in
 *   *written, then call again. Returned strings belong to the library and stay
 *   valid as long as the object that returned them (or, for the last error,
 *   until the next failing call on that thread). Nothing is returned by value
 *   except scalars and pointers.
 *
 * GROWING STRUCTS
 *   Every struct starts with uint32_t struct_size. Fields are only ever added
 *   at the end: a program built against an older header passes its smaller
 *   struct_size and the library defaults the fields it lacks. A struct_size
 *   larger than the library knows (a newer header) is refused, as
 *   C2G2_CHECK_ABI() tells at start-up.
 *
 * CALLBACKS
 *   Every callback takes a void* user_data last (so static functions work, as
 *   Unity IL2CPP requires). Progress callbacks run on the thread that called
 *   generate / inbetween; log callbacks on the thread that logs.
 */
#ifndef C2G2_C2G2_H
#define C2G2_C2G2_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(C2G2_SHARED)
#  if defined(C2G2_BUILD)
#    define C2G2_API __declspec(dllexport)
#  else
#    define C2G2_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && defined(C2G2_BUILD)
#  define C2G2_API __attribute__((visibility("default")))
#else
#  define C2G2_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* What every fallible function returns: C2G2_OK (0) or an error code below. */
typedef int32_t c2g2_status;

/* ---- Versions ----------------------------------------------------------- */

#define C2G2_VERSION_MAJOR 0
#define C2G2_VERSION_MINOR 1
#define C2G2_VERSION_PATCH 0
#define C2G2_VERSION_NUMBER (C2G2_VERSION_MAJOR * 1000000 + C2G2_VERSION_MINOR * 1000 + C2G2_VERSION_PATCH)
/* Bumped on every change that breaks binary compatibility. */
#define C2G2_ABI_VERSION 1

/* "0.1.0": the library's own version, not the header's. */
C2G2_API const char* c2g2_version_string(void);
C2G2_API int32_t c2g2_version_number(void);
C2G2_API int32_t c2g2_abi_version(void);

/* Whether the header a program was compiled with matches the library:
 * C2G2_OK, or C2G2_INVALID_ARGUMENT naming what differs. Use C2G2_CHECK_ABI(),
 * which checks the ABI version and every public struct. */
C2G2_API c2g2_status c2g2_check_abi(int32_t abi_version, size_t sizeof_model_reader);

/* The public structs, for c2g2_check_struct_size. */
#define C2G2_STRUCT_MODEL_READER 0
#define C2G2_STRUCT_RUN_OPTIONS 1
#define C2G2_STRUCT_OPTION_LIMITS 2
#define C2G2_STRUCT_RETARGET_OPTIONS 3 /* c2g2/c2g2_plugin.h */
#define C2G2_STRUCT_EXPORT_OPTIONS 4   /* c2g2/c2g2_plugin.h */
#define C2G2_STRUCT_CHARACTER_LOAD_OPTIONS 5 /* c2g2/c2g2_plugin.h */
#define C2G2_STRUCT_STREAM_OPTIONS 6
/* C2G2_OK when the library takes a struct of `struct_size` bytes (its own
 * size or an older, smaller one); C2G2_INVALID_ARGUMENT naming the struct
 * otherwise. */
C2G2_API c2g2_status c2g2_check_struct_size(int32_t struct_id, size_t struct_size);

/* ---- Errors ------------------------------------------------------------- */

#define C2G2_OK 0
#define C2G2_INVALID_ARGUMENT 1 /* a NULL handle, a bad option, input of the wrong shape */
#define C2G2_IO 2               /* a file could not be read or written */
#define C2G2_PARSE 3            /* a file or buffer is malformed */
#define C2G2_MODEL_INCOMPATIBLE 4
#define C2G2_OUT_OF_MEMORY 5
#define C2G2_CANCELLED 6 /* the progress callback or c2g2_session_cancel stopped a run */
#define C2G2_INTERNAL 7
#define C2G2_NOT_READY 8 /* a live stream has not computed the pose asked for yet */

/* The calling thread's message for its last failing call ("" when none).
 * Valid until the next failing call on this thread. Thread-safe. */
C2G2_API const char* c2g2_last_error_message(void);
/* A static description of a status ("invalid argument", ...); "unknown status" otherwise. */
C2G2_API const char* c2g2_status_string(c2g2_status status);

/* ---- Logging ------------------------------------------------------------ */

#define C2G2_LOG_ERROR 1
#define C2G2_LOG_WARNING 2
#define C2G2_LOG_INFO 3

/* Called with a whole message (no trailing newline); may run on any thread
 * that calls into the library, so it must be thread-safe. */
typedef void (*c2g2_log_fn)(int32_t level, const char* message, void* user_data);
/* Process-wide. NULL restores the default, which writes warnings and errors
 * to stderr. Thread-safe. Warnings include clipped or near-silent speech
 * and samples beyond full scale. */
C2G2_API void c2g2_set_log_callback(c2g2_log_fn callback, void* user_data);

/* ---- Compute ------------------------------------------------------------ */

/* The compute threads of every session that has no count of its own
 * (0 = all cores, the initial setting). A run uses its count on the thread
 * that calls it and restores that thread's count afterwards, so sessions
 * with different counts may generate at the same time on different threads. */
C2G2_API c2g2_status c2g2_set_compute_threads(int32_t threads);

/* ---- Models ------------------------------------------------------------- */

typedef struct c2g2_model c2g2_model;

/* A model pack is a directory with manifest.json and weights.safetensors. */
C2G2_API c2g2_status c2g2_model_load_from_file(const char* pack_dir, c2g2_model** out_model);
/* The two files of a pack, already in memory (copied; the caller keeps its
 * buffers). `label` names the source in messages (may be NULL). */
C2G2_API c2g2_status c2g2_model_load_from_memory(const char* manifest_json, size_t manifest_size,
                                                 const void* weights, size_t weights_size, const char* label,
                                                 c2g2_model** out_model);

/* A user-supplied source of the pack's files (engine pak files, archives,
 * virtual file systems). `name` is "manifest.json" or "weights.safetensors".
 * Both callbacks run on the loading thread, during the load call only. */
typedef struct c2g2_model_reader {
  uint32_t struct_size; /* sizeof(c2g2_model_reader) */
  uint32_t reserved;    /* 0 */
  void* user_data;
  /* Size of the file in bytes, or -1 when it does not exist. */
  int64_t (*size)(const char* name, void* user_data);
  /* Reads `size` bytes at `offset` into `dst`; returns the bytes read
   * (fewer only at the end of the file) or -1 on an error. */
  int64_t (*read)(const char* name, uint64_t offset, void* dst, size_t size, void* user_data);
} c2g2_model_reader;

C2G2_API c2g2_status c2g2_model_load_from_reader(const c2g2_model_reader* reader, const char* label,
                                                 c2g2_model** out_model);
/* The model stays alive while sessions made from it exist. */
C2G2_API void c2g2_model_destroy(c2g2_model* model);

/* The pack's name (owned by the model). */
C2G2_API c2g2_status c2g2_model_name(const c2g2_model* model, const char** out_name);
/* "ted_expressive" or "ted_gesture" (owned by the model). */
C2G2_API c2g2_status c2g2_model_skeleton(const c2g2_model* model, const char** out_skeleton);
/* Motion frames per second (15 for the TED skeletons). */
C2G2_API c2g2_status c2g2_model_fps(const c2g2_model* model, double* out_fps);
/* Floats per frame of a motion (bones × 3). */
C2G2_API c2g2_status c2g2_model_pose_dim(const c2g2_model* model, int32_t* out_pose_dim);
/* Frames of seed poses a take starts from (c2g2_session_set_seed_poses). */
C2G2_API c2g2_status c2g2_model_seed_frame_count(const c2g2_model* model, int32_t* out_frames);
/* 1 when the pack has the speaker-related decoder (real-length output). */
C2G2_API c2g2_status c2g2_model_has_speaker_decoder(const c2g2_model* model, int32_t* out_has);
/* The classifier-free guidance scale the pack samples with by default. */
C2G2_API c2g2_status c2g2_model_guidance_scale(const c2g2_model* model, double* out_scale);
/* Weights of all networks together. */
C2G2_API c2g2_status c2g2_model_parameter_count(const c2g2_model* model, int64_t* out_parameters);
/* The pack's manifest.json as loaded (widths, schedule, defaults, licence,
 * provenance; assets_schema/model_pack.schema.json). Owned by the model. */
C2G2_API c2g2_status c2g2_model_manifest_json(const c2g2_model* model, const char** out_json);

/* The range every generation option is checked against and the value a run
 * uses when the option is left at its default, for this model (the DDIM step
 * limit and the defaults come from the pack's schedule and sampler_defaults).
 * Set struct_size (c2g2_option_limits_init does) and call
 * c2g2_model_option_limits; only the fields struct_size covers are written. */
typedef struct c2g2_option_limits {
  uint32_t struct_size; /* sizeof(c2g2_option_limits) */
  uint32_t reserved;    /* 0 */
  int32_t default_sampler;       /* the pack's sampler_defaults.sampler */
  int32_t max_threads;           /* threads: 0 (all cores) .. max_threads */
  int64_t default_ddpm_steps;    /* DDPM steps when steps is 0 */
  int64_t max_ddpm_steps;        /* DDPM: 1 .. max (other counts than the pack's schedule re-space it) */
  int64_t default_ddim_steps;    /* DDIM steps when steps is 0 */
  int64_t max_ddim_steps;        /* DDIM: 1 .. the pack's schedule length */
  double default_ddim_eta;       /* the pack's sampler_defaults.ddim_eta */
  double max_ddim_eta;           /* eta: 0 .. max */
  double default_guidance_scale; /* the pack's (c2g2_model_guidance_scale) */
  double max_guidance_scale;     /* guidance: 0 .. max */
  uint64_t default_seed;         /* the pack's sampler_defaults.seed */
  int64_t default_pin_radius;
  int64_t min_pin_radius;
  int64_t max_pin_radius;
} c2g2_option_limits;

C2G2_API void c2g2_option_limits_init(c2g2_option_limits* limits);
C2G2_API c2g2_status c2g2_model_option_limits(const c2g2_model* model, c2g2_option_limits* out_limits);

/* ---- Motions ------------------------------------------------------------ */

typedef struct c2g2_motion c2g2_motion;

#define C2G2_REPRESENTATION_UNIT 0        /* unit direction vectors */
#define C2G2_REPRESENTATION_REAL_LENGTH 1 /* real-length bone vectors (speaker decoder) */

#define C2G2_MOTION_FORMAT_JSON 0 /* self-describing text */
#define C2G2_MOTION_FORMAT_C2M 1  /* compact binary, for long clips */

/* From `frames` × pose_dim floats (frames × bones × xyz, row-major), copied.
 * `skeleton` is "ted_expressive" or "ted_gesture"; `fps` in [1, 1000]; every
 * value finite (docs/formats/motion.md). */
C2G2_API c2g2_status c2g2_motion_create(const char* skeleton, int32_t representation, double fps, int64_t frames,
                                        const float* dirs, size_t count, c2g2_motion** out_motion);
/* .json or .c2m, by extension. */
C2G2_API c2g2_status c2g2_motion_read_file(const char* path, c2g2_motion** out_motion);
C2G2_API c2g2_status c2g2_motion_decode(const void* data, size_t size, int32_t format, c2g2_motion** out_motion);
/* .json or .c2m by extension, written atomically; `include_joints` (JSON only)
 * also stores joint positions. */
C2G2_API c2g2_status c2g2_motion_write_file(const c2g2_motion* motion, const char* path, int32_t include_joints);
/* Encodes into `dst` (may be NULL to learn the size): *written is the
 * encoded size; C2G2_INVALID_ARGUMENT when capacity is smaller. */
C2G2_API c2g2_status c2g2_motion_encode(const c2g2_motion* motion, int32_t format, void* dst, size_t capacity,
                                        size_t* written);
C2G2_API void c2g2_motion_destroy(c2g2_motion* motion);

C2G2_API c2g2_status c2g2_motion_frame_count(const c2g2_motion* motion, int64_t* out_frames);
C2G2_API c2g2_status c2g2_motion_fps(const c2g2_motion* motion, double* out_fps);
C2G2_API c2g2_status c2g2_motion_bone_count(const c2g2_motion* motion, int32_t* out_bones);
C2G2_API c2g2_status c2g2_motion_joint_count(const c2g2_motion* motion, int32_t* out_joints);
C2G2_API c2g2_status c2g2_motion_representation(const c2g2_motion* motion, int32_t* out_representation);
/* Owned by the motion. */
C2G2_API c2g2_status c2g2_motion_skeleton(const c2g2_motion* motion, const char** out_skeleton);
/* frames × bones × 3 floats. */
C2G2_API c2g2_status c2g2_motion_copy_dirs(const c2g2_motion* motion, float* dst, size_t capacity, size_t* written);
/* frames × joints × 3 floats: joint positions by the representation's rule. */
C2G2_API c2g2_status c2g2_motion_copy_joint_positions(const c2g2_motion* motion, float* dst, size_t capacity,
                                                      size_t* written);
/* joints int32 parent indices (-1 for the root), in the joint order of
 * c2g2_motion_copy_joint_positions. */
C2G2_API c2g2_status c2g2_motion_joint_parents(const c2g2_motion* motion, int32_t* dst, size_t capacity,
                                               size_t* written);
/* A provenance entry ("sampler", "seed", "model", ...); C2G2_INVALID_ARGUMENT
 * naming the key when absent. Owned by the motion. */
C2G2_API c2g2_status c2g2_motion_provenance(const c2g2_motion* motion, const char* key, const char** out_value);
/* The motion's gesture strokes, in seconds from its first frame: the motion
 * beats the BC metric finds, the times a stream reports as
 * C2G2_STREAM_EVENT_STROKE for the same frames. Unit-direction motions only
 * (a real-length motion is refused). */
C2G2_API c2g2_status c2g2_motion_strokes(const c2g2_motion* motion, double* dst, size_t capacity, size_t* written);

/* ---- Sessions ----------------------------------------------------------- */

typedef struct c2g2_session c2g2_session;

#define C2G2_SAMPLER_DEFAULT (-1) /* the pack's sampler_defaults.sampler */
#define C2G2_SAMPLER_DDPM 0       /* the official sampler (pack's schedule, 500 steps) */
#define C2G2_SAMPLER_DDIM 1       /* the fast sampler (50 steps by default) */

/* Caps on the instruction set of the fused kernels (c2g2_run_options.isa,
 * c2g2_stream_options.isa, c2g2_session_set_isa). */
#define C2G2_ISA_NATIVE 0   /* all the CPU has (capped by $C2G2_ISA) */
#define C2G2_ISA_PORTABLE 1 /* no vector kernels: the libtorch modules run the noise predictor */
#define C2G2_ISA_AVX2 2     /* AVX2 + FMA at most */
#define C2G2_ISA_AVX512 3   /* AVX-512 at most */

/* What the fused kernels' GEMMs compute in (c2g2_run_options.precision,
 * c2g2_stream_options.precision, c2g2_session_set_precision). bf16 runs where
 * the CPU has AVX-512 bf16 or AMX (and oneDNN, within the ISA cap); elsewhere
 * the run computes in float32, and the motion's provenance 'precision' says
 * which ran. */
#define C2G2_PRECISION_DEFAULT 0 /* $C2G2_PRECISION (fp32 or bf16), else float32 */
#define C2G2_PRECISION_FP32 1    /* float32 throughout */
#define C2G2_PRECISION_BF16 2    /* bfloat16 GEMM inputs and weights, float32 accumulation and everything else */

/* Where the noise predictor runs (c2g2_run_options.device,
 * c2g2_stream_options.device, c2g2_session_set_device). CUDA needs a build
 * against a libtorch with CUDA and a visible GPU; elsewhere a run asking for
 * it fails with C2G2_INVALID_ARGUMENT saying so. The GPU path has not been
 * run on a GPU yet. */
#define C2G2_DEVICE_CPU 0  /* the fused kernels or the libtorch modules (default) */
#define C2G2_DEVICE_CUDA 1 /* a CUDA GPU: the libtorch module there, the sampler's arithmetic on the CPU */

/* A seed meaning "the pack's sampler_defaults.seed". */
#define C2G2_SEED_DEFAULT UINT64_MAX

/* Called once per sampler step with the steps done and the total over the
 * whole run; return non-zero to cancel (the run then returns C2G2_CANCELLED). */
typedef int32_t (*c2g2_progress_fn)(int64_t done, int64_t total, void* user_data);

C2G2_API c2g2_status c2g2_session_create(const c2g2_model* model, c2g2_session** out_session);
/* Must not run while the session is generating on another thread. */
C2G2_API void c2g2_session_destroy(c2g2_session* session);

/* The options of one run, passed by pointer to the *_with_options runs.
 * Initialise with c2g2_run_options_init (every field at its default: the
 * pack's sampler_defaults, the model's guidance), then change fields. The
 * limits are those of c2g2_model_option_limits; a run checks them before it
 * samples anything. */
typedef struct c2g2_run_options {
  uint32_t struct_size;  /* sizeof(c2g2_run_options) */
  uint32_t reserved;     /* 0 */
  int32_t sampler;       /* C2G2_SAMPLER_DDPM, C2G2_SAMPLER_DDIM or C2G2_SAMPLER_DEFAULT */
  int32_t threads;       /* 1 .. max_threads, 0 = all cores, -1 (default) = c2g2_set_compute_threads */
  int64_t steps;         /* 0 (default) = the sampler's default steps */
  double ddim_eta;       /* 0 deterministic .. 1 DDPM-like; negative (default) = the pack's */
  double guidance_scale; /* 0 ignores the speech, 1 plain conditional; negative (default) = the model's */
  uint64_t seed;         /* same seed, options and speech: the same motion; C2G2_SEED_DEFAULT = the pack's */
  int32_t as_run;        /* 1 reproduces the official scripts' train-mode behaviour (default 0) */
  int32_t fast_kernels;  /* the fused noise-predictor kernels (AVX2 or AVX-512) where available (default 1) */
  int64_t pin_radius;    /* frames on each side of a pin that are regenerated; 0 (default) = 8 */
  int32_t isa;           /* the most the fused kernels may use: C2G2_ISA_* (default C2G2_ISA_NATIVE) */
  int32_t precision;     /* C2G2_PRECISION_* (default C2G2_PRECISION_DEFAULT; the padding of a struct from
                            before this field, zeroed by c2g2_run_options_init) */
  int32_t device;        /* C2G2_DEVICE_* (default C2G2_DEVICE_CPU) */
} c2g2_run_options;

C2G2_API void c2g2_run_options_init(c2g2_run_options* options);

/* Sticky options: each keeps its value for every later run of the session
 * that passes no c2g2_run_options. */
C2G2_API c2g2_status c2g2_session_set_sampler(c2g2_session* session, int32_t sampler);
/* 0 = the default (c2g2_model_option_limits); DDPM 1 .. 100000, DDIM 1 ..
 * the pack's schedule length (checked by the run, which knows the sampler). */
C2G2_API c2g2_status c2g2_session_set_steps(c2g2_session* session, int64_t steps);
/* DDIM eta in [0, 1]: 0 deterministic .. 1 DDPM-like; negative = the pack's. */
C2G2_API c2g2_status c2g2_session_set_ddim_eta(c2g2_session* session, double eta);
/* How strongly the speech steers the motion: classifier-free guidance scale
 * in [0, 100] (0 ignores the speech, 1 is plain conditional sampling, more
 * follows it harder); a negative value restores the model's own
 * (c2g2_model_guidance_scale, the default). */
C2G2_API c2g2_status c2g2_session_set_guidance_scale(c2g2_session* session, double scale);
/* Same seed, same options, same speech: the same motion (default: the
 * pack's sampler_defaults.seed, also for C2G2_SEED_DEFAULT). */
C2G2_API c2g2_status c2g2_session_set_seed(c2g2_session* session, uint64_t seed);
/* Reproduce the official scripts' train-mode behaviour (default 0). */
C2G2_API c2g2_status c2g2_session_set_as_run(c2g2_session* session, int32_t as_run);
/* Compute threads of this session's runs: 1 .. 1024, 0 = all cores,
 * -1 (the default) = the process setting of c2g2_set_compute_threads. */
C2G2_API c2g2_status c2g2_session_set_threads(c2g2_session* session, int32_t threads);
/* The fused noise-predictor kernels (AVX2 or AVX-512) where available (default 1). */
C2G2_API c2g2_status c2g2_session_set_fast_kernels(c2g2_session* session, int32_t enabled);
/* The most the fused kernels may use, to measure a lesser machine on this
 * one: C2G2_ISA_NATIVE (default: all the CPU has), C2G2_ISA_AVX512,
 * C2G2_ISA_AVX2 or C2G2_ISA_PORTABLE (no vector kernels: the libtorch
 * modules run the noise predictor, as on a CPU without AVX2). The environment variable C2G2_ISA
 * (native, avx512, avx2, portable) caps every run of the process as well;
 * the lower cap wins. */
C2G2_API c2g2_status c2g2_session_set_isa(c2g2_session* session, int32_t isa);
/* The instruction set the fused kernels use under `isa` (a C2G2_ISA_* cap)
 * on this CPU with $C2G2_ISA applied: C2G2_ISA_AVX512, C2G2_ISA_AVX2 or
 * C2G2_ISA_PORTABLE. */
C2G2_API c2g2_status c2g2_kernel_isa(int32_t isa, int32_t* out_isa);
/* What the fused kernels' GEMMs compute in for this session's runs:
 * C2G2_PRECISION_DEFAULT ($C2G2_PRECISION, else fp32), C2G2_PRECISION_FP32 or
 * C2G2_PRECISION_BF16 (float32 where the CPU has no bf16). */
C2G2_API c2g2_status c2g2_session_set_precision(c2g2_session* session, int32_t precision);
/* Where this session's runs compute the noise predictor: C2G2_DEVICE_CPU
 * (default) or C2G2_DEVICE_CUDA (checked by each run: without CUDA it fails
 * with C2G2_INVALID_ARGUMENT saying so). */
C2G2_API c2g2_status c2g2_session_set_device(c2g2_session* session, int32_t device);
/* The precision a run asking for `precision` (a C2G2_PRECISION_*) computes in
 * on this CPU, $C2G2_PRECISION and $C2G2_ISA applied: C2G2_PRECISION_FP32 or
 * C2G2_PRECISION_BF16. */
C2G2_API c2g2_status c2g2_kernel_precision(int32_t precision, int32_t* out_precision);
/* seed_frame_count × pose_dim unit direction vectors seeding the take;
 * count 0 (dirs may be NULL) restores the dataset mean pose. */
C2G2_API c2g2_status c2g2_session_set_seed_poses(c2g2_session* session, const float* dirs, size_t count);
/* The first seed_frame_count frames of a unit motion of the model's skeleton. */
C2G2_API c2g2_status c2g2_session_set_seed_poses_from_motion(c2g2_session* session, const c2g2_motion* motion);
/* Real-length output: pose_dim real-length bone vectors of the speaker (one
 * frame); count 0 turns real-length output off. Needs the speaker decoder. */
C2G2_API c2g2_status c2g2_session_set_reference(c2g2_session* session, const float* bone_vectors, size_t count);
/* Frame `frame` of a real-length motion as the reference. */
C2G2_API c2g2_status c2g2_session_set_reference_from_motion(c2g2_session* session, const c2g2_motion* motion,
                                                            int64_t frame);
/* A speaker profile (.json, format "c2g2-speaker") or a real-length motion
 * file (.json / .c2m), whose frame `frame` is used. */
C2G2_API c2g2_status c2g2_session_set_reference_file(c2g2_session* session, const char* path, int64_t frame);
/* NULL removes the callback. */
C2G2_API c2g2_status c2g2_session_set_progress_callback(c2g2_session* session, c2g2_progress_fn callback,
                                                        void* user_data);

/* The speech to gesture to: any rate and channel count, brought to 16 kHz
 * mono. Kept by the session for every later run (in-betweening needs the
 * speech of the take it edits). */
C2G2_API c2g2_status c2g2_session_set_speech_file(c2g2_session* session, const char* path);
/* An encoded file in memory (WAV, FLAC, OGG, ...). */
C2G2_API c2g2_status c2g2_session_set_speech_encoded(c2g2_session* session, const void* data, size_t size);
/* `frames` frames of `channels` interleaved float samples in [-1, 1]. A NaN
 * or infinite sample is refused (C2G2_INVALID_ARGUMENT, naming its frame and
 * channel); finite samples beyond [-1, 1] are clipped to it, with a warning
 * through the log callback. */
C2G2_API c2g2_status c2g2_session_set_speech_samples(c2g2_session* session, const float* interleaved, int64_t frames,
                                                     int32_t channels, int32_t sample_rate);
/* Samples of the speech at 16 kHz mono. */
C2G2_API c2g2_status c2g2_session_speech_sample_count(const c2g2_session* session, int64_t* out_samples);
/* Frames a take of the current speech has. */
C2G2_API c2g2_status c2g2_session_take_frame_count(const c2g2_session* session, int64_t* out_frames);

/* A take covering the whole speech. *out_unit receives the unit motion;
 * out_real (may be NULL) the real-length motion when a reference is set
 * (NULL is stored there otherwise). */
C2G2_API c2g2_status c2g2_session_generate(c2g2_session* session, c2g2_motion** out_unit, c2g2_motion** out_real);
/* Regenerates frames [begin, end) of `keep` (a unit motion of this speech's
 * take length, e.g. an earlier take) and keeps every other frame; the frames
 * next to the interval blend. Outputs as for generate. */
C2G2_API c2g2_status c2g2_session_inbetween(c2g2_session* session, const c2g2_motion* keep, int64_t begin,
                                            int64_t end, c2g2_motion** out_unit, c2g2_motion** out_real);
/* The same runs with this run's options instead of the sticky ones; the
 * session's speech, seed poses, reference and pins are used as for the runs
 * above. `options` NULL: the sticky options. */
C2G2_API c2g2_status c2g2_session_generate_with_options(c2g2_session* session, const c2g2_run_options* options,
                                                        c2g2_motion** out_unit, c2g2_motion** out_real);
C2G2_API c2g2_status c2g2_session_inbetween_with_options(c2g2_session* session, const c2g2_run_options* options,
                                                         const c2g2_motion* keep, int64_t begin, int64_t end,
                                                         c2g2_motion** out_unit, c2g2_motion** out_real);

/* ---- Keyframe pins ------------------------------------------------------ */

/* Pins the take to a pose at `frame`: `dirs` holds pose_dim unit direction
 * vectors (a frame of a take, or made by hand; used as given, no bone may be
 * zero, NaN or Inf). generate and inbetween then pass exactly through that
 * pose at that frame, and the frames within the pin radius on
 * each side are regenerated (repainted) so the motion leads into and out of
 * it; frames further away are left as an unpinned run makes them. A pin on a
 * frame that already has one replaces it. Pins stay for every later run.
 * inbetween honours the pins inside its interval (frames it keeps stay as they
 * are); a run fails naming the pin when one lies outside the take. */
C2G2_API c2g2_status c2g2_session_set_pin(c2g2_session* session, int64_t frame, const float* dirs, size_t count);
/* Frame `motion_frame` of a unit motion of the model's skeleton as the pin. */
C2G2_API c2g2_status c2g2_session_set_pin_from_motion(c2g2_session* session, int64_t frame, const c2g2_motion* motion,
                                                      int64_t motion_frame);
/* C2G2_INVALID_ARGUMENT when `frame` has no pin. */
C2G2_API c2g2_status c2g2_session_remove_pin(c2g2_session* session, int64_t frame);
C2G2_API c2g2_status c2g2_session_clear_pins(c2g2_session* session);
/* The pinned frames, ascending. */
C2G2_API c2g2_status c2g2_session_pin_frames(const c2g2_session* session, int64_t* dst, size_t capacity,
                                             size_t* written);
/* Frames on each side of a pin that are regenerated to lead into it:
 * 1 .. 60, default 8 (about half a second at 15 fps). */
C2G2_API c2g2_status c2g2_session_set_pin_radius(c2g2_session* session, int64_t frames);

/* ---- Speech ------------------------------------------------------------- */

/* The session's speech as 16 kHz mono samples (for waveforms and playback). */
C2G2_API c2g2_status c2g2_session_copy_speech(const c2g2_session* session, float* dst, size_t capacity,
                                              size_t* written);
/* Onset times in seconds of mono speech, detected as the BC metric does
 * (librosa's onset_detect); `sample_rate` 8000 .. 192000. */
C2G2_API c2g2_status c2g2_detect_onsets(const float* samples, int64_t count, int32_t sample_rate, double* dst,
                                        size_t capacity, size_t* written);

/* Asks the session's run in flight to stop: it returns C2G2_CANCELLED within
 * one sampler step. A cancel when no run is going on does nothing, so it
 * never stops a later run. Callable from any thread, at any time while the
 * session exists. */
C2G2_API c2g2_status c2g2_session_cancel(c2g2_session* session);

/* ---- Live streams ------------------------------------------------------- */

/* A character that gestures while it speaks: speech is pushed as it arrives
 * (a text-to-speech engine, a microphone), gestures are read back a bounded
 * time later. The stream works in hops of hop_frames frames: a hop is due
 * once the speech reaches lookahead_seconds past its last frame, and its
 * frames are then computed (one diffusion window ending there, the frames
 * already given kept and blended into) and become readable. The latency
 * from a sample's arrival to its pose is at most (hop_frames / fps +
 * lookahead_seconds) plus one hop's compute time. What a stream gives never
 * changes once readable, and depends only on the speech, the options and the
 * seed: not on chunk sizes, timing or which thread computes the hops.
 *
 * THREADS: one thread pushes speech (the audio thread); any thread reads
 * poses and state (the game thread). The hops are computed either by the
 * host, calling c2g2_stream_process (an engine's job system owns the threads),
 * or by the stream's own worker thread (worker_thread = 1). Every stream
 * function may be called from any thread; c2g2_stream_destroy stops the
 * worker within one sampler step and must not race another call on the same
 * stream. Several streams may share one model (one per character). */
typedef struct c2g2_stream c2g2_stream;

typedef struct c2g2_stream_options {
  uint32_t struct_size;     /* sizeof(c2g2_stream_options) */
  uint32_t reserved;        /* 0 */
  double lookahead_seconds; /* future speech each frame is sampled with: 0 .. 2 s less the hop; negative (default) = 0.5 */
  int32_t hop_frames;       /* frames per hop: 1 .. 30; 0 (default) = 2 */
  int32_t threads;          /* compute threads of the hops: 1 .. 1024, 0 = all cores; default 1 */
  int64_t steps;            /* DDIM steps per hop; 0 (default) = 10 */
  double ddim_eta;          /* negative (default) = the pack's */
  double guidance_scale;    /* negative (default) = the model's */
  uint64_t seed;            /* C2G2_SEED_DEFAULT (default) = the pack's */
  int32_t fast_kernels;     /* the fused kernels (AVX2 or AVX-512) where available (default 1) */
  int32_t worker_thread;    /* 1: the stream's own thread computes the hops; 0 (default): c2g2_stream_process */
  double history_seconds;   /* poses stay readable this long: 3 .. 86400; 0 (default) = 60 */
  int64_t keyframe_radius;  /* frames on each side of a keyframe that lead into it: 1 .. 60; 0 (default) = 8 */
  int32_t isa;              /* the most the fused kernels may use: C2G2_ISA_* (default C2G2_ISA_NATIVE) */
  int32_t precision;        /* C2G2_PRECISION_* (default C2G2_PRECISION_DEFAULT; the padding of a struct from
                               before this field, zeroed by c2g2_stream_options_init) */
  int32_t device;           /* C2G2_DEVICE_* (default C2G2_DEVICE_CPU) */
} c2g2_stream_options;
C2G2_API void c2g2_stream_options_init(c2g2_stream_options* options);

/* `options` NULL: the defaults. The options are checked here, once. Creating
 * computes one hop on silence on the calling thread (tens of milliseconds:
 * c2g2_stream_playback_delay_seconds), so create streams before the speech,
 * e.g. when a level loads. */
C2G2_API c2g2_status c2g2_stream_create(const c2g2_model* model, const c2g2_stream_options* options,
                                        c2g2_stream** out_stream);
C2G2_API void c2g2_stream_destroy(c2g2_stream* stream);

/* Speech as it arrives: `frames` frames of `channels` interleaved samples at
 * `sample_rate` (1000 .. 768000 Hz), float in [-1, 1] or int16. Any chunk
 * size, 0 included. The first chunk fixes the rate and channel count until
 * c2g2_stream_reset. A NaN or infinite sample is refused (naming its frame
 * and channel; the chunk is dropped, the stream goes on); samples beyond
 * [-1, 1] are clipped. Cheap: never computes a hop. */
C2G2_API c2g2_status c2g2_stream_push_float(c2g2_stream* stream, const float* interleaved, int64_t frames,
                                            int32_t channels, int32_t sample_rate);
C2G2_API c2g2_status c2g2_stream_push_int16(c2g2_stream* stream, const int16_t* interleaved, int64_t frames,
                                            int32_t channels, int32_t sample_rate);
/* The speech is over: its last frames are computed with silence after it.
 * Pushing again before c2g2_stream_reset is refused. */
C2G2_API c2g2_status c2g2_stream_end_speech(c2g2_stream* stream);
/* Back to the start for the next line: speech and poses cleared, a hop in
 * flight dropped; the options, callback and worker stay. */
C2G2_API c2g2_status c2g2_stream_reset(c2g2_stream* stream);

/* A keyframe into the live stream, e.g. when a dialogue system asks for a
 * "point" or a "shrug": the stream passes exactly through the pose (pose_dim
 * unit direction vectors; no bone zero, NaN or Inf) at the frame nearest
 * `seconds` (of the speech's clock), leading into and out of it over
 * keyframe_radius frames, as offline pins do. The frames before it lead
 * into it as far as they are still to be computed: insert a keyframe at
 * least the stream's latency ahead of the poses ready. A frame already
 * readable is refused (C2G2_INVALID_ARGUMENT); a second keyframe on a frame
 * replaces the first. c2g2_stream_reset removes them all. */
C2G2_API c2g2_status c2g2_stream_insert_keyframe(c2g2_stream* stream, double seconds, const float* dirs,
                                                 size_t count);
/* Frame `motion_frame` of a unit motion of the model's skeleton (a gesture clip) as the keyframe. */
C2G2_API c2g2_status c2g2_stream_insert_keyframe_from_motion(c2g2_stream* stream, double seconds,
                                                             const c2g2_motion* motion, int64_t motion_frame);
/* The line starts from the character's pose: frames 0 .. n - 1 of the
 * stream are the `count` = n * pose_dim floats at `dirs` (1 to 4 poses of
 * unit direction vectors, e.g. the pose the character holds when the line
 * begins, or the last frames of the animation before it), and the motion
 * continues from them as an offline window continues from its seed. Without
 * it a stream starts from the rest pose. Only before the first frames are
 * computed (C2G2_INVALID_ARGUMENT after); c2g2_stream_reset goes back to the
 * rest pose. */
C2G2_API c2g2_status c2g2_stream_start_from(c2g2_stream* stream, const float* dirs, size_t count);

/* Computes every hop that is due on the calling thread; *out_frames_ready
 * (may be NULL) receives the frames readable. C2G2_INVALID_ARGUMENT for a
 * stream with a worker thread. */
C2G2_API c2g2_status c2g2_stream_process(c2g2_stream* stream, int64_t* out_frames_ready);
/* c2g2_stream_process for `count` streams at once (several characters on
 * screen), on the calling thread, until none has a hop due: hops due together
 * in streams that sample alike (one model, the same steps, guidance,
 * kernels, precision, device and threads) run as one batch, one network call
 * a step for all of them. Each stream's motion is what c2g2_stream_process
 * gives it (to the last bit with the fused float32 kernels). *out_hops (may
 * be NULL) receives the hops computed. C2G2_INVALID_ARGUMENT for a stream
 * with a worker thread, a NULL stream or one listed twice. */
C2G2_API c2g2_status c2g2_streams_process(c2g2_stream* const* streams, size_t count, int64_t* out_hops);
/* Called on the computing thread after each hop with the frames now
 * readable; NULL removes it. */
typedef void (*c2g2_stream_ready_fn)(int64_t frames_ready, void* user_data);
C2G2_API c2g2_status c2g2_stream_set_ready_callback(c2g2_stream* stream, c2g2_stream_ready_fn callback,
                                                    void* user_data);

/* Frames 0 .. frames_ready - 1 are readable (frames at the model's fps). */
C2G2_API c2g2_status c2g2_stream_frames_ready(const c2g2_stream* stream, int64_t* out_frames);
/* 1 once c2g2_stream_end_speech was called and every frame of the speech is readable. */
C2G2_API c2g2_status c2g2_stream_finished(const c2g2_stream* stream, int32_t* out_finished);
/* The longest wait, in seconds, from a sample's arrival to its pose, compute
 * time aside: lookahead_seconds, or the hop's own frames when those are longer. */
C2G2_API c2g2_status c2g2_stream_latency_seconds(const c2g2_stream* stream, double* out_seconds);
/* How far behind the speech clock to read (c2g2_stream_read_time) so that
 * the poses are ready: the latency above, one frame (reads blend towards the
 * next frame), the longest chunk pushed (a hop waits for the chunk that
 * completes its speech) and twice the compute of the slowest hop, both since
 * the stream was created. c2g2_stream_create runs one hop on silence, which
 * starts the hops' measure (and pays the one-time costs before the speech
 * instead of at its start). Read it once a line's first chunk is pushed and
 * play the line at that delay. */
C2G2_API c2g2_status c2g2_stream_playback_delay_seconds(const c2g2_stream* stream, double* out_seconds);
/* The unit direction vectors (pose_dim floats) of frame `frame`, or at
 * `seconds` (blended between the two frames around it; a finished stream
 * holds its last frame to the end of the speech). C2G2_NOT_READY for a
 * pose not computed yet (the message says up to where poses are ready);
 * C2G2_INVALID_ARGUMENT for one older than history_seconds. Buffers as
 * everywhere (dst NULL to learn the count). */
C2G2_API c2g2_status c2g2_stream_read_frame(const c2g2_stream* stream, int64_t frame, float* dst, size_t capacity,
                                            size_t* written);
C2G2_API c2g2_status c2g2_stream_read_time(const c2g2_stream* stream, double seconds, float* dst, size_t capacity,
                                           size_t* written);

/* Events for gameplay, taken by the game thread in the order they happen. */
#define C2G2_STREAM_EVENT_STROKE 0 /* a gesture stroke ends: a motion beat, as the BC metric finds them */
#define C2G2_STREAM_EVENT_SPEECH_ONSET 1 /* an onset of the speech the stream heard, as the BC metric finds them */
/* The oldest event not taken yet: *out_has_event 1 with its kind and time
 * (seconds of the speech's clock), or 0 when none waits; other kinds may be
 * added, so skip those you do not know. Events come in the order they are
 * found: a hop's speech onsets as the frames they fall in become readable,
 * strokes one frame after the stroke ends. At most 1024 events wait (older
 * ones are dropped). c2g2_stream_reset clears them. */
C2G2_API c2g2_status c2g2_stream_poll_event(c2g2_stream* stream, int32_t* out_has_event, int32_t* out_kind,
                                            double* out_seconds);

/* Real-length output, as c2g2_session_set_reference gives takes: with a
 * reference (pose_dim real-length bone vectors of the speaker, one frame)
 * every hop also decodes its window through the model's speaker decoder
 * (C2G2_MODEL_INCOMPATIBLE for a pack without one), and real-length frames
 * are kept beside the directions, blended at the joins as they are, bone
 * lengths bounded as in takes (the rest pose or start poses a stream starts
 * from, and keyframes, are the speaker decoder's frames of their latents).
 * Set it before the first hop (start poses may come first) or after
 * c2g2_stream_reset, which keeps it; later is refused (C2G2_INVALID_ARGUMENT).
 * count 0 (bone_vectors may be NULL) removes it. */
C2G2_API c2g2_status c2g2_stream_set_reference(c2g2_stream* stream, const float* bone_vectors, size_t count);
/* Frame `frame` of a real-length motion as the reference. */
C2G2_API c2g2_status c2g2_stream_set_reference_from_motion(c2g2_stream* stream, const c2g2_motion* motion,
                                                           int64_t frame);
/* A speaker profile (.json, format "c2g2-speaker") or a real-length motion
 * file (.json / .c2m), whose frame `frame` is used. */
C2G2_API c2g2_status c2g2_stream_set_reference_file(c2g2_stream* stream, const char* path, int64_t frame);
/* The real-length bone vectors (pose_dim floats) of frame `frame`, or at
 * `seconds`, as c2g2_stream_read_frame and c2g2_stream_read_time give the
 * directions (the same C2G2_NOT_READY and C2G2_INVALID_ARGUMENT); without
 * a reference C2G2_INVALID_ARGUMENT. */
C2G2_API c2g2_status c2g2_stream_read_frame_real(const c2g2_stream* stream, int64_t frame, float* dst,
                                                 size_t capacity, size_t* written);
C2G2_API c2g2_status c2g2_stream_read_time_real(const c2g2_stream* stream, double seconds, float* dst,
                                                size_t capacity, size_t* written);

/* Checks the ABI version and the size of every struct of this header (and,
 * where c2g2/c2g2_plugin.h is included, of the plugin's) against the library:
 * C2G2_OK, or the first failing status with its message. */
static inline c2g2_status c2g2_check_abi_structs_(void) {
  c2g2_status status = c2g2_check_abi(C2G2_ABI_VERSION, sizeof(c2g2_model_reader));
  if (status == C2G2_OK) status = c2g2_check_struct_size(C2G2_STRUCT_RUN_OPTIONS, sizeof(c2g2_run_options));
  if (status == C2G2_OK) status = c2g2_check_struct_size(C2G2_STRUCT_OPTION_LIMITS, sizeof(c2g2_option_limits));
  if (status == C2G2_OK) status = c2g2_check_struct_size(C2G2_STRUCT_STREAM_OPTIONS, sizeof(c2g2_stream_options));
  return status;
}
#define C2G2_CHECK_ABI() c2g2_check_abi_structs_()

#ifdef __cplusplus
}
#endif

#endif /* C2G2_C2G2_H */
