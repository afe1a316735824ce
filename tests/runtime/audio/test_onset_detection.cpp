// The librosa onset path, stage by stage, against ../golden/bc (librosa
// 0.10.2.post1; `*_v081` results from 0.8.1). Every stage is fed the golden
// output of the previous one; tolerances are those of the README's §7.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <string>
#include <vector>

#include "bc_golden.h"
#include "audio/onset_detection.h"
#include "test_paths.h"

namespace c2g2::audio {
namespace {

using test::count_inexact;
using test::golden_doubles;
using test::max_abs_error;
using test::max_rel_error;
using test::open_bc_golden;

constexpr int kRate = 16000;
constexpr int64_t kFrames = 71;

Matrix<float> golden_matrix(const SafetensorsFile& file, const std::string& name, int64_t rows, int64_t cols) {
  file.expect(name, DType::kF32, {rows, cols});
  Matrix<float> m(rows, cols);
  m.values = file.floats(name);
  return m;
}

// |actual − expected| ≤ rtol·|expected| for every expected value above
// `floor` (quieter entries end up clamped by the top_db floor).
::testing::AssertionResult relative_close_above(const std::vector<float>& actual, const std::vector<float>& expected,
                                                double rtol, double floor) {
  if (actual.size() != expected.size()) return ::testing::AssertionFailure() << "size differs";
  double worst = 0;
  for (size_t i = 0; i < actual.size(); ++i)
    if (expected[i] > floor) worst = std::max(worst, std::abs(double(actual[i]) - expected[i]) / expected[i]);
  if (worst <= rtol) return ::testing::AssertionSuccess() << "worst relative error " << worst;
  return ::testing::AssertionFailure() << "worst relative error " << worst << " > " << rtol;
}

TEST(OnsetDetectionGolden, AnalysisConstantsMatchLibrosa) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile common = open_bc_golden(golden, "common");
  EXPECT_LE(max_abs_error(hann_window(kOnsetFftSize), golden_doubles(common, "fft_window")), 3e-16);
  EXPECT_EQ(count_inexact(fft_frequencies(kRate), golden_doubles(common, "fft_freqs")), 0);
  // numpy's AVX-512 exp puts some edges 1 ulp from ours; no filter weight moves.
  EXPECT_LE(max_rel_error(mel_band_edges(8000.0), golden_doubles(common, "mel_f")), 5e-16);
  EXPECT_LE(max_rel_error(mel_band_edges(11025.0), golden_doubles(common, "mel_f_fmax11025")), 5e-16);
  EXPECT_EQ(count_inexact(mel_filterbank(kRate, 8000.0).values, common.floats("mel_basis")), 0);
  EXPECT_EQ(count_inexact(mel_filterbank(kRate, 11025.0).values, common.floats("mel_basis_fmax11025")), 0);
}

class OnsetClip : public ::testing::TestWithParam<const char*> {
 protected:
  SafetensorsFile clip(const std::string& golden) const {
    return open_bc_golden(golden, std::string("clip_") + GetParam());
  }
};

TEST_P(OnsetClip, StftMatches) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = clip(golden);
  const std::vector<float> audio = file.floats("audio");
  const Matrix<std::complex<float>> spectrum = stft(audio.data(), static_cast<int64_t>(audio.size()), StftPadding::kConstant);
  ASSERT_EQ(spectrum.rows, kOnsetFftSize / 2 + 1);
  ASSERT_EQ(spectrum.cols, kFrames);
  file.expect("stft", DType::kF32, {spectrum.rows, kFrames, 2});
  const std::vector<float> expected = file.floats("stft");
  double peak = 0, worst = 0;
  for (size_t i = 0; i < spectrum.values.size(); ++i) {
    const std::complex<float> e(expected[2 * i], expected[2 * i + 1]);
    peak = std::max(peak, double(std::abs(e)));
    worst = std::max({worst, std::abs(double(spectrum.values[i].real()) - e.real()),
                      std::abs(double(spectrum.values[i].imag()) - e.imag())});
  }
  EXPECT_LE(worst, 1e-6 * std::max(peak, 1e-30)) << "max|X| " << peak;
}

TEST_P(OnsetClip, PowerAndMelPowerMatch) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = clip(golden);
  const int64_t bins = kOnsetFftSize / 2 + 1;
  const std::vector<float> raw = file.floats("stft");
  Matrix<std::complex<float>> spectrum(bins, kFrames);
  for (size_t i = 0; i < spectrum.values.size(); ++i) spectrum.values[i] = {raw[2 * i], raw[2 * i + 1]};
  const Matrix<float> expected_power = golden_matrix(file, "stft_power", bins, kFrames);
  const float power_peak = *std::max_element(expected_power.values.begin(), expected_power.values.end());
  EXPECT_TRUE(relative_close_above(power_spectrogram(spectrum).values, expected_power.values, 1e-6, power_peak * 1e-8));

  const Matrix<float> expected_mel = golden_matrix(file, "mel_power", kOnsetMelBands, kFrames);
  const float mel_peak = *std::max_element(expected_mel.values.begin(), expected_mel.values.end());
  const Matrix<float> mel = mel_spectrogram(expected_power, mel_filterbank(kRate, 8000.0));
  EXPECT_TRUE(relative_close_above(mel.values, expected_mel.values, 1e-6, mel_peak * 1e-8));
}

TEST_P(OnsetClip, DecibelsMatch) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = clip(golden);
  const Matrix<float> db = power_to_db(golden_matrix(file, "mel_power", kOnsetMelBands, kFrames));
  const std::vector<float> expected = file.floats("mel_db");
  // Ours is a correctly rounded log10; numpy's float32 kernel is 1–2 ulp off.
  EXPECT_LE(max_abs_error(db.values, expected), 2e-5);
}

TEST_P(OnsetClip, EnvelopeStagesAreBitExact) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = clip(golden);
  const std::vector<float> envelope = onset_strength(golden_matrix(file, "mel_db", kOnsetMelBands, kFrames));
  EXPECT_EQ(count_inexact(envelope, file.floats("onset_env")), 0);

  const std::vector<float> normalized = normalize_onset_envelope(file.floats("onset_env"));
  EXPECT_EQ(count_inexact(normalized, file.floats("onset_env_norm")), 0);

  const PeakPickParams params = onset_peak_pick_params(kRate);
  const std::vector<float> golden_norm = file.floats("onset_env_norm");
  EXPECT_EQ(count_inexact(peak_threshold(golden_norm, params), file.floats("peak_threshold")), 0);
  EXPECT_EQ(pick_onsets(golden_norm, params), file.int64s("onset_frames"));
}

TEST_P(OnsetClip, EndToEndOnsetsAreExact) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = clip(golden);
  const std::vector<float> audio = file.floats("audio");
  const int64_t n = static_cast<int64_t>(audio.size());
  const OnsetSettings settings = librosa_onset_settings(LibrosaOnsetVersion::kV0_10);
  const std::vector<float> envelope = onset_envelope(audio.data(), n, settings);
  EXPECT_LE(max_abs_error(envelope, file.floats("onset_env")), 5e-6);
  EXPECT_LE(max_abs_error(normalize_onset_envelope(envelope), file.floats("onset_env_norm")), 1e-6);
  EXPECT_EQ(onset_frames(audio.data(), n, settings), file.int64s("onset_frames"));
  EXPECT_EQ(count_inexact(onset_times(audio.data(), n, settings), golden_doubles(file, "onset_times")), 0);
}

TEST_P(OnsetClip, Librosa081OnsetsAreExact) {
  C2G2_GOLDEN_OR_SKIP(golden);
  const SafetensorsFile file = clip(golden);
  const std::vector<float> audio = file.floats("audio");
  const int64_t n = static_cast<int64_t>(audio.size());
  const OnsetSettings v081 = librosa_onset_settings(LibrosaOnsetVersion::kV0_8);
  // One float32 ulp at the envelope's largest values (~72).
  EXPECT_LE(max_abs_error(onset_envelope(audio.data(), n, v081), file.floats("onset_env_v081")), 1e-5);
  EXPECT_EQ(onset_frames(audio.data(), n, v081), file.int64s("onset_frames_v081"));
  EXPECT_EQ(count_inexact(onset_times(audio.data(), n, v081), golden_doubles(file, "onset_times_v081")), 0);

  // Each of the two changed defaults on its own.
  OnsetSettings reflect_only = librosa_onset_settings(LibrosaOnsetVersion::kV0_10);
  reflect_only.padding = StftPadding::kReflect;
  EXPECT_EQ(onset_frames(audio.data(), n, reflect_only), file.int64s("onset_frames_reflect_only"));
  OnsetSettings fmax_only = librosa_onset_settings(LibrosaOnsetVersion::kV0_10);
  fmax_only.mel_fmax = 11025.0;
  EXPECT_EQ(onset_frames(audio.data(), n, fmax_only), file.int64s("onset_frames_fmax11025_only"));
}

INSTANTIATE_TEST_SUITE_P(Librosa0102, OnsetClip,
                         ::testing::Values("clicks", "tone_bursts", "noise_bursts", "am_noise", "chirp", "jfk_a",
                                           "jfk_b", "ljspeech_a", "silence", "edge_start", "quiet_noise"));

}  // namespace
}  // namespace c2g2::audio
