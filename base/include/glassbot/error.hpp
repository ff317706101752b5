// glassbot::Error for bad input met at a boundary, and GLASSBOT_CHECK for our own invariants.
// Header-only and dependency-free so every library can use it (glassbot::base).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace glassbot {

// Thrown where input from outside (a file, a flag, a value) is wrong, or where the platform
// refuses (no GL context). The message names what and where: file, line or key, and value.
class Error : public std::runtime_error {
 public:
  enum class Kind {
    kBadInput,  // the user's input is wrong; the CLI exits with code 2
    kInternal,  // the platform or our own code failed; the CLI exits with code 1
  };

  explicit Error(const std::string& message, Kind kind = Kind::kBadInput)
      : std::runtime_error(message), kind_(kind) {}

  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

namespace internal {
[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line,
                                     const std::string& detail) {
  std::ostringstream out;
  out << "internal check failed: " << condition << " at " << file << ":" << line;
  if (!detail.empty()) out << ": " << detail;
  throw Error(out.str(), Error::Kind::kInternal);
}
}  // namespace internal

}  // namespace glassbot

// Always-on invariant check for our own code (never for user input: throw Error there).
#define GLASSBOT_CHECK(condition)                                               \
  do {                                                                          \
    if (!(condition)) ::glassbot::internal::CheckFailed(#condition, __FILE__, __LINE__, ""); \
  } while (0)

#define GLASSBOT_CHECK_MSG(condition, detail)                                   \
  do {                                                                          \
    if (!(condition)) {                                                         \
      std::ostringstream glassbot_check_detail_;                                \
      glassbot_check_detail_ << detail;                                         \
      ::glassbot::internal::CheckFailed(#condition, __FILE__, __LINE__,         \
                                        glassbot_check_detail_.str());          \
    }                                                                           \
  } while (0)
