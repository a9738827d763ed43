#include "core/sdk/host.hpp"

#include "core/common/error.hpp"

namespace mimic::sdk {

void Host::log(int32_t level, std::string_view message) const {
  if (!host_ || !host_->log) return;
  const std::string line(message);  // NUL-terminated copy
  host_->log(host_, level, line.c_str());
}

void Host::progress(const char* stage, int64_t done, int64_t total, double value) const {
  if (!host_) return;
  if (host_->progress) {
    if (host_->progress(host_, stage ? stage : "", done, total, value) != 0)
      throw Error(std::string("cancelled by the host during ") + (stage ? stage : "work"),
                  ErrorKind::cancelled);
  } else if (cancelled()) {
    throw Error("cancelled by the host", ErrorKind::cancelled);
  }
}

std::string Host::plugin_path() const {
  return host_ && host_->plugin_path ? std::string(host_->plugin_path) : std::string();
}

}  // namespace mimic::sdk
