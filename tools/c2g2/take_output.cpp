#include "take_output.h"

#include "core/error.h"
#include "io/output_location.h"
#include "motion/motion_io.h"
#include "pipeline/retarget_job.h"
#include "sampler/isa_setting.h"
#include "sampler/precision_setting.h"
#include "shared_options.h"

namespace c2g2::cli {
namespace {

RetargetJob retarget_job(const TakeOutput& output) {
  RetargetJob job;
  job.character = output.character;
  job.character_files.allow_outside_folder = output.allow_outside_uris;
  job.map_file = output.map_file;
  job.out = output.out;
  job.preview = output.preview;
  job.report = output.report;
  return job;
}

}  // namespace

void apply_sampler_settings(GestureSession& session, const SamplerSettings& s) {
  std::optional<SamplerKind> sampler;
  if (s.sampler) sampler = *s.sampler == "ddim" ? SamplerKind::kDdim : SamplerKind::kDdpm;
  session.set_sampler(sampler);
  session.set_steps(s.steps);
  session.set_ddim_eta(s.eta);
  session.set_guidance_scale(s.guidance);
  session.set_seed(s.seed);
  session.set_threads(s.threads);
  session.set_isa(parse_isa(s.isa, "--isa"));
  session.set_precision(parse_precision(s.precision, "--precision"));
  session.set_device(device_option(s.device));
}

bool TakeOutput::animates() const { return is_retarget_output(out); }

void check_take_output(const TakeOutput& output) {
  if (!output.animates()) {
    if (!output.character.empty() || !output.preview.empty() || !output.map_file.empty())
      fail(ErrorCode::kInvalidArgument, "a character, a map and a preview need a .glb, .gltf or .bvh output");
    check_output_location(output.out);
    return;
  }
  check_retarget_job(retarget_job(output));
}

WrittenTake write_take(const TakeOutput& output, const Motion& motion, const Motion& unit, const Waveform& heard) {
  WrittenTake written;
  if (output.animates()) {
    RetargetJob job = retarget_job(output);
    job.animation.markers = gesture_markers(unit, heard);
    const RetargetJobReport report = run_retarget_job(job, motion);
    written.files = report.written;
    written.report = report.text();
    return written;
  }
  MotionWriteOptions write;
  write.include_joints = output.joints;
  write_motion(output.out, motion, write);
  written.files = {output.out};
  return written;
}

}  // namespace c2g2::cli
