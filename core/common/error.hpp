// The one exception type of mimic's C++ side. Thrown off the real-time path,
// caught at every ABI boundary and turned into a status plus a message.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace mimic {

/// What kind of failure, mirroring the ABI's MIMIC_E_* codes.
enum class ErrorKind {
  argument = 1,
  state = 2,
  numeric = 3,
  io = 4,
  unsupported = 5,
  internal = 6,
  cancelled = 7  ///< the user asked for a stop (Ctrl-C): not a failure of the input
};

/// An error with a kind and a message that names what failed and what was expected,
/// e.g. "GShape.mat: demo 3: row 12: position is NaN".
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, ErrorKind kind = ErrorKind::argument)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }

 private:
  ErrorKind kind_;
};

/// "rows x cols", for the messages of a wrong shape.
inline std::string shape(std::int64_t rows, std::int64_t cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

}  // namespace mimic
