// The ABI boundary: every call from the host into a plugin goes through
// `guarded`, which catches everything and turns it into a status and a message.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string_view>
#include <type_traits>

#include "core/common/error.hpp"
#include "mimic/abi.h"

namespace mimic::sdk {

/// Writes "<prefix>: <message>" into err (truncated, always NUL-terminated).
/// Does not allocate, so it may be used on the real-time path.
inline void set_error(mimic_error* err, std::string_view prefix,
                      std::string_view message) noexcept {
  if (!err) return;
  std::snprintf(err->message, sizeof(err->message), "%.*s: %.*s", static_cast<int>(prefix.size()),
                prefix.data(), static_cast<int>(message.size()), message.data());
}

/// Real-time helper: fill err and return `code`.
inline mimic_status fail(mimic_error* err, mimic_status code, std::string_view prefix,
                         std::string_view message) noexcept {
  set_error(err, prefix, message);
  return code;
}

inline mimic_status status_of(ErrorKind kind) noexcept { return static_cast<mimic_status>(kind); }

/// Runs f(); any exception becomes a status plus "<plugin>: <operation>: <what>".
/// f may return void (success) or a mimic_status.
template <class F>
mimic_status guarded(mimic_error* err, const char* plugin, const char* operation, F&& f) noexcept {
  char prefix[128];
  try {
    if constexpr (std::is_same_v<decltype(f()), void>) {
      f();
      return MIMIC_OK;
    } else {
      return f();
    }
  } catch (const Error& e) {
    std::snprintf(prefix, sizeof prefix, "%s: %s", plugin, operation);
    set_error(err, prefix, e.what());
    return status_of(e.kind());
  } catch (const std::bad_alloc&) {
    std::snprintf(prefix, sizeof prefix, "%s: %s", plugin, operation);
    set_error(err, prefix, "out of memory");
    return MIMIC_E_INTERNAL;
  } catch (const std::exception& e) {
    std::snprintf(prefix, sizeof prefix, "%s: %s", plugin, operation);
    set_error(err, prefix, e.what());
    return MIMIC_E_INTERNAL;
  } catch (...) {
    std::snprintf(prefix, sizeof prefix, "%s: %s", plugin, operation);
    set_error(err, prefix, "unknown exception");
    return MIMIC_E_INTERNAL;
  }
}

/// Copies `src` into a caller-owned struct that starts with `uint32_t struct_size`, writing
/// no more than the caller's struct_size bytes (a caller built against an older minor has a
/// shorter struct) and keeping the caller's size.
template <class S>
void copy_sized(S* dst, const S& src) noexcept {
  const uint32_t size = dst->struct_size;
  std::memcpy(static_cast<void*>(dst), &src, std::min<std::size_t>(size, sizeof(S)));
  dst->struct_size = size;
}

/// What every kind's Export template shares: the plugin's params_toml (set once by make(),
/// read by create to fill absent keys) and the checked cast from the ABI's void* instance.
template <class T>
struct ExportCommon {
  static inline const char* params = "";
  static T* self(void* p) {
    if (!p) throw Error("null instance");
    return static_cast<T*>(p);
  }
};

/// Writes all of `bytes` to a host-provided writer; throws Error(io) on failure.
inline void write_all(const mimic_writer* out, std::string_view bytes) {
  if (!out || !out->write) throw Error("no writer given", ErrorKind::argument);
  if (out->write(out->context, bytes.data(), bytes.size()) != 0)
    throw Error("the host's writer failed", ErrorKind::io);
}

}  // namespace mimic::sdk

#define MIMIC_SDK_EXPORT extern "C" __attribute__((visibility("default")))

/// The one entry symbol of a C++ plugin: its api table (built by Export<Class, id>::make) and
/// descriptor, both static. Used by MIMIC_EXPORT_ENCODER, _CONTROLLER and _ROBOT.
#define MIMIC_SDK_DEFINE_ENTRY(Export, Class, ApiType, kind, id, version, summary, params_toml) \
  namespace {                                                                                   \
  constexpr char kMimicPluginId[] = id;                                                         \
  }                                                                                             \
  MIMIC_SDK_EXPORT const mimic_plugin* mimic_plugin_entry(void) {                               \
    static const ApiType api = Export<Class, kMimicPluginId>::make(params_toml);                \
    static const mimic_plugin plugin = {                                                        \
        MIMIC_ABI_MAJOR, MIMIC_ABI_MINOR, sizeof(mimic_plugin), kind, kMimicPluginId,           \
        version,         summary,         params_toml,          &api};                          \
    return &plugin;                                                                             \
  }
