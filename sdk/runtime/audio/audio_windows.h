// The official long-sequence windowing (reference spec §8): a 16 kHz clip is
// cut into windows of 34 motion frames (34/15 s) every 30 frames (2 s), the
// last 4 frames of each window seeding the next. The arithmetic follows the
// official Python expressions in double precision, so that window starts
// match it sample for sample (they are not always multiples of 32000).
#pragma once

#include <cstdint>
#include <vector>

#include "audio/waveform.h"

namespace c2g2 {

constexpr int kWindowFrames = 34;  // n_poses
constexpr int kSeedFrames = 4;     // n_pre_poses
constexpr int kMotionFps = 15;     // motion_resampling_framerate

// int(34/15 * 16000): the window the official long generation feeds the
// audio encoder. Training clips are one sample longer, round(34/15 * 16000).
// Both give 34 encoder frames, so either length is a valid input.
constexpr int64_t kWindowSamples = static_cast<int64_t>(double(kWindowFrames) / kMotionFps * kSpeechSampleRate);
constexpr int64_t kTrainingClipSamples =
    static_cast<int64_t>(double(kWindowFrames) / kMotionFps * kSpeechSampleRate + 0.5);
static_assert(kWindowSamples == 36266 && kTrainingClipSamples == 36267, "34/15 s at 16 kHz");

// N = 1 below 34/15 s, else ceil((length - 34/15 s) / 2 s) + 1. Note that a
// training-length clip (36267 samples) is just over 34/15 s: 2 windows.
int64_t window_count(int64_t num_samples);
// floor(i * 2 s / length * num_samples), evaluated as the official code does.
int64_t window_start_sample(int64_t num_samples, int64_t window);
// Frames of the blended result: 34 + 30 * (windows - 1).
int64_t take_frame_count(int64_t windows);
// Window `window` of a 16 kHz waveform, zero-padded at the end when short.
std::vector<float> window_samples(const Waveform& audio, int64_t window, int64_t window_len = kWindowSamples);

}  // namespace c2g2
