// Beat Consistency and its onset detection on synthetic inputs, no data needed.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "core/error.h"
#include "metrics/beat_consistency.h"
#include "audio/onset_detection.h"
#include "audio/real_fft.h"
#include "motion/skeleton.h"

namespace c2g2::metrics {
namespace {

using namespace c2g2::audio;

constexpr int kRate = 16000;
constexpr int64_t kClip = 36267;  // a training clip, 34/15 s
const double kPi = std::acos(-1.0);

// ---- FFT and STFT ---------------------------------------------------------

TEST(RealFft, MatchesADirectDft) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise;
  for (int n : {2, 8, 64, 2048}) {
    std::vector<double> x(static_cast<size_t>(n));
    for (double& v : x) v = noise(rng);
    const RealFft fft(n);
    std::vector<std::complex<double>> out(static_cast<size_t>(fft.bins()));
    fft.forward(x.data(), out.data());
    for (int k = 0; k < fft.bins(); ++k) {
      std::complex<long double> direct = 0;
      for (int j = 0; j < n; ++j) direct += std::polar<long double>(x[j], -2.0L * kPi * k * j / n);
      EXPECT_NEAR(out[k].real(), double(direct.real()), 1e-12 * n) << "n " << n << " bin " << k;
      EXPECT_NEAR(out[k].imag(), double(direct.imag()), 1e-12 * n) << "n " << n << " bin " << k;
    }
  }
}

TEST(RealFft, RejectsLengthsThatAreNotPowersOfTwo) {
  EXPECT_THROW(RealFft(0), Error);
  EXPECT_THROW(RealFft(1), Error);
  EXPECT_THROW(RealFft(1000), Error);
}

TEST(Stft, PeriodicHannAndFrameGrid) {
  const std::vector<double> w = hann_window(kOnsetFftSize);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_DOUBLE_EQ(w[kOnsetFftSize / 2], 1.0);
  for (int n = 1; n < kOnsetFftSize; ++n) EXPECT_NEAR(w[n], w[kOnsetFftSize - n], 1e-15) << n;  // periodic symmetry

  const std::vector<float> y(kClip, 0.25f);
  const auto spectrum = stft(y.data(), kClip, StftPadding::kConstant);
  EXPECT_EQ(spectrum.rows, 1025);
  EXPECT_EQ(spectrum.cols, 71);
  // A fully covered frame of a constant signal has DC = 0.25·Σw = 0.25·1024.
  EXPECT_NEAR(spectrum(0, 35).real(), 256.0, 1e-3);
  EXPECT_NEAR(std::abs(spectrum(5, 35)), 0.0, 1e-3);
  // Zero padding leaves the first frame half empty (Σ w[1024..2047] = 512.5);
  // reflecting a constant does not.
  EXPECT_NEAR(spectrum(0, 0).real(), 0.25 * 512.5, 1e-3);
  EXPECT_NEAR(stft(y.data(), kClip, StftPadding::kReflect)(0, 0).real(), 256.0, 1e-3);
  EXPECT_THROW(stft(y.data(), 0, StftPadding::kConstant), Error);
}

TEST(MelFilterbank, SlaneyLayout) {
  const std::vector<double> edges = mel_band_edges(8000.0);
  ASSERT_EQ(edges.size(), 130u);
  EXPECT_EQ(edges.front(), 0.0);
  EXPECT_NEAR(edges.back(), 8000.0, 1e-9);
  for (size_t i = 1; i < edges.size(); ++i) EXPECT_GT(edges[i], edges[i - 1]);
  // Linear below 1 kHz: 200/3 Hz per mel.
  EXPECT_NEAR(edges[1] - edges[0], edges[2] - edges[1], 1e-9);

  const Matrix<float> bank = mel_filterbank(kRate, 8000.0);
  for (int64_t b = 0; b < bank.rows; ++b) {
    double sum = 0;
    for (int64_t k = 0; k < bank.cols; ++k) sum += bank(b, k);
    EXPECT_GT(sum, 0.0) << "band " << b;
  }
  // With librosa ≤ 0.8's fmax of 11025 Hz at 16 kHz, the top 11 bands lie above Nyquist.
  const Matrix<float> old_bank = mel_filterbank(kRate, 11025.0);
  for (int64_t b = 0; b < old_bank.rows; ++b) {
    double sum = 0;
    for (int64_t k = 0; k < old_bank.cols; ++k) sum += old_bank(b, k);
    if (b >= 117) EXPECT_EQ(sum, 0.0) << "band " << b;
    else EXPECT_GT(sum, 0.0) << "band " << b;
  }
}

TEST(PowerToDb, FloorsEightyDecibelsBelowThePeak) {
  Matrix<float> mel(1, 3);
  mel.values = {1.0f, 1e-3f, 0.0f};
  const Matrix<float> db = power_to_db(mel);
  EXPECT_EQ(db.values[0], 0.0f);
  EXPECT_NEAR(db.values[1], -30.0f, 1e-5);
  EXPECT_EQ(db.values[2], -80.0f);  // amin would give −100
}

// ---- peak picking -----------------------------------------------------------

TEST(PeakPick, ParametersFollowTheSampleRate) {
  const PeakPickParams p = onset_peak_pick_params(kRate);
  EXPECT_EQ(p.pre_max, 0);
  EXPECT_EQ(p.post_max, 1);
  EXPECT_EQ(p.pre_avg, 3);
  EXPECT_EQ(p.post_avg, 4);
  EXPECT_EQ(p.wait, 0);
  EXPECT_EQ(p.delta, 0.07f);
  // librosa's own default rate gives other windows.
  const PeakPickParams q = onset_peak_pick_params(22050);
  EXPECT_EQ(q.pre_max, 1);
  EXPECT_EQ(q.post_max, 1);
  EXPECT_EQ(q.pre_avg, 4);
  EXPECT_EQ(q.post_avg, 5);
  EXPECT_EQ(q.wait, 1);
}

TEST(PeakPick, ThresholdIsTheTruncatedSevenFrameMeanPlusDelta) {
  const std::vector<float> x = {0.f, 0.f, 0.f, 0.7f, 0.f, 0.f, 0.f, 0.f};
  const std::vector<float> t = peak_threshold(x, onset_peak_pick_params(kRate));
  EXPECT_FLOAT_EQ(t[0], 0.7f / 4 + 0.07f);  // frames 0..3
  EXPECT_FLOAT_EQ(t[3], 0.7f / 7 + 0.07f);  // frames 0..6
  EXPECT_FLOAT_EQ(t[7], 0.07f);             // frames 4..7
}

TEST(PeakPick, AdjacentFramesAreBothPickedAt16kHzButNotWithAWait) {
  const std::vector<float> x = {0.f, 0.f, 0.f, 0.f, 1.f, 0.9f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f};
  EXPECT_EQ(pick_onsets(x, onset_peak_pick_params(kRate)), (std::vector<int64_t>{4, 5}));
  // At 22 050 Hz frame 5 is no local maximum, and the wait would skip it anyway.
  EXPECT_EQ(pick_onsets(x, onset_peak_pick_params(22050)), (std::vector<int64_t>{4}));
}

TEST(PeakPick, DegenerateEnvelopesHaveNoOnsets) {
  const PeakPickParams p = onset_peak_pick_params(kRate);
  EXPECT_TRUE(pick_onsets(std::vector<float>(10, 0.0f), p).empty());
  std::vector<float> x(10, 0.0f);
  x[4] = 1.0f;
  x[6] = NAN;
  EXPECT_TRUE(pick_onsets(x, p).empty());
  PeakPickParams bad = p;
  bad.post_max = 0;
  EXPECT_THROW(pick_onsets(x, bad), Error);
}

TEST(PeakPick, NormalisationSpansZeroToOne) {
  const std::vector<float> x = normalize_onset_envelope({2.0f, 4.0f, 3.0f});
  EXPECT_EQ(x, (std::vector<float>{0.0f, 1.0f, 0.5f}));
  EXPECT_EQ(frames_to_time({0, 3, 70}, kRate), (std::vector<double>{0.0, 0.096, 70 * 512 / 16000.0}));
}

// ---- whole onset detection ---------------------------------------------------

TEST(OnsetDetection, ClickTrainGivesOnsetsAtTheClicks) {
  const std::vector<double> clicks = {0.3, 0.8, 1.3, 1.9};
  std::vector<float> y(kClip, 0.0f);
  for (double c : clicks) y[static_cast<size_t>(c * kRate)] = 0.5f;
  const std::vector<double> onsets =
      onset_times(y.data(), kClip, librosa_onset_settings(LibrosaOnsetVersion::kV0_10));
  ASSERT_FALSE(onsets.empty());
  // librosa's envelope lags an impulse by about one frame (32 ms).
  const auto near_a_click = [&](double t) {
    for (double c : clicks)
      if (t >= c - 0.04 && t <= c + 0.1) return true;
    return false;
  };
  for (double t : onsets) EXPECT_TRUE(near_a_click(t)) << "onset at " << t << " s";
  for (double c : clicks) {
    bool found = false;
    for (double t : onsets) found = found || (t >= c - 0.04 && t <= c + 0.1);
    EXPECT_TRUE(found) << "click at " << c << " s";
  }
}

TEST(OnsetDetection, SilenceHasNoOnsets) {
  const std::vector<float> y(kClip, 0.0f);
  for (auto version : {LibrosaOnsetVersion::kV0_10, LibrosaOnsetVersion::kV0_8}) {
    const OnsetSettings s = librosa_onset_settings(version);
    const std::vector<float> env = onset_envelope(y.data(), kClip, s);
    EXPECT_EQ(env, std::vector<float>(71, 0.0f));
    EXPECT_TRUE(onset_frames(y.data(), kClip, s).empty());
  }
}

TEST(OnsetDetection, TheLastThousandSamplesAreInvisible) {
  // librosa drops the envelope's last two differences when it re-centres it.
  std::vector<float> y(kClip, 0.0f);
  y[kClip - 300] = 1.0f;
  EXPECT_TRUE(onset_frames(y.data(), kClip, librosa_onset_settings(LibrosaOnsetVersion::kV0_10)).empty());
}

// ---- motion beats and the score ------------------------------------------------

TEST(MotionBeats, ConstantsPerSkeleton) {
  const MotionBeatConstants& expressive = motion_beat_constants(SkeletonKind::kTedExpressive);
  EXPECT_EQ(expressive.pairs.size(), 41u);
  EXPECT_EQ(expressive.change_angle.size(), 41u);
  EXPECT_EQ(expressive.vector_count, 44);
  EXPECT_EQ(expressive.threshold, 0.001);
  const MotionBeatConstants& ted = motion_beat_constants(SkeletonKind::kTedGesture);
  EXPECT_EQ(ted.pairs.size(), 4u);
  EXPECT_EQ(ted.vector_count, 9);
  EXPECT_EQ(ted.threshold, 0.03);
  EXPECT_EQ(official_bc_normalization(SkeletonKind::kTedExpressive), BcNormalization::kPerFrame);
  EXPECT_EQ(official_bc_normalization(SkeletonKind::kTedGesture), BcNormalization::kPerBone);
}

struct V3 {
  double x, y, z;
};
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 unit(V3 a) {
  const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return {a.x / n, a.y / n, a.z / n};
}
// Rodrigues' rotation of v about the unit axis k.
V3 rotate(V3 v, V3 k, double angle) {
  const V3 kv = cross(k, v);
  const double kdv = k.x * v.x + k.y * v.y + k.z * v.z, c = std::cos(angle), s = std::sin(angle);
  return {v.x * c + kv.x * s + k.x * kdv * (1 - c), v.y * c + kv.y * s + k.y * kdv * (1 - c),
          v.z * c + kv.z * s + k.z * kdv * (1 - c)};
}

// TED Gesture mean pose whose forearm (bone 5) swings in the plane of the
// upper arm (bone 4), opening the elbow by the given angle each frame.
std::vector<float> swinging_forearm(const std::vector<double>& degrees_per_frame) {
  const SkeletonSpec& spec = skeleton_spec(SkeletonKind::kTedGesture);
  const int bones = spec.bone_count();
  const auto bone = [&](int b) { return V3{spec.mean_dir_vec[3 * b], spec.mean_dir_vec[3 * b + 1], spec.mean_dir_vec[3 * b + 2]}; };
  const V3 axis = unit(cross(bone(4), bone(5)));
  std::vector<float> motion;
  double angle = 0;
  for (size_t t = 0; t < degrees_per_frame.size(); ++t) {
    angle += degrees_per_frame[t] * kPi / 180;
    for (int b = 0; b < bones; ++b) {
      const V3 v = b == 5 ? rotate(bone(5), axis, angle) : bone(b);
      motion.insert(motion.end(), {float(v.x), float(v.y), float(v.z)});
    }
  }
  return motion;
}

TEST(MotionBeats, AStopBeforeADirectionChangeIsABeat) {
  // Swing one way, hold still at frame 10, swing back.
  std::vector<double> speed(34, 5.0);
  speed[0] = 0;
  speed[10] = 0;
  for (size_t t = 11; t < speed.size(); ++t) speed[t] = -5.0;
  const std::vector<float> motion = swinging_forearm(speed);
  for (BcNormalization mode : {BcNormalization::kPerBone, BcNormalization::kPerFrame}) {
    const MotionBeats beats = motion_beats(SkeletonKind::kTedGesture, motion.data(), 34, mode);
    ASSERT_EQ(beats.angle_change.size(), 34u);
    EXPECT_EQ(beats.angle_change[0], 0.0);
    EXPECT_NEAR(beats.angle_change[10], 0.0, 1e-6);
    if (mode == BcNormalization::kPerBone) {
      // 5° on pair (4, 5) alone: (5/180) / change_angle / 4 pairs.
      EXPECT_NEAR(beats.angle_change[5], 5.0 / 180 / 0.007043459918349981 / 4, 1e-4);
      EXPECT_EQ(beats.frames, (std::vector<int64_t>{10}));
      EXPECT_EQ(beats.times, (std::vector<double>{10 / 15.0}));
    } else {
      // Whole-frame normalisation divides every inner product by ‖V‖² ≈ 9,
      // so angle changes shrink about tenfold; this dip stays deep enough.
      EXPECT_EQ(beats.frames, (std::vector<int64_t>{10}));
    }
  }
}

TEST(MotionBeats, SteadyMotionAndStillnessHaveNoBeats) {
  EXPECT_TRUE(motion_beats(SkeletonKind::kTedGesture, swinging_forearm(std::vector<double>(34, 0.0)).data(), 34,
                           BcNormalization::kPerBone)
                  .frames.empty());
  // 2° a frame keeps the elbow angle (83° in the mean pose) below 180°.
  EXPECT_TRUE(motion_beats(SkeletonKind::kTedGesture, swinging_forearm(std::vector<double>(34, 2.0)).data(), 34,
                           BcNormalization::kPerBone)
                  .frames.empty());
  // A dip shallower than TED's threshold of 0.03 is no beat: 0.1° gives 0.02.
  std::vector<double> speed(34, 2.0);
  speed[12] = 1.9;
  EXPECT_TRUE(motion_beats(SkeletonKind::kTedGesture, swinging_forearm(speed).data(), 34, BcNormalization::kPerBone)
                  .frames.empty());
}

TEST(MotionBeats, PerBoneIgnoresBoneLengthsPerFrameDoesNot) {
  std::vector<double> speed(34, 4.0);
  speed[8] = 0;
  std::vector<float> motion = swinging_forearm(speed);
  std::vector<float> stretched = motion;
  for (size_t t = 0; t < 34; ++t)
    for (int a = 0; a < 3; ++a) stretched[t * 27 + 3 * 3 + a] *= 1.5f;  // bone 3 longer in every frame
  const auto per_bone = [](const std::vector<float>& m, BcNormalization n) {
    return motion_beats(SkeletonKind::kTedGesture, m.data(), 34, n).angles;
  };
  const std::vector<double> a = per_bone(motion, BcNormalization::kPerBone);
  const std::vector<double> b = per_bone(stretched, BcNormalization::kPerBone);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-7) << i;
  EXPECT_NE(per_bone(motion, BcNormalization::kPerFrame), per_bone(stretched, BcNormalization::kPerFrame));
}

TEST(BeatAlignmentScore, GaussianOfTheNearestBeat) {
  EXPECT_EQ(beat_alignment_score({1.0}, {1.0}), 1.0);
  EXPECT_NEAR(beat_alignment_score({1.0}, {0.2, 1.1, 2.0}), std::exp(-0.5), 1e-15);
  EXPECT_NEAR(beat_alignment_score({0.5, 1.0}, {0.5}), (1.0 + std::exp(-0.25 / 0.02)) / 2, 1e-15);
  EXPECT_THROW(beat_alignment_score({}, {1.0}), Error);
  EXPECT_THROW(beat_alignment_score({1.0}, {}), Error);
}

TEST(BeatConsistency, AverageIsWeightedByOnsetsAndSkipsAreCounted) {
  BeatConsistency bc(official_bc_options(SkeletonKind::kTedExpressive));
  EXPECT_TRUE(std::isnan(bc.value()));
  EXPECT_EQ(bc.add_times({}, {0.5}), BcSampleOutcome::kNoMotionBeat);
  EXPECT_EQ(bc.add_times({0.5}, {}), BcSampleOutcome::kNoAudioOnset);
  EXPECT_TRUE(std::isnan(bc.value()));
  EXPECT_EQ(bc.add_times({0.5}, {0.5}), BcSampleOutcome::kScored);
  EXPECT_EQ(bc.add_times({0.5}, {0.6, 0.6, 0.6}), BcSampleOutcome::kScored);
  EXPECT_NEAR(bc.value(), (1.0 + 3 * std::exp(-0.5)) / 4, 1e-12);
  EXPECT_EQ(bc.scored_samples(), 2);
  EXPECT_EQ(bc.audio_onset_count(), 4);
  EXPECT_EQ(bc.skipped_no_motion_beat(), 1);
  EXPECT_EQ(bc.skipped_no_audio_onset(), 1);
  EXPECT_EQ(bc.samples_added(), 4);
  EXPECT_EQ(bc.motion_beat_count(), 3);
}

TEST(BeatConsistency, SilentAudioIsSkippedNotDividedByZero) {
  std::vector<double> speed(34, 5.0);
  speed[10] = 0;
  const std::vector<float> motion = swinging_forearm(speed);
  const std::vector<float> silence(kClip, 0.0f);
  BeatConsistency bc(official_bc_options(SkeletonKind::kTedGesture));
  EXPECT_EQ(bc.add_sample(motion.data(), 34, silence.data(), kClip), BcSampleOutcome::kNoAudioOnset);
  EXPECT_EQ(bc.skipped_no_audio_onset(), 1);
  EXPECT_EQ(bc.scored_samples(), 0);
}

}  // namespace
}  // namespace c2g2::metrics
