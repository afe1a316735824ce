// A run's options resolved against a pack into a plan: the pack's
// sampler_defaults where the user sets nothing, every limit checked once.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sampler/generation_plan.h"

namespace c2g2 {
namespace {

constexpr int64_t kTake = 94;  // frames of a three-window take

ModelPackManifest pack(const std::string& sampler = "ddpm", int64_t steps = 500) {
  ModelPackManifest m;
  m.name = "plan test";
  m.pose_dim = 6;
  m.n_pre_poses = 4;
  m.num_steps = 500;
  m.guidance_scale = 1.15;
  m.default_sampler = sampler;
  m.default_steps = steps;
  m.default_ddim_eta = 0.25;
  m.default_seed = 77;
  return m;
}

GenerationPlan plan(const GenerationOptions& o, const ModelPackManifest& m = pack(), bool srd = true) {
  return plan_generation(m, srd, o, kTake);
}

void expect_refused(const GenerationOptions& o, const std::string& words, const ModelPackManifest& m = pack(),
                    bool srd = true) {
  try {
    plan(o, m, srd);
    ADD_FAILURE() << "accepted; expected a refusal mentioning '" << words << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(GenerationPlan, AnUnsetRunTakesThePacksSamplerDefaults) {
  const GenerationPlan ddpm = plan({});
  EXPECT_EQ(ddpm.sampler, SamplerKind::kDdpm);
  EXPECT_EQ(ddpm.steps, 500);
  EXPECT_DOUBLE_EQ(ddpm.ddim_eta, 0.25);
  EXPECT_DOUBLE_EQ(ddpm.guidance_scale, 1.15);
  EXPECT_EQ(ddpm.seed, 77u);
  EXPECT_EQ(ddpm.pin_radius, kDefaultPinRadius);
  EXPECT_EQ(ddpm.take_frames, kTake);

  const GenerationPlan ddim = plan({}, pack("ddim", 20));
  EXPECT_EQ(ddim.sampler, SamplerKind::kDdim);
  EXPECT_EQ(ddim.steps, 20);
}

TEST(GenerationPlan, TheOtherSamplerKeepsItsOwnDefaultSteps) {
  GenerationOptions o;
  o.sampler = SamplerKind::kDdim;
  EXPECT_EQ(plan(o).steps, kDefaultDdimSteps);  // the pack's 500 are DDPM's
  o.sampler = SamplerKind::kDdpm;
  EXPECT_EQ(plan(o, pack("ddim", 20)).steps, 500);  // the whole schedule
}

TEST(GenerationPlan, WhatTheUserSetsWins) {
  GenerationOptions o;
  o.sampler = SamplerKind::kDdim;
  o.steps = 8;
  o.ddim_eta = 1.0;
  o.guidance_scale = 0.0;
  o.seed = 3;
  o.threads = 2;
  const GenerationPlan p = plan(o);
  EXPECT_EQ(p.steps, 8);
  EXPECT_DOUBLE_EQ(p.ddim_eta, 1.0);
  EXPECT_DOUBLE_EQ(p.guidance_scale, 0.0);
  EXPECT_EQ(p.seed, 3u);
  EXPECT_EQ(p.threads, 2);
  o.threads = 0;
  EXPECT_GE(plan(o).threads, 1) << "0 threads is all cores";
}

TEST(GenerationPlan, DdimStepsAreBoundByThePacksSchedule) {
  GenerationOptions o;
  o.sampler = SamplerKind::kDdim;
  o.steps = 500;
  EXPECT_EQ(plan(o).steps, 500);
  o.steps = 501;
  expect_refused(o, "DDIM takes 1 to 500 steps");
  o.sampler = SamplerKind::kDdpm;  // DDPM re-spaces to any count up to the limit
  EXPECT_EQ(plan(o).steps, 501);
  o.steps = kMaxSamplerSteps + 1;
  expect_refused(o, "steps must be in");
  o.steps = -1;
  expect_refused(o, "steps must be in");
}

TEST(GenerationPlan, RefusesScalarsOutOfRange) {
  GenerationOptions o;
  o.guidance_scale = kMaxGuidanceScale + 1;
  expect_refused(o, "guidance scale");
  o.guidance_scale = std::nan("");
  expect_refused(o, "guidance scale");
  o = {};
  o.ddim_eta = 1.5;
  expect_refused(o, "eta");
  o = {};
  o.pin_radius = 0;
  expect_refused(o, "pin radius");
  o.pin_radius = kMaxPinRadius + 1;
  expect_refused(o, "pin radius");
  o = {};
  o.threads = kMaxThreads + 1;
  expect_refused(o, "threads");
}

TEST(GenerationPlan, ChecksSeedPosesAndTheReference) {
  GenerationOptions o;
  o.seed_poses.assign(4 * 6, 0.5f);
  EXPECT_EQ(plan(o).seed_poses.size(), 24u);
  o.seed_poses.pop_back();
  expect_refused(o, "seed poses must be 4 frames");
  o.seed_poses.assign(24, NAN);
  expect_refused(o, "NaN");
  o = {};
  o.reference_frame.assign(6, 0.3f);
  EXPECT_EQ(plan(o).reference_frame.size(), 6u);
  try {
    plan(o, pack(), /*srd=*/false);
    ADD_FAILURE() << "a reference without a speaker decoder was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kModelIncompatible);
  }
  o.reference_frame.resize(5);
  expect_refused(o, "the reference must be 6 values");
}

TEST(GenerationPlan, ChecksPinsAgainstTheTake) {
  const std::vector<float> pose = {1, 0, 0, 0, 1, 0};
  GenerationOptions o;
  o.pins = {{10, pose}, {kTake - 1, pose}};
  EXPECT_EQ(plan(o).pins.size(), 2u);
  o.pins = {{kTake, pose}};
  expect_refused(o, "lies outside the take's 94 frames");
  o.pins = {{20, pose}, {10, pose}};
  expect_refused(o, "ascending");
  o.pins = {{10, {1, 0, 0, 0, 0, 0}}};
  expect_refused(o, "bone 1 is zero");
  o.pins = {{10, {1, 0, 0}}};
  expect_refused(o, "has 3 values");
}

}  // namespace
}  // namespace c2g2
