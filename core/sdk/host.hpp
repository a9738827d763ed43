// The host table (interfaces/mimic/host.h) as a plugin's C++ code sees it: log into the
// host's log, report progress (a stop the host asks for becomes a mimic::Error of kind
// `cancelled`, which the boundary turns into MIMIC_E_CANCELLED), and the plugin's own path.
// Every call is a no-op where the host gave no table (as in a plugin's own unit tests).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "mimic/host.h"

namespace mimic::sdk {

class Host {
 public:
  explicit Host(const mimic_host* host = nullptr) : host_(host) {}

  /// Writes one line into the host's log at `level` (MIMIC_LOG_*). Not real-time.
  void log(int32_t level, std::string_view message) const;
  void info(std::string_view message) const { log(MIMIC_LOG_INFO, message); }
  void warn(std::string_view message) const { log(MIMIC_LOG_WARNING, message); }

  /// Reports progress of `stage`; throws mimic::Error(cancelled) when the host asks for a
  /// stop, so that long work unwinds to the boundary without leaving a half model behind.
  void progress(const char* stage, int64_t done, int64_t total, double value) const;

  /// True once the host asked for a stop. Real-time safe.
  bool cancelled() const noexcept { return host_ && host_->cancelled && host_->cancelled(host_); }

  /// The library file this plugin was loaded from ("" without a host).
  std::string plugin_path() const;

 private:
  // Every field of the 2.0 table is present (the SDK's create refuses a shorter table); a
  // function the host does not offer is NULL.
  const mimic_host* host_;
};

}  // namespace mimic::sdk
