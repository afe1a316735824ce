// The ranges every generation option is checked against, in one place: the
// plan (sampler/generation_plan.h) checks them, c2g2_model_option_limits
// reports them, and the CLI's and the viewer's controls take them from there.
#pragma once

#include <cstdint>

namespace c2g2 {

constexpr int64_t kMaxSamplerSteps = 100000;  // DDPM re-spaces its schedule to any count up to this
constexpr int64_t kDefaultDdimSteps = 50;      // unless the pack's sampler_defaults choose DDIM
constexpr double kMaxDdimEta = 1.0;
constexpr double kMaxGuidanceScale = 100.0;
constexpr int64_t kMinPinRadius = 1;
constexpr int64_t kMaxPinRadius = 60;
constexpr int64_t kDefaultPinRadius = 8;  // about half a second at 15 fps
constexpr int kMaxThreads = 1024;

}  // namespace c2g2
