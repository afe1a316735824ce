#include "sampler/generation_plan.h"

#include <string>
#include <thread>

#include "core/error.h"
#include "motion/bone_vector_check.h"
#include "sampler/isa_setting.h"
#include "sampler/precision_setting.h"

namespace c2g2 {
namespace {

[[noreturn]] void bad(const std::string& message) { fail(ErrorCode::kInvalidArgument, message); }

std::string number(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

size_t bones_of(const ModelPackManifest& m) { return static_cast<size_t>(m.pose_dim / 3); }

SamplerKind sampler_named(const std::string& name) { return name == "ddim" ? SamplerKind::kDdim : SamplerKind::kDdpm; }

int64_t planned_steps(const OptionDefaults& d, SamplerKind sampler, int64_t steps) {
  if (steps == 0) return sampler == SamplerKind::kDdim ? d.ddim_steps : d.ddpm_steps;
  if (sampler == SamplerKind::kDdim && steps > d.max_ddim_steps)
    bad("DDIM takes 1 to " + std::to_string(d.max_ddim_steps) + " steps (the pack's schedule), got " +
        std::to_string(steps));
  return steps;
}

std::vector<KeyframePin> checked_pins(const ModelPackManifest& manifest, const std::vector<KeyframePin>& pins,
                                      int64_t frames) {
  int64_t previous = -1;
  for (const KeyframePin& pin : pins) {
    const std::string name = "the pin at frame " + std::to_string(pin.frame);
    if (pin.frame < 0 || pin.frame >= frames)
      bad(name + " lies outside the take's " + std::to_string(frames) + " frames");
    if (pin.frame <= previous) bad("pins must be ascending, one per frame: " + name);
    previous = pin.frame;
    check_pin_pose(manifest, pin.pose, name);
  }
  return pins;
}

}  // namespace

OptionDefaults option_defaults(const ModelPackManifest& m) {
  OptionDefaults d;
  d.sampler = sampler_named(m.default_sampler);
  d.max_ddim_steps = m.num_steps;
  d.ddpm_steps = d.sampler == SamplerKind::kDdpm ? m.default_steps : m.num_steps;
  d.ddim_steps = d.sampler == SamplerKind::kDdim ? m.default_steps : std::min(kDefaultDdimSteps, m.num_steps);
  d.ddim_eta = m.default_ddim_eta;
  d.guidance_scale = m.guidance_scale;
  d.seed = m.default_seed;
  return d;
}

void check_steps(int64_t steps) {
  if (steps < 0 || steps > kMaxSamplerSteps)
    bad("steps must be in [1, " + std::to_string(kMaxSamplerSteps) + "] (0: the default), got " + std::to_string(steps));
}

void check_ddim_eta(double eta) {
  if (!(eta >= 0.0 && eta <= kMaxDdimEta)) bad("eta must be in [0, " + number(kMaxDdimEta) + "], got " + number(eta));
}

void check_guidance_scale(double scale) {
  if (!(scale >= 0.0 && scale <= kMaxGuidanceScale))
    bad("guidance scale must be in [0, " + number(kMaxGuidanceScale) + "], got " + number(scale));
}

void check_pin_radius(int64_t radius) {
  if (radius < kMinPinRadius || radius > kMaxPinRadius)
    bad("the pin radius must be in [" + std::to_string(kMinPinRadius) + ", " + std::to_string(kMaxPinRadius) +
        "] frames, got " + std::to_string(radius));
}

void check_threads(int threads) {
  if (threads < 0 || threads > kMaxThreads)
    bad("threads must be in [0, " + std::to_string(kMaxThreads) + "] (0: all cores), got " + std::to_string(threads));
}

void check_seed_poses(const ModelPackManifest& m, const std::vector<float>& poses) {
  if (poses.empty()) return;
  const size_t expected = static_cast<size_t>(m.n_pre_poses * m.pose_dim);
  if (poses.size() != expected)
    bad("seed poses must be " + std::to_string(m.n_pre_poses) + " frames × " + std::to_string(m.pose_dim) + " = " +
        std::to_string(expected) + " values, got " + std::to_string(poses.size()));
  if (auto problem = bone_vector_problem(poses.data(), poses.size(), bones_of(m), {0.0, kMaxDirectionLength}))
    bad("seed poses: " + *problem);
}

void check_reference_frame(const ModelPackManifest& m, bool has_speaker_decoder, const std::vector<float>& bones) {
  if (bones.empty()) return;
  if (!has_speaker_decoder)
    fail(ErrorCode::kModelIncompatible, "model pack '" + m.name +
                                            "' has no speaker-related decoder, so it cannot make real-length output");
  if (static_cast<int64_t>(bones.size()) != m.pose_dim)
    bad("the reference must be " + std::to_string(m.pose_dim) +
        " values (one frame of real-length bone vectors), got " + std::to_string(bones.size()));
  if (auto problem =
          bone_vector_problem(bones.data(), bones.size(), bones_of(m), {kMinBoneVectorLength, kMaxBoneLength}))
    bad("the reference frame: " + *problem);
}

void check_pin_pose(const ModelPackManifest& m, const std::vector<float>& pose, const std::string& name) {
  if (static_cast<int64_t>(pose.size()) != m.pose_dim)
    bad(name + " has " + std::to_string(pose.size()) + " values, expected pose_dim = " + std::to_string(m.pose_dim));
  if (auto problem =
          bone_vector_problem(pose.data(), pose.size(), bones_of(m), {kMinBoneVectorLength, kMaxDirectionLength}))
    bad(name + ": " + *problem);
}

int resolved_threads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

GenerationPlan plan_generation(const ModelPackManifest& manifest, bool has_speaker_decoder,
                               const GenerationOptions& options, int64_t take_frames) {
  const OptionDefaults defaults = option_defaults(manifest);
  GenerationPlan plan;
  plan.sampler = options.sampler.value_or(defaults.sampler);
  check_steps(options.steps);
  plan.steps = planned_steps(defaults, plan.sampler, options.steps);
  plan.ddim_eta = options.ddim_eta.value_or(defaults.ddim_eta);
  check_ddim_eta(plan.ddim_eta);
  plan.guidance_scale = options.guidance_scale.value_or(defaults.guidance_scale);
  if (options.guidance_scale) check_guidance_scale(plan.guidance_scale);
  plan.seed = options.seed.value_or(defaults.seed);
  plan.as_run = options.as_run;
  plan.fast_kernels = options.fast_kernels;
  plan.kernel_isa = effective_isa(options.isa);
  plan.device = options.device;
  // bf16 is the fused kernels' (the CPU's); a GPU run computes in float32.
  plan.precision = effective_precision(options.precision, plan.fast_kernels && plan.device == ComputeDevice::kCpu,
                                       plan.kernel_isa);
  check_threads(options.threads);
  plan.threads = resolved_threads(options.threads);
  check_pin_radius(options.pin_radius);
  plan.pin_radius = options.pin_radius;
  plan.take_frames = take_frames;
  check_seed_poses(manifest, options.seed_poses);
  plan.seed_poses = options.seed_poses;
  check_reference_frame(manifest, has_speaker_decoder, options.reference_frame);
  plan.reference_frame = options.reference_frame;
  plan.pins = checked_pins(manifest, options.pins, take_frames);
  return plan;
}

}  // namespace c2g2
