#include "audio/onset_detection.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "core/error.h"
#include "audio/real_fft.h"

namespace c2g2::audio {
namespace {

// Slaney mel scale constants (librosa hz_to_mel / mel_to_hz, htk=False).
constexpr double kMelLinearHzPerMel = 200.0 / 3;
constexpr double kMelLogMinHz = 1000.0;
constexpr double kMelLogMin = kMelLogMinHz / kMelLinearHzPerMel;  // 14.999999999999998, not 15
// np.log(6.4) / 27 as librosa evaluated it for the golden reference (numpy's
// AVX-512 log is 1 ulp below the correctly rounded one here); it fixes the
// top band edge mel(8000) = 45.24564047192497.
constexpr double kMelLogStep = 0.06875177742094911;

double hz_to_mel(double hz) {
  if (hz >= kMelLogMinHz) return kMelLogMin + std::log(hz / kMelLogMinHz) / kMelLogStep;
  return hz / kMelLinearHzPerMel;
}

double mel_to_hz(double mel) {
  if (mel >= kMelLogMin) return kMelLogMinHz * std::exp(kMelLogStep * (mel - kMelLogMin));
  return kMelLinearHzPerMel * mel;
}

// Python's a // b for a ≥ 0, b > 0: onset_detect's window expressions are
// float floor divisions, whose rounding differs from floor(a / b) near integers.
double python_floordiv(double a, double b) {
  const double mod = std::fmod(a, b);
  const double div = (a - mod) / b;
  double result = std::floor(div);
  if (div - result > 0.5) result += 1.0;
  return result;
}

// Index into the padded signal → index into the original one, or −1 for a
// zero sample. numpy's 'reflect' mirrors about the edge samples, and repeats
// the mirroring when the padding is longer than the signal.
int64_t source_index(int64_t i, int64_t count, StftPadding padding) {
  if (i >= 0 && i < count) return i;
  if (padding == StftPadding::kConstant) return -1;
  if (count == 1) return 0;
  const int64_t period = 2 * (count - 1);
  int64_t m = i % period;
  if (m < 0) m += period;
  return m < count ? m : period - m;
}

// peak_pick's own argument checks; post_max ≥ 1 keeps frame n in its window.
void check_peak_pick_params(const PeakPickParams& p) {
  if (p.pre_max < 0 || p.post_max < 1 || p.pre_avg < 0 || p.post_avg < 1 || p.wait < 0)
    fail(ErrorCode::kInvalidArgument, "peak picking: need pre_max, pre_avg, wait >= 0 and post_max, post_avg >= 1");
}

}  // namespace

OnsetSettings librosa_onset_settings(LibrosaOnsetVersion version, int sample_rate) {
  if (sample_rate <= 0) fail(ErrorCode::kInvalidArgument, "onset detection: sample rate must be positive");
  OnsetSettings settings;
  settings.sample_rate = sample_rate;
  switch (version) {
    case LibrosaOnsetVersion::kV0_10:
      settings.padding = StftPadding::kConstant;
      settings.mel_fmax = 0.5 * sample_rate;
      return settings;
    case LibrosaOnsetVersion::kV0_8:
      settings.padding = StftPadding::kReflect;
      settings.mel_fmax = 11025.0;
      return settings;
  }
  fail(ErrorCode::kInvalidArgument, "onset detection: unknown librosa version");
}

std::vector<double> hann_window(int length) {
  const double pi = std::acos(-1.0);
  std::vector<double> window(static_cast<size_t>(length));
  for (int n = 0; n < length; ++n) window[static_cast<size_t>(n)] = 0.5 - 0.5 * std::cos(2.0 * pi * n / length);
  return window;
}

Matrix<std::complex<float>> stft(const float* samples, int64_t count, StftPadding padding) {
  if (count <= 0 || samples == nullptr) fail(ErrorCode::kInvalidArgument, "onset detection: the audio clip is empty");
  const RealFft fft(kOnsetFftSize);
  const std::vector<double> window = hann_window(kOnsetFftSize);
  const int64_t frames = 1 + count / kOnsetHop;
  Matrix<std::complex<float>> spectrum(fft.bins(), frames);
  std::vector<double> frame(kOnsetFftSize);
  std::vector<std::complex<double>> bins(static_cast<size_t>(fft.bins()));
  for (int64_t t = 0; t < frames; ++t) {
    const int64_t first = t * kOnsetHop - kOnsetFftSize / 2;
    for (int n = 0; n < kOnsetFftSize; ++n) {
      const int64_t source = source_index(first + n, count, padding);
      // float64 window × float32 sample, as numpy promotes it.
      frame[static_cast<size_t>(n)] = source < 0 ? 0.0 : window[static_cast<size_t>(n)] * samples[source];
    }
    fft.forward(frame.data(), bins.data());
    for (int k = 0; k < fft.bins(); ++k) {
      const std::complex<double> x = bins[static_cast<size_t>(k)];
      spectrum(k, t) = {static_cast<float>(x.real()), static_cast<float>(x.imag())};
    }
  }
  return spectrum;
}

Matrix<float> power_spectrogram(const Matrix<std::complex<float>>& spectrum) {
  Matrix<float> power(spectrum.rows, spectrum.cols);
  for (size_t i = 0; i < power.values.size(); ++i) {
    const float magnitude = std::hypot(spectrum.values[i].real(), spectrum.values[i].imag());
    power.values[i] = magnitude * magnitude;
  }
  return power;
}

std::vector<double> fft_frequencies(int sample_rate) {
  const double bin_hz = 1.0 / (kOnsetFftSize * (1.0 / sample_rate));
  std::vector<double> hz(kOnsetFftSize / 2 + 1);
  for (size_t k = 0; k < hz.size(); ++k) hz[k] = static_cast<double>(k) * bin_hz;
  return hz;
}

std::vector<double> mel_band_edges(double fmax) {
  // np.linspace(mel(0), mel(fmax), n_mels + 2), whose last point is exact.
  const int points = kOnsetMelBands + 2;
  const double mel_max = hz_to_mel(fmax);
  const double step = mel_max / (points - 1);
  std::vector<double> hz(static_cast<size_t>(points));
  for (int i = 0; i < points; ++i) hz[static_cast<size_t>(i)] = mel_to_hz(i == points - 1 ? mel_max : i * step);
  return hz;
}

Matrix<float> mel_filterbank(int sample_rate, double fmax) {
  if (sample_rate <= 0 || !(fmax > 0))
    fail(ErrorCode::kInvalidArgument, "mel_filterbank: sample rate and fmax must be positive");
  const std::vector<double> bin_hz = fft_frequencies(sample_rate);
  const std::vector<double> edge = mel_band_edges(fmax);
  Matrix<float> weights(kOnsetMelBands, static_cast<int64_t>(bin_hz.size()));
  for (int b = 0; b < kOnsetMelBands; ++b) {
    const double lo = edge[static_cast<size_t>(b)], mid = edge[static_cast<size_t>(b) + 1],
                 hi = edge[static_cast<size_t>(b) + 2];
    const double slaney_norm = 2.0 / (hi - lo);
    for (size_t k = 0; k < bin_hz.size(); ++k) {
      const double rising = (bin_hz[k] - lo) / (mid - lo);
      const double falling = (hi - bin_hz[k]) / (hi - mid);
      // librosa stores the triangle in its float32 matrix, then scales it in
      // place: two roundings, both reproduced.
      const float triangle = static_cast<float>(std::max(0.0, std::min(rising, falling)));
      weights(b, static_cast<int64_t>(k)) = static_cast<float>(triangle * slaney_norm);
    }
  }
  return weights;
}

Matrix<float> mel_spectrogram(const Matrix<float>& power, const Matrix<float>& filterbank) {
  if (filterbank.cols != power.rows)
    fail(ErrorCode::kInvalidArgument, "mel_spectrogram: filterbank has " + std::to_string(filterbank.cols) +
                                          " bins, the spectrogram " + std::to_string(power.rows));
  Matrix<float> mel(filterbank.rows, power.cols);
  std::vector<double> sum(static_cast<size_t>(power.cols));
  for (int64_t b = 0; b < filterbank.rows; ++b) {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (int64_t k = 0; k < filterbank.cols; ++k) {
      const double w = filterbank(b, k);
      if (w == 0.0) continue;  // each triangle spans a few bins only
      for (int64_t t = 0; t < power.cols; ++t) sum[static_cast<size_t>(t)] += w * power(k, t);
    }
    for (int64_t t = 0; t < power.cols; ++t) mel(b, t) = static_cast<float>(sum[static_cast<size_t>(t)]);
  }
  return mel;
}

Matrix<float> power_to_db(const Matrix<float>& mel_power) {
  constexpr float kAmin = 1e-10f;
  constexpr double kTopDb = 80.0;
  Matrix<float> db(mel_power.rows, mel_power.cols);
  float max_db = -FLT_MAX;
  for (size_t i = 0; i < db.values.size(); ++i) {
    // A correctly rounded float32 log10 (via float64), so results do not
    // depend on the libm's log10f.
    const float log10_power = static_cast<float>(std::log10(static_cast<double>(std::max(kAmin, mel_power.values[i]))));
    db.values[i] = 10.0f * log10_power;
    max_db = std::max(max_db, db.values[i]);
  }
  const float floor_db = static_cast<float>(max_db - kTopDb);
  for (float& v : db.values) v = std::max(v, floor_db);
  return db;
}

std::vector<float> onset_strength(const Matrix<float>& db) {
  constexpr int64_t kShift = 1 + kOnsetFftSize / (2 * kOnsetHop);  // lag + centring offset
  const int64_t frames = db.cols;
  std::vector<float> envelope(static_cast<size_t>(frames), 0.0f);
  for (int64_t t = kShift; t < frames; ++t) {
    const int64_t j = t - kShift;  // difference between frames j + 1 and j
    // Bands summed 0 → n−1 in float32, the order numpy's mean uses here.
    float sum = 0.0f;
    for (int64_t b = 0; b < db.rows; ++b) sum += std::max(0.0f, db(b, j + 1) - db(b, j));
    envelope[static_cast<size_t>(t)] = sum / static_cast<float>(db.rows);
  }
  return envelope;
}

std::vector<float> normalize_onset_envelope(const std::vector<float>& envelope) {
  if (envelope.empty()) return {};
  const float lowest = *std::min_element(envelope.begin(), envelope.end());
  std::vector<float> x(envelope.size());
  for (size_t i = 0; i < x.size(); ++i) x[i] = envelope[i] - lowest;
  const float scale = *std::max_element(x.begin(), x.end()) + FLT_MIN;
  for (float& v : x) v /= scale;
  return x;
}

PeakPickParams onset_peak_pick_params(int sample_rate) {
  const auto frames = [sample_rate](double seconds) {
    return static_cast<int>(std::ceil(python_floordiv(seconds * sample_rate, kOnsetHop)));
  };
  PeakPickParams params;
  params.pre_max = frames(0.03);
  params.post_max = frames(0.00) + 1;
  params.pre_avg = frames(0.10);
  params.post_avg = frames(0.10) + 1;
  params.wait = frames(0.03);
  params.delta = 0.07f;
  return params;
}

std::vector<float> peak_threshold(const std::vector<float>& normalized, const PeakPickParams& params) {
  check_peak_pick_params(params);
  const int64_t n = static_cast<int64_t>(normalized.size());
  std::vector<float> threshold(normalized.size());
  for (int64_t i = 0; i < n; ++i) {
    const int64_t lo = std::max<int64_t>(0, i - params.pre_avg), hi = std::min<int64_t>(n, i + params.post_avg);
    float sum = 0.0f;
    for (int64_t j = lo; j < hi; ++j) sum += normalized[static_cast<size_t>(j)];
    const float mean = static_cast<float>(static_cast<double>(sum) / static_cast<double>(hi - lo));
    threshold[static_cast<size_t>(i)] = mean + params.delta;
  }
  return threshold;
}

std::vector<int64_t> pick_onsets(const std::vector<float>& normalized, const PeakPickParams& params) {
  check_peak_pick_params(params);
  bool any_nonzero = false;
  for (float v : normalized) {
    if (!std::isfinite(v)) return {};
    any_nonzero = any_nonzero || v != 0.0f;
  }
  if (!any_nonzero) return {};
  const std::vector<float> threshold = peak_threshold(normalized, params);
  const int64_t n = static_cast<int64_t>(normalized.size());
  std::vector<int64_t> onsets;
  for (int64_t i = 0; i < n;) {
    const int64_t lo = std::max<int64_t>(0, i - params.pre_max), hi = std::min<int64_t>(n, i + params.post_max);
    const float x = normalized[static_cast<size_t>(i)];
    const float local_max = *std::max_element(normalized.begin() + lo, normalized.begin() + hi);
    if (x == local_max && x >= threshold[static_cast<size_t>(i)]) {
      onsets.push_back(i);
      i += params.wait + 1;
    } else {
      ++i;
    }
  }
  return onsets;
}

std::vector<double> frames_to_time(const std::vector<int64_t>& frames, int sample_rate) {
  std::vector<double> seconds(frames.size());
  for (size_t i = 0; i < frames.size(); ++i)
    seconds[i] = static_cast<double>(frames[i] * kOnsetHop) / static_cast<double>(sample_rate);
  return seconds;
}

std::vector<float> onset_envelope(const float* samples, int64_t count, const OnsetSettings& settings) {
  const Matrix<float> power = power_spectrogram(stft(samples, count, settings.padding));
  const Matrix<float> mel = mel_spectrogram(power, mel_filterbank(settings.sample_rate, settings.mel_fmax));
  return onset_strength(power_to_db(mel));
}

std::vector<int64_t> onset_frames(const float* samples, int64_t count, const OnsetSettings& settings) {
  const std::vector<float> normalized = normalize_onset_envelope(onset_envelope(samples, count, settings));
  return pick_onsets(normalized, onset_peak_pick_params(settings.sample_rate));
}

std::vector<double> onset_times(const float* samples, int64_t count, const OnsetSettings& settings) {
  return frames_to_time(onset_frames(samples, count, settings), settings.sample_rate);
}

}  // namespace c2g2::audio
