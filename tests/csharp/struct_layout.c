/* struct_layout: the size of every public struct of c2g2.h and c2g2_plugin.h
 * and the offset and size of each of its fields, as this C compiler lays
 * them out, one line each:
 *   struct NAME SIZE
 *   field NAME FIELD OFFSET SIZE
 * plugin/csharp/tests/AbiCheck.cs compares the C# binding's structs with it. */
#include <stddef.h>
#include <stdio.h>

#include "c2g2/c2g2.h"
#include "c2g2/c2g2_plugin.h"

#define STRUCT(type) printf("struct %s %zu\n", #type, sizeof(type))
#define FIELD(type, field) \
  printf("field %s %s %zu %zu\n", #type, #field, offsetof(type, field), sizeof(((type*)0)->field))

int main(void) {
  STRUCT(c2g2_model_reader);
  FIELD(c2g2_model_reader, struct_size);
  FIELD(c2g2_model_reader, reserved);
  FIELD(c2g2_model_reader, user_data);
  FIELD(c2g2_model_reader, size);
  FIELD(c2g2_model_reader, read);

  STRUCT(c2g2_option_limits);
  FIELD(c2g2_option_limits, struct_size);
  FIELD(c2g2_option_limits, reserved);
  FIELD(c2g2_option_limits, default_sampler);
  FIELD(c2g2_option_limits, max_threads);
  FIELD(c2g2_option_limits, default_ddpm_steps);
  FIELD(c2g2_option_limits, max_ddpm_steps);
  FIELD(c2g2_option_limits, default_ddim_steps);
  FIELD(c2g2_option_limits, max_ddim_steps);
  FIELD(c2g2_option_limits, default_ddim_eta);
  FIELD(c2g2_option_limits, max_ddim_eta);
  FIELD(c2g2_option_limits, default_guidance_scale);
  FIELD(c2g2_option_limits, max_guidance_scale);
  FIELD(c2g2_option_limits, default_seed);
  FIELD(c2g2_option_limits, default_pin_radius);
  FIELD(c2g2_option_limits, min_pin_radius);
  FIELD(c2g2_option_limits, max_pin_radius);

  STRUCT(c2g2_run_options);
  FIELD(c2g2_run_options, struct_size);
  FIELD(c2g2_run_options, reserved);
  FIELD(c2g2_run_options, sampler);
  FIELD(c2g2_run_options, threads);
  FIELD(c2g2_run_options, steps);
  FIELD(c2g2_run_options, ddim_eta);
  FIELD(c2g2_run_options, guidance_scale);
  FIELD(c2g2_run_options, seed);
  FIELD(c2g2_run_options, as_run);
  FIELD(c2g2_run_options, fast_kernels);
  FIELD(c2g2_run_options, pin_radius);
  FIELD(c2g2_run_options, isa);
  FIELD(c2g2_run_options, precision);
  FIELD(c2g2_run_options, device);

  STRUCT(c2g2_stream_options);
  FIELD(c2g2_stream_options, struct_size);
  FIELD(c2g2_stream_options, reserved);
  FIELD(c2g2_stream_options, lookahead_seconds);
  FIELD(c2g2_stream_options, hop_frames);
  FIELD(c2g2_stream_options, threads);
  FIELD(c2g2_stream_options, steps);
  FIELD(c2g2_stream_options, ddim_eta);
  FIELD(c2g2_stream_options, guidance_scale);
  FIELD(c2g2_stream_options, seed);
  FIELD(c2g2_stream_options, fast_kernels);
  FIELD(c2g2_stream_options, worker_thread);
  FIELD(c2g2_stream_options, history_seconds);
  FIELD(c2g2_stream_options, keyframe_radius);
  FIELD(c2g2_stream_options, isa);
  FIELD(c2g2_stream_options, precision);
  FIELD(c2g2_stream_options, device);

  STRUCT(c2g2_character_load_options);
  FIELD(c2g2_character_load_options, struct_size);
  FIELD(c2g2_character_load_options, reserved);
  FIELD(c2g2_character_load_options, allow_outside_uris);

  STRUCT(c2g2_retarget_options);
  FIELD(c2g2_retarget_options, struct_size);
  FIELD(c2g2_retarget_options, reserved);
  FIELD(c2g2_retarget_options, mask);
  FIELD(c2g2_retarget_options, base_clip);
  FIELD(c2g2_retarget_options, weight);
  FIELD(c2g2_retarget_options, body_correction);
  FIELD(c2g2_retarget_options, proportions);

  STRUCT(c2g2_export_options);
  FIELD(c2g2_export_options, struct_size);
  FIELD(c2g2_export_options, reserved);
  FIELD(c2g2_export_options, animation_name);
  FIELD(c2g2_export_options, markers);
  FIELD(c2g2_export_options, marker_count);

  STRUCT(c2g2_marker);
  FIELD(c2g2_marker, seconds);
  FIELD(c2g2_marker, kind);
  FIELD(c2g2_marker, label);

  STRUCT(c2g2_body_capsule);
  FIELD(c2g2_body_capsule, joint);
  FIELD(c2g2_body_capsule, part);
  FIELD(c2g2_body_capsule, side);
  FIELD(c2g2_body_capsule, ax);
  FIELD(c2g2_body_capsule, ay);
  FIELD(c2g2_body_capsule, az);
  FIELD(c2g2_body_capsule, bx);
  FIELD(c2g2_body_capsule, by);
  FIELD(c2g2_body_capsule, bz);
  FIELD(c2g2_body_capsule, radius);
  return 0;
}
