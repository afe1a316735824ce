/* A program built against the structs of c2g2.h 0.1.0 (frozen_abi/) runs
 * against this library: it fills its own copy of c2g2_run_options by hand
 * (no c2g2_run_options_init, as an old program compiled its own size in),
 * and an even older, shorter prefix gets the defaults of what it lacks.
 * Usage: test_capi_frozen_abi MODEL_DIR. Exit 0 = pass. */
#include "c2g2/c2g2.h"
#include "frozen_abi/c2g2_0_1_structs.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

#define CHECK(cond)                                                                      \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      fprintf(stderr, "%s:%d: check failed: %s (%s)\n", __FILE__, __LINE__, #cond,     \
              c2g2_last_error_message());                                                \
      ++failures;                                                                        \
    }                                                                                    \
  } while (0)

static frozen_0_1_run_options fast_run(void) {
  frozen_0_1_run_options o;
  memset(&o, 0, sizeof o);
  o.struct_size = sizeof o;
  o.sampler = C2G2_SAMPLER_DDIM;
  o.threads = 1;
  o.steps = 2;
  o.ddim_eta = 0.0;
  o.guidance_scale = -1.0;
  o.seed = 4;
  o.fast_kernels = 1;
  o.pin_radius = 0;
  return o;
}

static int run_seed(c2g2_session* session, const void* options) {
  c2g2_motion* take = NULL;
  const char* seed = NULL;
  int value = -1;
  if (c2g2_session_generate_with_options(session, (const c2g2_run_options*)options, &take, NULL) != C2G2_OK) return -1;
  if (c2g2_motion_provenance(take, "seed", &seed) == C2G2_OK) value = (int)strtol(seed, NULL, 10);
  c2g2_motion_destroy(take);
  return value;
}

int main(int argc, char** argv) {
  c2g2_model* model = NULL;
  c2g2_session* session = NULL;
  float speech[32000];
  size_t i;
  frozen_0_1_run_options run;
  frozen_0_1_option_limits limits;
  if (argc != 2) {
    fprintf(stderr, "usage: %s MODEL_DIR\n", argv[0]);
    return 2;
  }
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_RUN_OPTIONS, sizeof(frozen_0_1_run_options)) == C2G2_OK);
  CHECK(c2g2_check_struct_size(C2G2_STRUCT_OPTION_LIMITS, sizeof(frozen_0_1_option_limits)) == C2G2_OK);
  if (c2g2_model_load_from_file(argv[1], &model) != C2G2_OK) {
    fprintf(stderr, "%s\n", c2g2_last_error_message());
    return 1;
  }
  for (i = 0; i < sizeof speech / sizeof speech[0]; ++i)
    speech[i] = (float)(0.3 * sin(2.0 * 3.14159265358979 * 180.0 * (double)i / 16000.0));
  CHECK(c2g2_session_create(model, &session) == C2G2_OK);
  CHECK(c2g2_session_set_speech_samples(session, speech, (int64_t)(sizeof speech / sizeof speech[0]), 1, 16000) ==
        C2G2_OK);

  run = fast_run();
  CHECK(run_seed(session, &run) == 4);

  /* An older program whose struct ended before pin_radius: the field lies
   * outside its struct_size, so whatever follows is never read. */
  run = fast_run();
  run.struct_size = (uint32_t)offsetof(frozen_0_1_run_options, pin_radius);
  run.pin_radius = 9999; /* would be refused if read */
  CHECK(run_seed(session, &run) == 4);

  /* A struct that ends after steps: eta, guidance and the seed take their
   * defaults (the pack's seed). */
  run = fast_run();
  run.struct_size = (uint32_t)offsetof(frozen_0_1_run_options, ddim_eta);
  run.ddim_eta = 7.0; /* outside the struct, ignored */
  {
    c2g2_option_limits current;
    c2g2_option_limits_init(&current);
    CHECK(c2g2_model_option_limits(model, &current) == C2G2_OK);
    CHECK(run_seed(session, &run) == (int)current.default_seed);
  }

  /* The limits, into the old struct; a prefix gets only what it covers. */
  memset(&limits, 0x7f, sizeof limits);
  limits.struct_size = sizeof limits;
  CHECK(c2g2_model_option_limits(model, (c2g2_option_limits*)&limits) == C2G2_OK);
  CHECK(limits.struct_size == sizeof limits && limits.max_pin_radius == 60 && limits.min_pin_radius == 1);
  memset(&limits, 0x7f, sizeof limits);
  limits.struct_size = (uint32_t)offsetof(frozen_0_1_option_limits, default_ddpm_steps);
  CHECK(c2g2_model_option_limits(model, (c2g2_option_limits*)&limits) == C2G2_OK);
  CHECK(limits.default_sampler == C2G2_SAMPLER_DDPM || limits.default_sampler == C2G2_SAMPLER_DDIM);
  CHECK(limits.default_ddpm_steps == 0x7f7f7f7f7f7f7f7f);

  c2g2_session_destroy(session);
  c2g2_model_destroy(model);
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
