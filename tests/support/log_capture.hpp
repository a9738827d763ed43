// Captures what plugins write into the host's log (mimic_host.log -> spdlog) while alive.
#pragma once

#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <string>
#include <vector>

namespace mimic::test {

class LogCapture {
 public:
  LogCapture()
      : sink_(std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(512)),
        previous_(spdlog::default_logger()) {
    sink_->set_pattern("%l: %v");
    auto logger = std::make_shared<spdlog::logger>("capture", sink_);
    logger->set_level(spdlog::level::trace);
    spdlog::set_default_logger(logger);
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  /// "info: hmm: num_states = ..." lines, oldest first.
  std::vector<std::string> lines() const {
    std::vector<std::string> out = sink_->last_formatted();
    for (auto& l : out)
      while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) l.pop_back();
    return out;
  }
  /// The last line that contains `needle`, or "".
  std::string last_with(const std::string& needle) const {
    std::string found;
    for (const auto& l : lines())
      if (l.find(needle) != std::string::npos) found = l;
    return found;
  }

 private:
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_;
  std::shared_ptr<spdlog::logger> previous_;
};

}  // namespace mimic::test
