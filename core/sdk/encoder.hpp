// Writing an encoder plugin in C++: derive from mimic::sdk::Encoder, give the class a
// constructor taking `const mimic::sdk::Config&` and a `static constexpr mimic_capabilities
// kProvides` (the MIMIC_CAP_* bits of the targets its step fills), and export it with
//   MIMIC_EXPORT_ENCODER(MyEncoder, "my_id", "1.0.0", "one-line summary", kParamsToml)
// The SDK builds the C tables of interfaces/mimic/encoder.h, catches every exception at the
// boundary, and offers an extension for each of its interfaces the class also derives from
// (StateSpace, Score: core/sdk/encoder_extensions.hpp).
#pragma once

#include <string>
#include <string_view>

#include "core/sdk/boundary.hpp"
#include "core/sdk/config.hpp"
#include "core/sdk/encoder_extensions.hpp"
#include "core/signal/demonstration.hpp"
#include "mimic/encoder.h"

namespace mimic::sdk {

/// Base class of C++ encoders. Off-RT methods may throw mimic::Error; step is real-time and
/// reports failure through its status and `err`.
class Encoder : public PluginBase {
 public:
  /// Learn from demonstrations (copied from the ABI view into Eigen form). Long work reports
  /// through host.progress, which throws when the host asks for a stop.
  virtual void fit(const DemoSet& demos, const Host& host) = 0;
  /// Prepare a reproduction; size every buffer step needs.
  virtual void reset(const mimic_state& start, double dt) = 0;
  /// Real-time: no allocation, no lock, no I/O.
  virtual mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                            mimic_error* err) noexcept = 0;
  virtual std::string save() const = 0;
  virtual void load(std::string_view bytes) = 0;
  /// JSON for plots and people; see mimic_encoder_api.inspect.
  virtual std::string inspect() const = 0;
  virtual mimic_encoder_info info() const = 0;
};

/// Copies an ABI demonstration set into Eigen matrices.
DemoSet to_demo_set(const mimic_demo_set& view);

template <class T>
struct EncoderExport : ExportCommon<T> {
  using Common = ExportCommon<T>;
  using Common::self;

  static const mimic_encoder_api* api() {
    static const mimic_encoder_api table = [] {
      mimic_encoder_api a{};
      a.struct_size = sizeof(mimic_encoder_api);
      a.destroy = [](void* p) { delete static_cast<T*>(p); };
      a.get_extension = [](void*, const char* id) { return encoder_extension<T>(id); };
      a.capabilities = &Common::capabilities;
      a.fit = [](void* p, const mimic_demo_set* demos, mimic_error* err) {
        return guarded(err, Common::id, "fit", [&] {
          if (!p || !demos) throw Error("null argument");
          self(p)->fit(to_demo_set(*demos), self(p)->host());
        });
      };
      a.reset = [](void* p, const mimic_state* start, double dt, mimic_error* err) {
        return guarded(err, Common::id, "reset", [&] {
          if (!p || !start || !start->position) throw Error("null argument");
          if (!(dt > 0)) throw Error("dt must be > 0");
          self(p)->reset(*start, dt);
        });
      };
      a.step = [](void* p, const mimic_state* now, double dt, mimic_target* out, mimic_error* err) {
        return guarded(err, Common::id, "step", [&]() -> mimic_status {
          if (!p || !now || !out || !now->position)
            return fail(err, MIMIC_E_ARGUMENT, Common::id, "step: null argument");
          return self(p)->step(*now, dt, *out, err);
        });
      };
      a.save = [](void* p, const mimic_writer* out, mimic_error* err) {
        return guarded(err, Common::id, "save", [&] { write_all(out, self(p)->save()); });
      };
      a.load = [](void* p, const char* bytes, size_t size, mimic_error* err) {
        return guarded(err, Common::id, "load", [&] {
          if (!p || (!bytes && size)) throw Error("null argument");
          self(p)->load(std::string_view(bytes ? bytes : "", size));
        });
      };
      a.inspect = [](void* p, const mimic_writer* out, mimic_error* err) {
        return guarded(err, Common::id, "inspect", [&] { write_all(out, self(p)->inspect()); });
      };
      a.info = [](void* p, mimic_encoder_info* info, mimic_error* err) {
        return guarded(err, Common::id, "info", [&] {
          if (!info) throw Error("null argument");
          if (info->struct_size < sizeof(uint32_t)) throw Error("info struct_size not set");
          copy_sized(info, self(p)->info());
        });
      };
      return a;
    }();
    return &table;
  }

  static Registration registration(const char* id, const char* version, const char* summary,
                                   const char* params_toml) {
    return {Common::descriptor(MIMIC_KIND_ENCODER, id, version, summary, params_toml,
                               declared_provides<T>() | encoder_extension_bits<T>(),
                               declared_needs<T>(), api()),
            [](const mimic_host* host, const char* config, void** out, mimic_error* err) {
              return Common::create("encoder", host, config, out, err);
            }};
  }
};

}  // namespace mimic::sdk

/// One encoder of a library, for MIMIC_EXPORT_PLUGINS.
#define MIMIC_ENCODER(Class, id, version, summary, params_toml) \
  ::mimic::sdk::EncoderExport<Class>::registration(id, version, summary, params_toml)
/// Exports a library holding one C++ encoder.
#define MIMIC_EXPORT_ENCODER(Class, id, version, summary, params_toml) \
  MIMIC_EXPORT_PLUGINS(MIMIC_ENCODER(Class, id, version, summary, params_toml))
