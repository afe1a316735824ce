/* The growing structs exactly as version 0.1.0 of c2g2.h ships them. A
 * program built against that header passes these bytes; every later library
 * must take them. Never edit: append a file for a newer version instead. */
#ifndef C2G2_FROZEN_0_1_STRUCTS_H
#define C2G2_FROZEN_0_1_STRUCTS_H

#include <stdint.h>

typedef struct frozen_0_1_run_options {
  uint32_t struct_size;
  uint32_t reserved;
  int32_t sampler;
  int32_t threads;
  int64_t steps;
  double ddim_eta;
  double guidance_scale;
  uint64_t seed;
  int32_t as_run;
  int32_t fast_kernels;
  int64_t pin_radius;
} frozen_0_1_run_options;

typedef struct frozen_0_1_option_limits {
  uint32_t struct_size;
  uint32_t reserved;
  int32_t default_sampler;
  int32_t max_threads;
  int64_t default_ddpm_steps;
  int64_t max_ddpm_steps;
  int64_t default_ddim_steps;
  int64_t max_ddim_steps;
  double default_ddim_eta;
  double max_ddim_eta;
  double default_guidance_scale;
  double max_guidance_scale;
  uint64_t default_seed;
  int64_t default_pin_radius;
  int64_t min_pin_radius;
  int64_t max_pin_radius;
} frozen_0_1_option_limits;

#endif
