// librosa's `onset.onset_detect(y=y, sr=sr, units='time')` with every other
// argument at its default, torch- and Python-free: the audio side of the Beat
// Consistency metric. Each stage is a function of its own so that it can be
// checked against the golden tensor of ../golden/bc (README §2, §6):
//
//   stft → power_spectrogram → mel_spectrogram (mel_filterbank)
//        → power_to_db → onset_strength → normalize_onset_envelope
//        → peak_threshold → pick_onsets → frames_to_time
//
// Precision follows librosa on float32 input: the windowed frames and the FFT
// are float64, rounded to complex64; everything after is float32, with the
// summation orders that make the later stages bit-exact (README §2, §7).
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

namespace c2g2::audio {

constexpr int kOnsetFftSize = 2048;  // n_fft
constexpr int kOnsetHop = 512;       // hop_length
constexpr int kOnsetMelBands = 128;  // n_mels

// The onset path changed defaults between librosa releases (README §4).
enum class LibrosaOnsetVersion {
  kV0_10,  // 0.9.0 – 0.11.0 (golden reference 0.10.2.post1): zero padding, fmax = sr/2
  kV0_8,   // 0.7.x – 0.8.1: reflect padding, mel fmax hard-coded to 11025 Hz
};
// The release whose onsets the Beat Consistency metric and c2g2_detect_onsets use.
constexpr LibrosaOnsetVersion kBeatConsistencyLibrosa = LibrosaOnsetVersion::kV0_10;

enum class StftPadding {
  kConstant,  // zeros (librosa ≥ 0.9)
  kReflect,   // numpy 'reflect', the edge sample not repeated (librosa ≤ 0.8)
};

// What onset detection depends on besides the fixed n_fft, hop and n_mels.
struct OnsetSettings {
  int sample_rate = 16000;
  StftPadding padding = StftPadding::kConstant;
  double mel_fmax = 8000.0;  // onset_strength's fmax
};
// The defaults of `version` at `sample_rate` (BC always uses 16 kHz).
OnsetSettings librosa_onset_settings(LibrosaOnsetVersion version, int sample_rate = 16000);

// Row-major rows × cols, in librosa's (bins or bands) × frames layout.
template <typename T>
struct Matrix {
  int64_t rows = 0;
  int64_t cols = 0;
  std::vector<T> values;

  Matrix() = default;
  Matrix(int64_t r, int64_t c) : rows(r), cols(c), values(static_cast<size_t>(r * c)) {}
  T& operator()(int64_t r, int64_t c) { return values[static_cast<size_t>(r * cols + c)]; }
  const T& operator()(int64_t r, int64_t c) const { return values[static_cast<size_t>(r * cols + c)]; }
};

// Periodic Hann window, 0.5 − 0.5·cos(2πn/N).
std::vector<double> hann_window(int length);

// Centred STFT: (n_fft/2 + 1) × (1 + samples/hop) complex64 values. Frame t
// covers samples [t·hop − n_fft/2, t·hop + n_fft/2) of the padded signal.
// Throws kInvalidArgument for empty input.
Matrix<std::complex<float>> stft(const float* samples, int64_t count, StftPadding padding);

// |X|² in float32.
Matrix<float> power_spectrogram(const Matrix<std::complex<float>>& spectrum);

// Centre frequencies of the rfft bins, k·sr/n_fft.
std::vector<double> fft_frequencies(int sample_rate);
// The n_mels + 2 band edges in Hz, equally spaced on the Slaney mel scale
// from 0 to fmax.
std::vector<double> mel_band_edges(double fmax);
// Slaney-normalised triangular filters, n_mels × (n_fft/2 + 1), rounded to
// float32 exactly where librosa rounds. Bands above Nyquist (fmax > sr/2) are
// left empty, as librosa ≤ 0.8 has them.
Matrix<float> mel_filterbank(int sample_rate, double fmax);

// filterbank · power, accumulated in float64 over each filter's support and
// rounded once.
Matrix<float> mel_spectrogram(const Matrix<float>& power, const Matrix<float>& filterbank);

// 10·log10(max(1e-10, S)) (ref = 1), floored at 80 dB below the maximum of
// the whole matrix.
Matrix<float> power_to_db(const Matrix<float>& mel_power);

// Mean over bands of the positive first difference along time (lag 1), shifted
// right by 1 + n_fft/(2·hop) frames and cut to the spectrogram's frame count.
std::vector<float> onset_strength(const Matrix<float>& db);

// (env − min) / (max(env − min) + FLT_MIN).
std::vector<float> normalize_onset_envelope(const std::vector<float>& envelope);

// peak_pick's window sizes (in frames) and delta as onset_detect derives them
// from the sample rate: ceil(0.03·sr // hop) and so on. The defaults are the
// 16 kHz values (librosa's own default rate, 22 050 Hz, would give 1, 1, 4, 5, 1).
struct PeakPickParams {
  int pre_max = 0;
  int post_max = 1;
  int pre_avg = 3;
  int post_avg = 4;
  int wait = 0;
  float delta = 0.07f;
};
PeakPickParams onset_peak_pick_params(int sample_rate);

// mean(x[n − pre_avg, n + post_avg)) + delta per frame, the window cut at the
// ends, with numba's rounding (float32 sum, float64 division by the count).
std::vector<float> peak_threshold(const std::vector<float>& normalized, const PeakPickParams& params);

// Frames n that are the maximum of x[n − pre_max, n + post_max) and reach the
// threshold; after a pick the next `wait` frames are passed over. Empty when
// the envelope has no nonzero value or a non-finite one.
std::vector<int64_t> pick_onsets(const std::vector<float>& normalized, const PeakPickParams& params);

// frame·hop / sr seconds.
std::vector<double> frames_to_time(const std::vector<int64_t>& frames, int sample_rate);

// The whole pipeline.
std::vector<float> onset_envelope(const float* samples, int64_t count, const OnsetSettings& settings);
std::vector<int64_t> onset_frames(const float* samples, int64_t count, const OnsetSettings& settings);
std::vector<double> onset_times(const float* samples, int64_t count, const OnsetSettings& settings);

}  // namespace c2g2::audio
