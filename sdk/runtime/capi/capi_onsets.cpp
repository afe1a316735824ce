// c2g2_detect_onsets: the speech onsets the BC metric aligns gestures with,
// for tools that draw them (the viewer's waveform lane).
#include <string>
#include <vector>

#include "c2g2/c2g2.h"
#include "capi/capi_buffers.h"
#include "capi/capi_guard.h"
#include "audio/onset_detection.h"
#include "audio/waveform.h"

using namespace c2g2;
using namespace c2g2::capi;

extern "C" {

C2G2_API c2g2_status c2g2_detect_onsets(const float* samples, int64_t count, int32_t sample_rate, double* dst,
                                        size_t capacity, size_t* written) {
  return guarded("c2g2_detect_onsets", [&] {
    require(samples, "samples");
    require_range(count, 1, int64_t{1} << 34, "count");
    require_range(sample_rate, 8000, 192000, "sample_rate");
    check_samples(samples, count, sample_rate, "samples");
    const audio::OnsetSettings settings =
        audio::librosa_onset_settings(audio::kBeatConsistencyLibrosa, sample_rate);
    copy_out(audio::onset_times(samples, count, settings), dst, capacity, written, "the onset times");
  });
}

}  // extern "C"
