// The one exception type the SDK throws internally. Its code maps 1:1 onto the
// C ABI's status codes; its message always names the file or input at fault.
#pragma once

#include <stdexcept>
#include <string>

namespace c2g2 {

enum class ErrorCode {
  kInvalidArgument = 1,
  kIo = 2,
  kParse = 3,
  kModelIncompatible = 4,
  kOutOfMemory = 5,
  kCancelled = 6,
  kInternal = 7,
  kNotReady = 8,  // a live stream asked for a pose it has not computed yet
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

[[noreturn]] inline void fail(ErrorCode code, const std::string& message) {
  throw Error(code, message);
}

}  // namespace c2g2
