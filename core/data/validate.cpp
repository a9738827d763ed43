// Validation of demonstration sets (see validate.hpp).
#include "core/data/validate.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "core/common/error.hpp"

namespace mimic {
namespace {

std::string demo_prefix(std::string_view source, std::size_t index, const Demonstration& demo) {
  std::ostringstream s;
  s << source << ": demo " << index + 1;
  if (!demo.label.empty()) s << " (" << demo.label << ")";
  return s.str();
}

const char* describe_non_finite(double v) {
  if (std::isnan(v)) return "NaN";
  return v > 0 ? "+inf" : "-inf";
}

// Throws if any entry of `m` (rows x T, column = sample) is not finite.
void check_finite(const std::string& prefix, const Eigen::MatrixXd& m, const char* name) {
  for (Eigen::Index k = 0; k < m.cols(); ++k) {
    for (Eigen::Index d = 0; d < m.rows(); ++d) {
      const double v = m(d, k);
      if (!std::isfinite(v)) {
        std::ostringstream s;
        s << prefix << ": row " << k + 1 << ": " << name << "[" << d + 1 << "] is "
          << describe_non_finite(v) << " (expected a finite value)";
        throw Error(s.str());
      }
    }
  }
}

void validate_demo(std::string_view source, std::size_t index, const Demonstration& demo,
                   int first_dim) {
  const std::string prefix = demo_prefix(source, index, demo);
  const Eigen::Index T = demo.position.cols();
  const Eigen::Index D = demo.position.rows();
  std::ostringstream s;
  if (D < 1) {
    s << prefix << ": position has 0 dimensions (expected D >= 1)";
    throw Error(s.str());
  }
  if (T < kMinDemoSamples) {
    s << prefix << ": has " << T << " samples (expected at least " << kMinDemoSamples << ")";
    throw Error(s.str());
  }
  if (demo.t.size() != T) {
    s << prefix << ": t has " << demo.t.size() << " entries but position has " << T
      << " samples (expected one time per sample)";
    throw Error(s.str());
  }
  if (demo.velocity.rows() != D || demo.velocity.cols() != T) {
    s << prefix << ": velocity is " << demo.velocity.rows() << " x " << demo.velocity.cols()
      << " but position is " << D << " x " << T << " (expected the same shape)";
    throw Error(s.str());
  }
  if (index > 0 && D != first_dim) {
    s << prefix << ": has D = " << D << " but demo 1 has D = " << first_dim
      << " (expected every demo to have the same dimension)";
    throw Error(s.str());
  }
  for (Eigen::Index k = 0; k < T; ++k) {
    if (!std::isfinite(demo.t(k))) {
      s << prefix << ": row " << k + 1 << ": t is " << describe_non_finite(demo.t(k))
        << " (expected a finite value)";
      throw Error(s.str());
    }
  }
  check_finite(prefix, demo.position, "position");
  check_finite(prefix, demo.velocity, "velocity");
  for (Eigen::Index k = 1; k < T; ++k) {
    if (!(demo.t(k) > demo.t(k - 1))) {
      s.precision(17);
      s << prefix << ": row " << k + 1 << ": t = " << demo.t(k)
        << " is not greater than t = " << demo.t(k - 1) << " at row " << k
        << " (expected strictly increasing times)";
      throw Error(s.str());
    }
  }
}

}  // namespace

void validate_demo_set(const DemoSet& set, std::string_view source) {
  if (set.demos.empty()) {
    throw Error(std::string(source) + ": contains no demonstrations (expected at least one)");
  }
  const int first_dim = set.demos.front().dim();
  for (std::size_t i = 0; i < set.demos.size(); ++i) {
    validate_demo(source, i, set.demos[i], first_dim);
  }
}

void check_dimension(const DemoSet& set, int expected_dim, std::string_view what) {
  for (std::size_t i = 0; i < set.demos.size(); ++i) {
    const int d = set.demos[i].dim();
    if (d != expected_dim) {
      std::ostringstream s;
      s << what << ": ";
      if (!set.source.empty()) s << set.source << ": ";
      if (i > 0) s << "demo " << i + 1 << ": ";
      s << "data has D = " << d << " but the model was learned on D = " << expected_dim;
      throw Error(s.str());
    }
  }
}

}  // namespace mimic
