// The "robot" of the synthetic studies (Sec. III): a unit point mass in a task
// space of any dimension, integrated by Euler as in footnote 4 of the paper:
//   ẋ <- ẋ + ẍ Δt,  x <- x + ẋ Δt   (semi-implicit: the position uses the new velocity,
// so that the velocity controller reproduces the basic model of Eq. (1) exactly).
// Optional box limits clamp the position and stop the velocity pushing outwards.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/sdk/robot.hpp"

namespace {

/// The parameters of point_mass.
struct PointMassSettings {
  int dim{};                         ///< 0: the first reset's
  std::vector<double> lower, upper;  ///< empty: unbounded
  bool semi_implicit{};              ///< integrator = "semi_implicit_euler" (footnote 4)
};

const mimic::ParamTable<PointMassSettings>& table() {
  static const mimic::ParamTable<PointMassSettings> t = [] {
    using S = PointMassSettings;
    mimic::ParamTable<S> t;
    t.number("dim", &S::dim, 0)
        .min(0)
        .max(100000)
        .doc("Task-space dimension D; 0 takes it from the first reset (the data's dimension)");
    t.numbers("lower", &S::lower)
        .per_dimension()
        .doc("Lower position limits, one per dimension (empty = unbounded)");
    t.numbers("upper", &S::upper)
        .per_dimension()
        .doc("Upper position limits, one per dimension (empty = unbounded)");
    t.choice("integrator", &S::semi_implicit, "semi_implicit_euler",
             {{"semi_implicit_euler", true}, {"explicit_euler", false}})
        .doc(
            "semi_implicit_euler: x uses the updated velocity (paper, footnote 4); "
            "explicit_euler: x uses the old one");
    t.check([](const S& s, const std::string& section) {
      if (!s.lower.empty() && !s.upper.empty() && s.lower.size() != s.upper.size())
        throw mimic::Error(section + ".lower and " + section + ".upper have different lengths");
      for (std::size_t d = 0; d < std::min(s.lower.size(), s.upper.size()); ++d)
        if (!(s.lower[d] < s.upper[d]))
          throw mimic::Error(section + ".lower[" + std::to_string(d) + "] must be below " +
                             section + ".upper");
    });
    return t;
  }();
  return t;
}

class PointMass final : public mimic::sdk::Robot {
 public:
  explicit PointMass(const mimic::sdk::Config& c) : PointMass(c.read(table())) {}
  explicit PointMass(const PointMassSettings& s)
      : configured_dim_(s.dim), lower_(s.lower), upper_(s.upper), semi_implicit_(s.semi_implicit) {}

  mimic_robot_info info() const override {
    mimic_robot_info i{};
    i.dim = dim_ > 0 ? dim_ : configured_dim_;
    i.dof = i.dim;
    return i;
  }

  void limits(double* lower, double* upper, int dim) const override {
    if (dim != dim_)
      throw mimic::Error("limits: dimension " + std::to_string(dim) +
                         " != " + std::to_string(dim_));
    for (int d = 0; d < dim; ++d) {
      lower[d] = lo_[static_cast<std::size_t>(d)];
      upper[d] = hi_[static_cast<std::size_t>(d)];
    }
  }

  void reset(const mimic_state& start) override {
    if (configured_dim_ > 0 && start.dim != configured_dim_)
      throw mimic::Error("reset: start has dimension " + std::to_string(start.dim) +
                         " but robot.dim = " + std::to_string(configured_dim_));
    const auto D = static_cast<std::size_t>(start.dim);
    if (!lower_.empty() && lower_.size() != D)
      throw mimic::Error("robot.lower has " + std::to_string(lower_.size()) + " values, need " +
                         std::to_string(D));
    if (!upper_.empty() && upper_.size() != D)
      throw mimic::Error("robot.upper has " + std::to_string(upper_.size()) + " values, need " +
                         std::to_string(D));
    // Check everything before changing anything: a rejected start leaves the robot as it was.
    std::vector<double> x(start.position, start.position + D), v(D, 0.0);
    if (start.velocity) v.assign(start.velocity, start.velocity + D);
    for (std::size_t d = 0; d < D; ++d)
      if (!std::isfinite(x[d]) || !std::isfinite(v[d]))
        throw mimic::Error("reset: start state is not finite");
    const double inf = std::numeric_limits<double>::infinity();
    dim_ = start.dim;
    lo_ = lower_.empty() ? std::vector<double>(D, -inf) : lower_;
    hi_ = upper_.empty() ? std::vector<double>(D, inf) : upper_;
    x_ = std::move(x);
    v_ = std::move(v);
    t_ = 0.0;
  }

  mimic_status read_state(mimic_state_buffer& out, mimic_error* err) const noexcept override {
    if (out.capacity < dim_)
      return mimic::sdk::fail(err, MIMIC_E_ARGUMENT, "point_mass", "read_state: buffer too small");
    std::copy(x_.begin(), x_.end(), out.position);
    std::copy(v_.begin(), v_.end(), out.velocity);
    out.dim = dim_;
    out.t = t_;
    return MIMIC_OK;
  }

  mimic_status apply(const double* a, int dim, double dt, mimic_error* err) noexcept override {
    using mimic::sdk::fail;
    if (dim != dim_)
      return fail(err, MIMIC_E_ARGUMENT, "point_mass", "apply: dimension differs from reset");
    if (!(dt > 0)) return fail(err, MIMIC_E_ARGUMENT, "point_mass", "apply: dt must be > 0");
    for (int d = 0; d < dim; ++d)
      if (!std::isfinite(a[d]))
        return fail(err, MIMIC_E_NUMERIC, "point_mass", "apply: acceleration is not finite");
    for (std::size_t d = 0; d < x_.size(); ++d) {
      const double v_old = v_[d];
      v_[d] += a[d] * dt;                              // ẋ <- ẋ + ẍ Δt
      x_[d] += (semi_implicit_ ? v_[d] : v_old) * dt;  // x <- x + ẋ Δt
      if (x_[d] < lo_[d]) {
        x_[d] = lo_[d];
        v_[d] = std::max(v_[d], 0.0);
      } else if (x_[d] > hi_[d]) {
        x_[d] = hi_[d];
        v_[d] = std::min(v_[d], 0.0);
      }
    }
    t_ += dt;
    return MIMIC_OK;
  }

 private:
  int configured_dim_;
  std::vector<double> lower_, upper_;
  bool semi_implicit_;
  int dim_ = 0;
  std::vector<double> lo_, hi_, x_, v_;
  double t_ = 0.0;
};

}  // namespace

MIMIC_EXPORT_ROBOT(PointMass, "point_mass", "1.0.0",
                   "Unit point mass in a task space of any dimension, Euler-integrated (Sec. III)",
                   mimic::sdk::params_toml(table()))
