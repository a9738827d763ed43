// Fuzz target: one encoder's model file (MIMIC_FUZZ_ENCODER, e.g. "hmm"), loaded through the
// plugin's load over the C ABI as `mimic run` with [encoder] model does, then, when it loads,
// described, saved and stepped from the origin. An input that is a JSON object with a "model"
// gets its checksum recomputed first: a mutated file would otherwise never get past the
// checksum to the reading of its members, which is what this target is after. A model that
// loads must save as a file that loads again and saves the same.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <vector>

#include "core/runtime/handles.hpp"
#include "core/sdk/model_file.hpp"
#include "fuzz_support.hpp"

namespace {

mimic::EncoderHandle& encoder() {
  static mimic::EncoderHandle handle(
      mimic::fuzz::build_registry().find(MIMIC_KIND_ENCODER, MIMIC_FUZZ_ENCODER), "");
  return handle;
}

/// A second instance, for the round trip of a model that loaded.
mimic::EncoderHandle& reloaded() {
  static mimic::EncoderHandle handle(
      mimic::fuzz::build_registry().find(MIMIC_KIND_ENCODER, MIMIC_FUZZ_ENCODER), "");
  return handle;
}

std::string resigned(const uint8_t* data, std::size_t size) {
  const std::string raw(reinterpret_cast<const char*>(data), size);
  nlohmann::json file = nlohmann::json::parse(raw, nullptr, false);
  if (file.is_discarded() || !file.is_object() || !file.contains("model")) return raw;
  file["checksum"] = mimic::sdk::model_checksum(file["model"]);
  return file.dump();
}

// A few steps from the origin at rest; a model that loaded must step without crashing (a step
// may still refuse, with a status).
void step_from_origin(mimic::EncoderHandle& e) {
  const mimic_encoder_info info = e.info();
  if (info.dim <= 0 || info.dim > 64) return;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(info.dim);
  e.reset(zero, zero, 0.01);
  std::vector<double> x(info.dim, 0.0), v(info.dim, 0.0);
  mimic_state now{sizeof(mimic_state), info.dim, x.data(), v.data(), 0.0};
  // The buffers as the host's reproduction loop gives them (core/runtime/reproduction.cpp).
  std::vector<double> target_x(info.dim), target_v(info.dim);
  // At most 64 weights, as the host asks (ReproductionOptions::max_weights): K is the file's.
  const int K = std::clamp(info.num_components, 0, 64);
  std::vector<double> weights(std::max(K, 1));
  for (int k = 0; k < 20; ++k) {
    mimic_target target{};
    target.struct_size = sizeof target;
    target.dim = info.dim;
    target.position = target_x.data();
    target.velocity = target_v.data();
    target.weights = K > 0 ? weights.data() : nullptr;
    target.weights_capacity = K;
    mimic_error err{};
    if (e.step(now, 0.01, target, err) != MIMIC_OK) return;
    now.t += 0.01;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string bytes = resigned(data, size);
  mimic::fuzz::expect_only_mimic_errors([&] {
    mimic::EncoderHandle& e = encoder();
    e.load(bytes);
    (void)e.inspect();
    // A model that loaded is saved as a file that loads again and saves the same.
    const std::string saved = e.save();
    MIMIC_FUZZ_ASSERT_NO_ERROR(
        [&] {
          reloaded().load(saved);
          MIMIC_FUZZ_ASSERT_TRUE(reloaded().save() == saved, "a saved model reloads differently");
        },
        "a saved model does not load again");
    step_from_origin(e);
  });
  return 0;
}
