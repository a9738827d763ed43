// The train and test blocks of metrics.json (split_metrics.hpp).
#include "core/runtime/split_metrics.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "core/common/error.hpp"
#include "core/eval/demo_comparison.hpp"
#include "core/eval/goal_reaching.hpp"
#include "core/eval/velocity_error.hpp"
#include "core/runtime/json_values.hpp"

namespace mimic {
namespace {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

/// The metrics of one attempt against its demonstration, by name (NaN: none).
using Scores = std::map<std::string, double>;

/// The names of a block's means, in the order they are written.
constexpr const char* kBlockMetrics[] = {
    "M1",         "M2", "M3", "velocity_rmse", "direction_error", "DTWD", "SEA", "final_distance",
    "final_speed"};

/// Means over the attempts of one split (each metric over the attempts that have it).
struct Block {
  std::vector<int> demos;
  int attempts = 0, completed = 0, reached = 0;
  int shorter = 0;  ///< rollouts that ended before their demonstration's duration
  std::map<std::string, std::pair<double, int>> sums;

  void add(const Scores& s) {
    for (const auto& [name, value] : s)
      if (std::isfinite(value)) {
        auto& [sum, n] = sums[name];
        sum += value;
        ++n;
      }
  }
  nlohmann::json json(const GoalTolerances& tol) const {
    nlohmann::json j;
    j["demos"] = demos;
    j["attempts"] = attempts;
    j["completed"] = completed;
    j["reached"] = reached;
    // Their M1-M3 and SEA cover only the time the rollout ran (metrics per attempt: own.
    // covers_duration): set steps (or demo_durations) to at least the demonstrations' length.
    j["shorter_than_demonstration"] = shorter;
    j["goal_tolerance"] = tol.distance;
    j["rest_speed"] = tol.speed;
    for (const char* name : kBlockMetrics) {
      const auto it = sums.find(name);
      j[name] = it == sums.end() ? nlohmann::json()
                                 : number_or_null(it->second.first / it->second.second);
    }
    return j;
  }
};

}  // namespace

std::optional<Eigen::MatrixXd> velocity_along(EncoderHandle& encoder, const Demonstration& demo) {
  const int D = demo.dim();
  const Eigen::Index T = demo.length();
  if (T < 1) return std::nullopt;
  const double first_dt = T > 1 ? demo.t(1) - demo.t(0) : 0.01;
  try {  // an encoder that refuses this start has no velocities here; the run goes on
    encoder.reset(demo.position.col(0), demo.velocity.col(0), first_dt);
  } catch (const Error&) {
    return std::nullopt;
  }
  Eigen::MatrixXd field = Eigen::MatrixXd::Constant(D, T, kUnknown);
  Eigen::VectorXd x(D), v(D), x_hat(D), v_hat(D);
  mimic_target target = target_over(D, x_hat.data(), v_hat.data(), nullptr, 0);
  mimic_error err{};
  bool any = false;
  for (Eigen::Index k = 0; k < T; ++k) {
    x = demo.position.col(k);
    v = demo.velocity.col(k);
    // The interval to the next sample (the last sample's: to its previous one).
    const double dt = k + 1 < T ? demo.t(k + 1) - demo.t(k)
                      : T > 1   ? demo.t(k) - demo.t(k - 1)
                                : first_dt;
    const mimic_state now{sizeof(mimic_state), D, x.data(), v.data(), demo.t(k) - demo.t(0)};
    target.valid = 0;
    if (encoder.step(now, dt, target, err) != MIMIC_OK) return std::nullopt;
    if ((target.valid & MIMIC_TARGET_VELOCITY) && v_hat.allFinite()) {
      field.col(k) = v_hat;
      any = true;
    }
  }
  // A target velocity that is zero at every point predicts no velocity: it is a second-order
  // system's attractor (the dmp encoder's ẋ̂ = 0 of Eq. 5), not a field to score.
  if (!any || !field.allFinite() || field.isZero(0.0)) return std::nullopt;
  return field;
}

void add_split_metrics(nlohmann::json& metrics, EncoderHandle& encoder,
                       const std::vector<Attempt>& attempts, const DemoSplit& split,
                       const MetricsSettings& settings) {
  const GoalTolerances tol =
      settings.absolute
          ? GoalTolerances{settings.goal_tolerance, settings.rest_speed}
          : GoalTolerances::relative_to(split.train, settings.goal_tolerance, settings.rest_speed);
  const Eigen::VectorXd goal = split.train.mean_end();
  Block blocks[2];  // train, test
  blocks[0].demos = split.train_numbers;
  blocks[1].demos = split.test_numbers;
  nlohmann::json& out = metrics["attempts"];
  for (std::size_t i = 0; i < attempts.size() && i < out.size(); ++i) {
    const Attempt& a = attempts[i];
    nlohmann::json& j = out[i];
    const bool from_demo = a.start.demo >= 0;
    const bool completed = a.failure.empty() && a.t.size() > 0;
    Scores scores;
    if (completed) {
      const GoalReaching end = goal_reaching(a.position, a.velocity, goal, tol);
      scores["final_distance"] = end.final_distance;
      scores["final_speed"] = end.final_speed;
      j["final_distance"] = number_or_null(end.final_distance);
      j["final_speed"] = number_or_null(end.final_speed);
      j["reached"] = end.reached;
      if (from_demo) blocks[a.start.held_out ? 1 : 0].reached += end.reached ? 1 : 0;
    }
    if (!from_demo) continue;
    const DemoSet& set = a.start.held_out ? split.test : split.train;
    const std::vector<int>& numbers = a.start.held_out ? split.test_numbers : split.train_numbers;
    const auto m = static_cast<std::size_t>(a.start.demo);
    if (m >= set.size()) continue;
    const Demonstration& demo = set.demos[m];
    Block& block = blocks[a.start.held_out ? 1 : 0];
    ++block.attempts;
    j["split"] = a.start.held_out ? "test" : "train";
    if (m < numbers.size()) j["demo"] = numbers[m];
    nlohmann::json own;
    if (const auto field = velocity_along(encoder, demo)) {
      const VelocityError e = velocity_error(*field, demo.velocity);
      scores["velocity_rmse"] = e.rmse;
      scores["direction_error"] = e.direction_error;
    }
    if (completed) {
      ++block.completed;
      const DemoComparison c =
          compare_with_demonstration({a.t, a.position, a.velocity}, demo, tol.speed);
      scores["M1"] = c.m1;
      scores["M2"] = c.m2;
      scores["M3"] = c.m3;
      scores["DTWD"] = c.dtwd;
      scores["SEA"] = c.sea;
      own["covers_duration"] = c.covers_duration;
      block.shorter += c.covers_duration ? 0 : 1;
    }
    for (const char* name : {"M1", "M2", "M3", "velocity_rmse", "direction_error", "DTWD", "SEA"}) {
      const auto it = scores.find(name);
      own[name] = it == scores.end() ? nlohmann::json() : number_or_null(it->second);
    }
    j["own"] = own;
    block.add(scores);
  }
  metrics["train"] = blocks[0].json(tol);
  if (!split.test.empty()) metrics["test"] = blocks[1].json(tol);
}

}  // namespace mimic
