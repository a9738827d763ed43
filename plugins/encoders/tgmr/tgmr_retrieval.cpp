#include "tgmr_retrieval.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

#include "core/math/forward_variable.hpp"
#include "core/math/likelihood_bounds.hpp"
#include "core/sdk/boundary.hpp"
#include "core/sdk/encoder_step.hpp"

namespace mimic::tgmr {

namespace {

constexpr int kTableSize = 101;

std::vector<int> range(int from, int to) {
  std::vector<int> v(static_cast<std::size_t>(to - from));
  std::iota(v.begin(), v.end(), from);
  return v;
}

}  // namespace

Retrieval::Retrieval(const TgmrModel& m, bool hold_at_end, double terminal_rate)
    : D_(m.dim),
      K_(m.num_states()),
      gmr_(m.gmm.components, {0}, range(1, 2 * m.dim + 1)),
      log_pi_(m.gmm.priors.array().max(1e-300).log()),
      ws_(gmr_.make_workspace()),
      in_(1),
      log_b_(K_),
      h_(K_),
      out_(2 * D_),
      diff_(D_),
      cov_(2 * D_, 2 * D_),
      cov_x_(D_, D_),
      llt_(D_),
      duration_(m.duration),
      hold_at_end_(hold_at_end),
      approach_rate_(m.duration > 0 ? terminal_rate / m.duration : 0.0),
      goal_(m.goal) {
  // An LLT constructed with a size leaves its status unset, and the retrieval is moved into
  // place (which copies it): factor once so that every member is initialised.
  llt_.compute(Eigen::MatrixXd::Identity(D_, D_));
  table_t_ = Eigen::VectorXd::LinSpaced(kTableSize, 0.0, m.duration);
  table_min_.resize(kTableSize);
  for (int g = 0; g < kTableSize; ++g) {
    retrieve(table_t_(g));
    const math::GaussianDensity conditional(out_.head(D_), cov_.topLeftCorner(D_, D_).eval());
    table_min_(g) = math::likelihood_bounds({conditional}, m.workspace).min;
  }
}

void Retrieval::retrieve(double t) noexcept {
  in_(0) = t;
  gmr_.input_log_densities(in_, log_b_, ws_);
  math::spatial_weights(log_pi_, log_b_, h_);
  gmr_.predict(in_, h_, out_, &cov_, ws_);
}

double Retrieval::likelihood_min_at(double t) const noexcept {
  const double last = table_t_(kTableSize - 1);
  if (!(t > 0.0) || last <= 0.0) return table_min_(0);
  if (t >= last) return table_min_(kTableSize - 1);
  const double u = t / last * (kTableSize - 1);
  const int g = std::min(static_cast<int>(u), kTableSize - 2);
  const double a = u - g;
  return (1.0 - a) * table_min_(g) + a * table_min_(g + 1);
}

mimic_status Retrieval::step(const mimic_state& now, double dt, mimic_target& out,
                             mimic_error* err) noexcept {
  using sdk::fail;
  if (const mimic_status s = sdk::read_position(now, out, D_, diff_, "tgmr", err); s != MIMIC_OK)
    return s;

  const bool held = hold_at_end_ && t_ >= duration_;
  const double t = held ? duration_ : t_;
  retrieve(t);
  cov_x_ = cov_.topLeftCorner(D_, D_);
  llt_.compute(cov_x_);
  if (llt_.info() != Eigen::Success || !out_.allFinite())
    return fail(err, MIMIC_E_NUMERIC, "tgmr", "step: GMR produced a non-finite or singular target");
  if (held) {  // x̂ = g, ẋ̂ = -(terminal_rate / T)(x - g): a first-order approach to the end
    out_.head(D_) = goal_;
    out_.tail(D_).noalias() = -approach_rate_ * (diff_ - goal_);
  }
  diff_ -= out_.head(D_);  // x - x̂
  llt_.matrixL().solveInPlace(diff_);
  double log_det = 0.0;
  for (int d = 0; d < D_; ++d) log_det += 2.0 * std::log(llt_.matrixLLT()(d, d));
  const double peak = -0.5 * (D_ * std::log(2.0 * std::numbers::pi) + log_det);

  out.valid = 0;
  sdk::write_position_velocity(out, out_.head(D_), out_.tail(D_));
  if (out.position_covariance) {
    Eigen::Map<Eigen::MatrixXd>(out.position_covariance, D_, D_) = cov_x_;
    out.valid |= MIMIC_TARGET_POSITION_COVARIANCE;
  }
  if (out.velocity_covariance) {
    Eigen::Map<Eigen::MatrixXd>(out.velocity_covariance, D_, D_) = cov_.bottomRightCorner(D_, D_);
    out.valid |= MIMIC_TARGET_VELOCITY_COVARIANCE;
  }
  sdk::write_log_likelihood(out, peak - 0.5 * diff_.squaredNorm(),
                            std::min(likelihood_min_at(t), peak - 1.0), peak);
  sdk::write_weights(out, h_);
  t_ += dt;
  return MIMIC_OK;
}

}  // namespace mimic::tgmr
