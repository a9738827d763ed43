// Checks every encoder plugin must pass, through the loader: the step allocates nothing, the
// model file round-trips and replays bit for bit, and damaged model files are clear errors.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "core/common/error.hpp"
#include "core/data/vite.hpp"
#include "core/runtime/handles.hpp"
#include "core/sdk/model_file.hpp"
#include "plugins.hpp"

namespace mimic::test {

inline EncoderHandle make_encoder(const std::string& id, const std::string& config) {
  return EncoderHandle(find_plugin(MIMIC_KIND_ENCODER, id), config);
}

inline DemoSet vite(int dims, uint64_t seed = 1, int demos = 3) {
  ViteOptions o;
  o.dims = dims;
  o.seed = seed;
  o.demos = demos;
  return generate_vite(o);
}

/// Buffers of one step, as the host's loop has them.
struct StepBuffers {
  explicit StepBuffers(int D, int K)
      : x(Eigen::VectorXd::Zero(D)),
        v(Eigen::VectorXd::Zero(D)),
        x_hat(Eigen::VectorXd::Zero(D)),
        v_hat(Eigen::VectorXd::Zero(D)),
        cov_x(static_cast<std::size_t>(D * D)),
        cov_v(static_cast<std::size_t>(D * D)),
        h(static_cast<std::size_t>(K)) {
    target.struct_size = sizeof target;
    target.dim = D;
    target.position = x_hat.data();
    target.velocity = v_hat.data();
    target.position_covariance = cov_x.data();
    target.velocity_covariance = cov_v.data();
    target.weights = h.data();
    target.weights_capacity = K;
    now = {sizeof(mimic_state), D, x.data(), v.data(), 0.0};
  }
  Eigen::VectorXd x, v, x_hat, v_hat;
  std::vector<double> cov_x, cov_v, h;
  mimic_state now{};
  mimic_target target{};
  mimic_error err{};
};

/// Steps along demonstration 1 of a 7-D VITE set with the allocation counter on.
inline void expect_step_allocates_nothing(const std::string& id, const std::string& config,
                                          int dims = 7) {
  SCOPED_TRACE(id + ": " + config);
  if (!allocation_counting_available())  // before the fit: nothing to count without it
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  auto enc = make_encoder(id, config);
  const auto demos = vite(dims);
  enc.fit(demos);
  const int K = std::max(1, std::min(64, enc.info().num_components));
  enc.reset(demos.demos[0].position.col(0), Eigen::VectorXd(), 0.003);
  StepBuffers b(dims, K);
  mimic_status status = MIMIC_OK;
  std::int64_t allocations = 0;
  {
    AllocationCounter counter;
    for (Eigen::Index k = 0; k < demos.demos[0].length(); ++k) {
      b.x = demos.demos[0].position.col(k);
      b.v = demos.demos[0].velocity.col(k);
      status |= enc.step(b.now, 0.003, b.target, b.err);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(status, MIMIC_OK) << b.err.message;
  EXPECT_EQ(allocations, 0);
}

/// save -> load -> save gives the same text, and both instances step identically.
inline void expect_model_round_trip(const std::string& id, const std::string& config,
                                    int dims = 3) {
  SCOPED_TRACE(id + ": " + config);
  auto a = make_encoder(id, config);
  const auto demos = vite(dims);
  a.fit(demos);
  const std::string model = a.save();
  auto b = make_encoder(id, config);
  b.load(model);
  EXPECT_EQ(b.save(), model);
  const int K = std::max(1, std::min(64, a.info().num_components));
  StepBuffers sa(dims, K), sb(dims, K);
  a.reset(demos.demos[1].position.col(0), Eigen::VectorXd(), 0.003);
  b.reset(demos.demos[1].position.col(0), Eigen::VectorXd(), 0.003);
  for (Eigen::Index k = 0; k < demos.demos[1].length(); ++k) {
    sa.x = sb.x = demos.demos[1].position.col(k);
    sa.v = sb.v = demos.demos[1].velocity.col(k);
    ASSERT_EQ(a.step(sa.now, 0.003, sa.target, sa.err), MIMIC_OK) << sa.err.message;
    ASSERT_EQ(b.step(sb.now, 0.003, sb.target, sb.err), MIMIC_OK) << sb.err.message;
    ASSERT_EQ(sa.x_hat, sb.x_hat);  // bit for bit
    ASSERT_EQ(sa.v_hat, sb.v_hat);
    ASSERT_EQ(sa.target.log_likelihood, sb.target.log_likelihood);
  }
}

/// Truncated, tampered, wrong-version and wrong-format files each give their own message.
inline void expect_bad_model_files_rejected(const std::string& id, const std::string& config) {
  SCOPED_TRACE(id);
  auto a = make_encoder(id, config);
  a.fit(vite(2));
  const std::string model = a.save();
  auto error_of = [&](const std::string& bytes) -> std::string {
    auto enc = make_encoder(id, config);
    try {
      enc.load(bytes);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(model.substr(0, model.size() / 2)).find("not valid JSON"), std::string::npos);
  auto j = nlohmann::json::parse(model);
  j["model"]["dim"] = 99;  // tampered
  EXPECT_NE(error_of(j.dump()).find("checksum mismatch"), std::string::npos);
  j = nlohmann::json::parse(model);
  const int other = j["version"].get<int>() + 1;  // a version this build does not read
  j["version"] = other;
  EXPECT_NE(error_of(j.dump()).find("version " + std::to_string(other)), std::string::npos);
  j = nlohmann::json::parse(model);
  j["format"] = "mimic.other";
  EXPECT_NE(error_of(j.dump()).find("format is 'mimic.other'"), std::string::npos);
  EXPECT_NE(error_of("").find("not valid JSON"), std::string::npos);
  // A member this build does not know, in a file whose checksum is right: refused, named.
  j = nlohmann::json::parse(model);
  j["model"]["no_such_member"] = 1;
  j["checksum"] = sdk::model_checksum(j["model"]);
  EXPECT_NE(error_of(j.dump()).find("unknown member \"no_such_member\""), std::string::npos)
      << error_of(j.dump());
}

/// The message of the error creating `id` with `config` throws (empty if it does not throw).
inline std::string creation_error(const std::string& id, const std::string& config) {
  try {
    make_encoder(id, config);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace mimic::test
