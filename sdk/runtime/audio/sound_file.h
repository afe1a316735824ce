// One audio file opened with libsndfile, from a path or from memory, read as
// interleaved float on libsndfile's [-1, 1] scale.
#pragma once

#include <sndfile.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace c2g2 {

class SoundFile {
 public:
  // Errors: kIo when the path cannot be opened, kParse when libsndfile
  // cannot decode what it holds. `label` names an in-memory file in errors.
  explicit SoundFile(const std::string& path);
  SoundFile(const void* data, size_t size, std::string label);
  ~SoundFile();
  SoundFile(const SoundFile&) = delete;
  SoundFile& operator=(const SoundFile&) = delete;

  const std::string& label() const { return label_; }
  int sample_rate() const { return info_.samplerate; }
  int channels() const { return info_.channels; }
  // Frames the file declares, or -1 when it does not know (e.g. an Ogg
  // stream cut before its end).
  int64_t declared_frames() const;
  // libsndfile's names for the container and the encoding.
  std::string format_name() const;
  // The largest positive value the encoding decodes to: 8-bit and companded
  // encodings stop short of 1.
  double full_scale() const;

  // Reads up to `max_frames` frames into `interleaved`; returns 0 at the end.
  int64_t read(float* interleaved, int64_t max_frames);
  // Once read to the end: kParse when the data turned out truncated or damaged.
  void check_complete() const;

  // The in-memory file behind libsndfile's virtual I/O.
  struct Memory {
    const unsigned char* data = nullptr;
    sf_count_t size = 0;
    sf_count_t pos = 0;
  };

 private:
  [[noreturn]] void open_failed(int64_t size_bytes);

  std::string label_;
  int fd_ = -1;
  Memory memory_;
  SF_VIRTUAL_IO io_{};
  SNDFILE* file_ = nullptr;
  SF_INFO info_{};
  int64_t frames_read_ = 0;
};

}  // namespace c2g2
