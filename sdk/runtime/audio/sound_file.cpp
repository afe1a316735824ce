#include "audio/sound_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace c2g2 {
namespace {

using Memory = SoundFile::Memory;

sf_count_t memory_length(void* user) { return static_cast<Memory*>(user)->size; }

sf_count_t memory_seek(sf_count_t offset, int whence, void* user) {
  auto* m = static_cast<Memory*>(user);
  const sf_count_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? m->pos : m->size;
  if (offset < -base) return -1;
  m->pos = base + offset;
  return m->pos;
}

sf_count_t memory_read(void* out, sf_count_t count, void* user) {
  auto* m = static_cast<Memory*>(user);
  const sf_count_t n = m->pos >= m->size ? 0 : std::min(count, m->size - m->pos);
  if (n > 0) std::memcpy(out, m->data + m->pos, static_cast<size_t>(n));
  m->pos += n;
  return n;
}

sf_count_t memory_tell(void* user) { return static_cast<Memory*>(user)->pos; }

std::string trim(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t*");
  const size_t end = s.find_last_not_of(" \t\r");
  return begin == std::string::npos ? std::string() : s.substr(begin, end - begin + 1);
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// libsndfile repairs a cut-short file silently and only notes it in its log:
// a chunk larger than the file, an Ogg stream without its end, a FLAC decoder
// error. Returns what went wrong, or "" for an intact file. Only libsndfile's
// own phrases are matched, since the log also quotes metadata.
std::string damage_in_log(const std::string& log, bool length_known) {
  std::istringstream lines(log);
  for (std::string raw; std::getline(lines, raw);) {
    const std::string line = trim(raw);
    char chunk[5] = {};
    long long declared = 0;
    long long present = 0;
    // The audio data chunk of WAV/RF64 ("data"), AIFF ("SSND"), 8SVX ("BODY");
    // W64 only flags its outer "riff" chunk. 0xFFFFFFFF is the size streaming
    // writers leave when they cannot know it.
    if (std::sscanf(line.c_str(), "%4s : %lld (should be %lld)", chunk, &declared, &present) == 3) {
      const std::string name = chunk;
      if ((name == "data" || name == "SSND" || name == "BODY" || name == "riff") && declared > present &&
          declared != 0xFFFFFFFFLL)
        return "truncated: its '" + name + "' chunk declares " + std::to_string(declared) + " bytes but only " +
               std::to_string(present) + " are present";
      continue;
    }
    const std::string lowered = lower(line);
    if (lowered.find("seems to be truncated") != std::string::npos ||
        lowered.find("seems to be a truncated file") != std::string::npos)
      return "truncated (libsndfile: " + line + ")";
    // libsndfile logs a missing end-of-stream flag even for some intact Ogg
    // files; it means truncation only when the stream's length is unknown.
    if (!length_known && lowered.find("file ended unexpectedly") != std::string::npos)
      return "truncated (libsndfile: " + line + ")";
    if (line.rfind("ERROR :", 0) == 0) return "damaged or truncated: the decoder reported " + trim(line.substr(7));
  }
  return {};
}

}  // namespace

SoundFile::SoundFile(const std::string& path) : label_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) fail(ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  std::string problem;
  if (::fstat(fd_, &st) != 0)
    problem = std::string("cannot read: ") + std::strerror(errno);
  else if (S_ISDIR(st.st_mode))
    problem = "is a directory, expected an audio file";
  if (!problem.empty()) {
    ::close(fd_);
    fail(ErrorCode::kIo, path + ": " + problem);
  }
  // We keep ownership of the descriptor so that it is closed exactly once.
  file_ = sf_open_fd(fd_, SFM_READ, &info_, SF_FALSE);
  if (!file_) {
    ::close(fd_);
    open_failed(static_cast<int64_t>(st.st_size));
  }
}

SoundFile::SoundFile(const void* data, size_t size, std::string label) : label_(std::move(label)) {
  if (!data && size > 0)
    fail(ErrorCode::kInvalidArgument, label_ + ": no data pointer for " + std::to_string(size) + " bytes");
  memory_.data = static_cast<const unsigned char*>(data);
  memory_.size = static_cast<sf_count_t>(size);
  io_.get_filelen = memory_length;
  io_.seek = memory_seek;
  io_.read = memory_read;
  io_.tell = memory_tell;
  file_ = sf_open_virtual(&io_, SFM_READ, &info_, &memory_);
  if (!file_) open_failed(static_cast<int64_t>(size));
}

SoundFile::~SoundFile() {
  sf_close(file_);
  if (fd_ >= 0) ::close(fd_);
}

void SoundFile::open_failed(int64_t size_bytes) {
  const int code = sf_error(nullptr);
  const std::string why = sf_strerror(nullptr);
  if (size_bytes == 0) fail(ErrorCode::kParse, label_ + ": is empty (0 bytes), not an audio file");
  if (code == SF_ERR_SYSTEM) fail(ErrorCode::kIo, label_ + ": cannot read: " + why);
  fail(ErrorCode::kParse, label_ + ": not a supported audio file (libsndfile: " + why + ")");
}

int64_t SoundFile::declared_frames() const { return info_.frames == SF_COUNT_MAX ? -1 : info_.frames; }

std::string SoundFile::format_name() const {
  SF_FORMAT_INFO major{};
  major.format = info_.format & SF_FORMAT_TYPEMASK;
  SF_FORMAT_INFO sub{};
  sub.format = info_.format & SF_FORMAT_SUBMASK;
  const bool has_major = sf_command(nullptr, SFC_GET_FORMAT_INFO, &major, sizeof major) == 0;
  const bool has_sub = sf_command(nullptr, SFC_GET_FORMAT_INFO, &sub, sizeof sub) == 0;
  std::string name = has_major ? major.name : "unknown container";
  return has_sub ? name + ", " + sub.name : name;
}

double SoundFile::full_scale() const {
  switch (info_.format & SF_FORMAT_SUBMASK) {
    case SF_FORMAT_PCM_S8:
    case SF_FORMAT_PCM_U8: return 127.0 / 128.0;
    case SF_FORMAT_ULAW: return 32124.0 / 32768.0;
    case SF_FORMAT_ALAW: return 32256.0 / 32768.0;
    default: return 1.0;
  }
}

int64_t SoundFile::read(float* interleaved, int64_t max_frames) {
  const sf_count_t n = sf_readf_float(file_, interleaved, max_frames);
  if (n < max_frames && sf_error(file_) != SF_ERR_NO_ERROR)
    fail(ErrorCode::kParse, label_ + ": damaged or truncated: decoding failed after " +
                                std::to_string(frames_read_ + n) + " frames (libsndfile: " + sf_strerror(file_) + ")");
  frames_read_ += n;
  return n;
}

void SoundFile::check_complete() const {
  const int64_t declared = declared_frames();
  if (declared >= 0 && frames_read_ < declared)
    fail(ErrorCode::kParse, label_ + ": truncated: its header declares " + std::to_string(declared) +
                                " frames but only " + std::to_string(frames_read_) + " could be decoded");
  char log[8192] = {};
  sf_command(file_, SFC_GET_LOG_INFO, log, sizeof log);
  const std::string damage = damage_in_log(log, declared >= 0);
  if (!damage.empty()) fail(ErrorCode::kParse, label_ + ": " + damage);
}

}  // namespace c2g2
