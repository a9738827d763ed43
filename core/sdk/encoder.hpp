// Writing an encoder plugin in C++: derive from mimic::sdk::Encoder, give the
// class a constructor taking `const mimic::sdk::Config&`, and export it with
//   MIMIC_EXPORT_ENCODER(MyEncoder, "my_id", "1.0.0", "one-line summary", kParamsToml)
// The SDK builds the C vtable of interfaces/mimic/encoder.h and catches every
// exception at the boundary.
#pragma once

#include <string>
#include <string_view>

#include "core/data/demonstration.hpp"
#include "core/sdk/boundary.hpp"
#include "core/sdk/config.hpp"
#include "mimic/encoder.h"

namespace mimic::sdk {

/// Reports progress of long work to the host (a no-op when the host gave none).
class Progress {
 public:
  explicit Progress(const mimic_progress* p = nullptr) : p_(p) {}
  void report(const char* stage, int64_t done, int64_t total, double value) const {
    if (p_ && p_->report) p_->report(p_->context, stage, done, total, value);
  }

 private:
  const mimic_progress* p_;
};

/// Base class of C++ encoders. Off-RT methods may throw mimic::Error; step is
/// real-time and reports failure through its status and `err`.
class Encoder {
 public:
  virtual ~Encoder() = default;
  /// Learn from demonstrations (copied from the ABI view into Eigen form).
  virtual void fit(const DemoSet& demos, const Progress& progress) = 0;
  /// Prepare a reproduction; size every buffer step needs.
  virtual void reset(const mimic_state& start, double dt) = 0;
  /// Real-time: no allocation, no lock, no I/O.
  virtual mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                            mimic_error* err) noexcept = 0;
  virtual std::string save() const = 0;
  virtual void load(std::string_view bytes) = 0;
  /// JSON for plots and analysis; see mimic_encoder_api.inspect.
  virtual std::string inspect() const = 0;
  virtual mimic_encoder_info info() const = 0;
};

/// Copies an ABI demonstration set into Eigen matrices.
DemoSet to_demo_set(const mimic_demo_set& view);

template <class T, const char* Id>
struct EncoderExport : ExportCommon<T> {
  using ExportCommon<T>::params;
  using ExportCommon<T>::self;
  static mimic_encoder_api make(const char* params_toml) {
    params = params_toml ? params_toml : "";
    mimic_encoder_api api{};
    api.struct_size = sizeof(mimic_encoder_api);
    api.create = [](const char* config, void** out, mimic_error* err) {
      return guarded(err, Id, "create", [&] {
        if (!out) throw Error("no output pointer");
        *out = new T(Config(config ? config : "", "encoder", params));
      });
    };
    api.destroy = [](void* p) { delete static_cast<T*>(p); };
    api.fit = [](void* p, const mimic_demo_set* demos, const mimic_progress* progress,
                 mimic_error* err) {
      return guarded(err, Id, "fit", [&] {
        if (!p || !demos) throw Error("null argument");
        self(p)->fit(to_demo_set(*demos), Progress(progress));
      });
    };
    api.reset = [](void* p, const mimic_state* start, double dt, mimic_error* err) {
      return guarded(err, Id, "reset", [&] {
        if (!p || !start || !start->position) throw Error("null argument");
        if (!(dt > 0)) throw Error("dt must be > 0");
        self(p)->reset(*start, dt);
      });
    };
    api.step = [](void* p, const mimic_state* now, double dt, mimic_target* out, mimic_error* err) {
      return guarded(err, Id, "step", [&]() -> mimic_status {
        if (!p || !now || !out || !now->position)
          return fail(err, MIMIC_E_ARGUMENT, Id, "step: null argument");
        return self(p)->step(*now, dt, *out, err);
      });
    };
    api.save = [](void* p, const mimic_writer* out, mimic_error* err) {
      return guarded(err, Id, "save", [&] { write_all(out, self(p)->save()); });
    };
    api.load = [](void* p, const char* bytes, size_t size, mimic_error* err) {
      return guarded(err, Id, "load", [&] {
        if (!p || (!bytes && size)) throw Error("null argument");
        self(p)->load(std::string_view(bytes ? bytes : "", size));
      });
    };
    api.inspect = [](void* p, const mimic_writer* out, mimic_error* err) {
      return guarded(err, Id, "inspect", [&] { write_all(out, self(p)->inspect()); });
    };
    api.info = [](void* p, mimic_encoder_info* info, mimic_error* err) {
      return guarded(err, Id, "info", [&] {
        if (!info) throw Error("null argument");
        if (info->struct_size < sizeof(uint32_t)) throw Error("info struct_size not set");
        copy_sized(info, self(p)->info());
      });
    };
    return api;
  }
};

}  // namespace mimic::sdk

/// Exports a C++ encoder class as a mimic plugin (use once per .so).
#define MIMIC_EXPORT_ENCODER(Class, id, version, summary, params_toml)          \
  MIMIC_SDK_DEFINE_ENTRY(::mimic::sdk::EncoderExport, Class, mimic_encoder_api, \
                         MIMIC_KIND_ENCODER, id, version, summary, params_toml)
