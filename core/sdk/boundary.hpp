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
#include "core/sdk/config.hpp"
#include "core/sdk/host.hpp"
#include "mimic/plugin.h"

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

/// What every C++ plugin class derives from (through Encoder, Controller or Robot): the host
/// table of its instance, attached by the SDK right after construction.
class PluginBase {
 public:
  virtual ~PluginBase() = default;
  const Host& host() const { return host_; }
  void attach_host(const mimic_host* host) { host_ = Host(host); }

 private:
  Host host_;
};

/// One plugin of a library: its descriptor and how to create an instance of it.
struct Registration {
  mimic_plugin descriptor;
  mimic_status (*create)(const mimic_host* host, const char* config, void** self, mimic_error* err);
};

/// The library's factory over the registrations of MIMIC_EXPORT_PLUGINS (static storage,
/// one per .so: the SDK is linked into each plugin with hidden visibility).
const mimic_library* library_table(const Registration* items, uint32_t count) noexcept;

/// Optional static members of a plugin class: `static constexpr mimic_capabilities
/// kProvides` (an encoder's outputs) and `kNeeds` (a controller's inputs).
template <class T>
constexpr mimic_capabilities declared_provides() {
  if constexpr (requires { T::kProvides; })
    return T::kProvides;
  else
    return 0;
}
template <class T>
constexpr mimic_capabilities declared_needs() {
  if constexpr (requires { T::kNeeds; })
    return T::kNeeds;
  else
    return 0;
}

/// What every kind's Export template shares: the plugin's id and params_toml (set once by
/// registration(), read by create to fill absent keys and prefix messages), the checked cast
/// from the ABI's void* instance, and create itself.
template <class T>
struct ExportCommon {
  static inline const char* id = "plugin";
  static inline const char* params = "";
  /// What the descriptor declares (the class's kProvides and the extensions it derives from),
  /// which every instance provides unless its configuration narrows it.
  static inline mimic_capabilities provides = 0;
  static T* self(void* p) {
    if (!p) throw Error("null instance");
    return static_cast<T*>(p);
  }
  /// `section` ("encoder", ...) prefixes configuration messages.
  static mimic_status create(const char* section, const mimic_host* host, const char* config,
                             void** out, mimic_error* err) noexcept {
    return guarded(err, id, "create", [&] {
      if (!out) throw Error("no output pointer");
      if (host && host->struct_size < sizeof(mimic_host))
        throw Error("the host's table is smaller than ABI 2.0's mimic_host");
      T* instance = new T(Config(config ? config : "", section, params));
      instance->attach_host(host);
      *out = instance;
    });
  }
  /// The instance's capabilities: the declared ones, narrowed by an optional
  /// `void capabilities(mimic_capability_set&) const` of T once its configuration is known.
  static mimic_status capabilities(void* p, mimic_capability_set* out, mimic_error* err) noexcept {
    return guarded(err, id, "capabilities", [&] {
      if (!out || out->struct_size < sizeof(uint32_t)) throw Error("null or unsized argument");
      mimic_capability_set c{};
      c.struct_size = sizeof c;
      c.provides = provides;
      c.needs = declared_needs<T>();
      if constexpr (requires(const T& t) { t.capabilities(c); }) self(p)->capabilities(c);
      copy_sized(out, c);
    });
  }
  static mimic_plugin descriptor(mimic_kind kind, const char* plugin_id, const char* version,
                                 const char* summary, const char* params_toml,
                                 mimic_capabilities provides_mask, mimic_capabilities needs,
                                 const void* api) {
    id = plugin_id;
    params = params_toml ? params_toml : "";
    provides = provides_mask;
    mimic_plugin d{};
    d.struct_size = sizeof d;
    d.kind = kind;
    d.id = plugin_id;
    d.version = version;
    d.summary = summary;
    d.params_toml = params;
    d.provides = provides;
    d.needs = needs;
    d.api = api;
    return d;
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

/// The one entry symbol of a C++ plugin library holding one or several plugins:
///   MIMIC_EXPORT_PLUGINS(MIMIC_ENCODER(Hmm, "hmm", "1.2.0", "summary", kParams),
///                        MIMIC_CONTROLLER(Pd, "pd", "1.0.0", "summary", kPdParams))
/// MIMIC_EXPORT_ENCODER / _CONTROLLER / _ROBOT export a library of one plugin.
#define MIMIC_EXPORT_PLUGINS(...)                                              \
  MIMIC_SDK_EXPORT const mimic_library* mimic_plugin_entry(void) {             \
    static const ::mimic::sdk::Registration items[] = {__VA_ARGS__};           \
    return ::mimic::sdk::library_table(items, sizeof items / sizeof items[0]); \
  }
