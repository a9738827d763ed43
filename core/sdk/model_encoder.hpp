// The part every model-based encoder shares: it holds one learned model, saves and loads it as
// a versioned model file, checks the reset's dimension against it, and reports its size. A
// plugin derives from ModelEncoder<Model> (Model has `int dim`), implements fit() and step(),
// and the four hooks below; `use` builds the real-time structures of a new model before it
// replaces the current ones, so a fit or load that fails leaves the encoder as it was. (lwr's
// regression points into the stored model, so it is built after it; only allocation can fail
// there.)
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/sdk/encoder.hpp"
#include "core/sdk/encoder_step.hpp"
#include "core/sdk/model_file.hpp"

namespace mimic::sdk {

template <class Model>
class ModelEncoder : public Encoder {
 public:
  void reset(const mimic_state& start, double dt) override {
    check_start_dimension(start, model().dim);
    restart(dt);
  }

  std::string save() const override {
    return write_model_file(format_, version_, to_json(model()));
  }

  void load(std::string_view bytes) override {
    const nlohmann::json j = read_model_file(bytes, format_, version_);
    Model m = from_json(j);
    check_no_unknown_members(j, to_json(m));
    use(std::move(m));
  }

  mimic_encoder_info info() const override {
    mimic_encoder_info i{};
    i.dim = model().dim;
    i.num_components = num_components(model());
    return i;
  }

 protected:
  /// format: "mimic.<id>", the model file's "format"; version: its "version".
  ModelEncoder(const char* format, int version) : format_(format), version_(version) {}

  /// The model's JSON (the "model" member of the file) and back; from_json checks every member.
  virtual nlohmann::json to_json(const Model& m) const = 0;
  virtual Model from_json(const nlohmann::json& j) const = 0;
  /// Builds what step() needs for m, then keeps m (set model_ last).
  virtual void use(Model m) = 0;
  /// K of mimic_encoder_info: states, basis functions, receptive fields or samples.
  virtual int num_components(const Model& m) const = 0;
  /// After the dimension check of reset: restart the step's own state (time, forward variable).
  virtual void restart(double dt) { (void)dt; }

  bool has_model() const { return model_.has_value(); }
  /// Throws mimic::Error (state) before fit or load.
  const Model& model() const {
    if (!model_) throw Error("no model yet: fit or load first", ErrorKind::state);
    return *model_;
  }

  std::optional<Model> model_;

 private:
  const char* format_;
  int version_;
};

}  // namespace mimic::sdk
