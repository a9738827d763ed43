#include "core/math/lwpr.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include "core/common/error.hpp"

namespace mimic::math {
namespace {

/// norm_in / norm_out filled in with ones where the options leave them empty.
LwprOptions resolved(LwprOptions options, int n_in, int n_out) {
  if (options.norm_in.size() == 0) options.norm_in = Eigen::VectorXd::Ones(n_in);
  if (options.norm_out.size() == 0) options.norm_out = Eigen::VectorXd::Ones(n_out);
  return options;
}

/// An index in [0, bound) from the raw 64-bit output (rejection sampling, no modulo bias), so
/// that the shuffle does not depend on the standard library's distributions.
uint64_t uniform_index(std::mt19937_64& rng, uint64_t bound) {
  const uint64_t limit =
      std::numeric_limits<uint64_t>::max() - std::numeric_limits<uint64_t>::max() % bound;
  uint64_t v = rng();
  while (v >= limit) v = rng();
  return v % bound;
}

void check_data(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, const std::string& who) {
  if (X.rows() == 0 || X.cols() == 0 || Y.rows() == 0) {
    throw Error(who + ": empty data (X is " + shape(X.rows(), X.cols()) + ", Y is " +
                    shape(Y.rows(), Y.cols()) + ")",
                ErrorKind::argument);
  }
  if (X.cols() != Y.cols()) {
    throw Error(who + ": X has " + std::to_string(X.cols()) + " samples (columns) but Y has " +
                    std::to_string(Y.cols()),
                ErrorKind::argument);
  }
  if (!X.allFinite() || !Y.allFinite()) {
    throw Error(who + ": data has a non-finite entry", ErrorKind::argument);
  }
}

/// Mean over the outputs of MSE_d / var(Y_d) of the model on (X, Y).
double training_nmse(const Lwpr& model, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  LwprWorkspace ws = model.make_workspace();
  Eigen::VectorXd y(model.n_out());
  Eigen::VectorXd sse = Eigen::VectorXd::Zero(model.n_out());
  for (Eigen::Index i = 0; i < X.cols(); ++i) {
    model.predict(X.col(i), y, ws);
    sse += (y - Y.col(i)).cwiseAbs2();
  }
  const auto N = static_cast<double>(X.cols());
  const Eigen::VectorXd mean = Y.rowwise().mean();
  double total = 0.0;
  for (Eigen::Index d = 0; d < Y.rows(); ++d) {
    const double var = (Y.row(d).array() - mean[d]).square().sum() / N;
    const double mse = sse[d] / N;
    total += var > 0.0 ? mse / var : mse;
  }
  return total / static_cast<double>(Y.rows());
}

void check_field(const LwprReceptiveField& rf, int n, const std::string& where) {
  auto fail = [&](const std::string& what) {
    throw Error("Lwpr: " + where + ": " + what, ErrorKind::argument);
  };
  const int R = rf.num_projections();
  if (R < 1 || R > n) {
    fail("has " + std::to_string(R) + " projections (beta), expected 1.." + std::to_string(n));
  }
  auto vec = [&](const Eigen::VectorXd& v, Eigen::Index size, const char* name) {
    if (v.size() != size) {
      fail(std::string(name) + " has " + std::to_string(v.size()) + " entries, expected " +
           std::to_string(size));
    }
    if (!v.allFinite()) fail(std::string(name) + " has a non-finite entry");
  };
  auto mat = [&](const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, const char* name) {
    if (m.rows() != rows || m.cols() != cols) {
      fail(std::string(name) + " is " + shape(m.rows(), m.cols()) + ", expected " +
           shape(rows, cols));
    }
    if (!m.allFinite()) fail(std::string(name) + " has a non-finite entry");
  };
  vec(rf.c, n, "c");
  mat(rf.M, n, n, "M");
  mat(rf.D, n, n, "D");
  mat(rf.alpha, n, n, "alpha");
  mat(rf.meta_b, n, n, "meta_b");
  mat(rf.meta_h, n, n, "meta_h");
  vec(rf.mean_x, n, "mean_x");
  vec(rf.var_x, n, "var_x");
  mat(rf.U, n, R, "U");
  mat(rf.P, n, R, "P");
  mat(rf.SXresYres, n, R, "SXresYres");
  mat(rf.SSXres, n, R, "SSXres");
  vec(rf.SSs2, R, "SSs2");
  vec(rf.SSYres, R, "SSYres");
  vec(rf.sum_w, R, "sum_w");
  vec(rf.sum_e_cv2, R, "sum_e_cv2");
  vec(rf.n_data, R, "n_data");
  vec(rf.lambda, R, "lambda");
  vec(rf.H, R, "H");
  vec(rf.r, R, "r");
  if (!std::isfinite(rf.beta0) || !std::isfinite(rf.sum_e2) || !std::isfinite(rf.SSp)) {
    fail("beta0, sum_e2 or SSp is not finite");
  }
  if ((rf.SSs2.array() <= 0.0).any()) fail("SSs2 has an entry <= 0");
}

}  // namespace

Lwpr::Lwpr(int n_in, int n_out, const LwprOptions& options) {
  validate(options, n_in, n_out);
  data_.n_in = n_in;
  data_.n_out = n_out;
  data_.options = resolved(options, n_in, n_out);
  data_.outputs.resize(static_cast<size_t>(n_out));
  detail::initial_metric(data_.options, n_in, init_D_, init_M_);
  scratch_.resize(n_in);
  xn_.resize(n_in);
}

Lwpr::Lwpr(LwprModelData data) : data_(std::move(data)) {
  validate(data_.options, data_.n_in, data_.n_out);
  data_.options = resolved(std::move(data_.options), data_.n_in, data_.n_out);
  validate_data();
  detail::initial_metric(data_.options, data_.n_in, init_D_, init_M_);
  scratch_.resize(data_.n_in);
  xn_.resize(data_.n_in);
}

void Lwpr::validate_data() const {
  if (data_.outputs.size() != static_cast<size_t>(data_.n_out)) {
    throw Error("Lwpr: data has " + std::to_string(data_.outputs.size()) +
                    " sub-models, expected one per output (" + std::to_string(data_.n_out) + ")",
                ErrorKind::argument);
  }
  for (int d = 0; d < data_.n_out; ++d) {
    const auto& fields = data_.outputs[static_cast<size_t>(d)].fields;
    for (size_t k = 0; k < fields.size(); ++k) {
      check_field(fields[k], data_.n_in,
                  "output " + std::to_string(d) + ", receptive field " + std::to_string(k));
    }
  }
}

int Lwpr::num_receptive_fields(int output) const {
  return static_cast<int>(receptive_fields(output).size());
}

const std::vector<LwprReceptiveField>& Lwpr::receptive_fields(int output) const {
  if (output < 0 || output >= data_.n_out) {
    throw Error("Lwpr: output " + std::to_string(output) + " out of range [0, " +
                    std::to_string(data_.n_out) + ")",
                ErrorKind::argument);
  }
  return data_.outputs[static_cast<size_t>(output)].fields;
}

Eigen::VectorXd Lwpr::update(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  if (x.size() != data_.n_in || y.size() != data_.n_out) {
    throw Error("Lwpr::update: x has " + std::to_string(x.size()) + " entries and y " +
                    std::to_string(y.size()) + ", expected the input dimension " +
                    std::to_string(data_.n_in) + " and the output dimension " +
                    std::to_string(data_.n_out),
                ErrorKind::argument);
  }
  if (!x.allFinite() || !y.allFinite()) {
    throw Error("Lwpr::update: x or y has a non-finite entry", ErrorKind::argument);
  }
  const LwprOptions& o = data_.options;
  xn_ = x.cwiseQuotient(o.norm_in);
  Eigen::VectorXd yp(data_.n_out);
  for (int d = 0; d < data_.n_out; ++d) {
    yp[d] = update_output(d, xn_, y[d] / o.norm_out[d]) * o.norm_out[d];
  }
  ++data_.n_updates;
  return yp;
}

double Lwpr::update_output(int d, const Eigen::VectorXd& xn, double yn) {
  const LwprOptions& o = data_.options;
  LwprSubModel& sub = data_.outputs[static_cast<size_t>(d)];
  auto& fields = sub.fields;

  // The two most active fields (before this sample's updates), for creation and pruning.
  double w_max = 0.0, w_sec = 0.0;
  int i_max = -1, i_sec = -1;
  double weighted_prediction = 0.0, sum_w = 0.0;
  for (size_t k = 0; k < fields.size(); ++k) {
    LwprReceptiveField& rf = fields[k];
    const double q = detail::squared_distance(rf, xn, scratch_.dx, scratch_.Mdx);
    const detail::LwprKernelValue kv = detail::lwpr_kernel(o.kernel, q);
    if (kv.w > w_max) {
      w_sec = w_max;
      i_sec = i_max;
      w_max = kv.w;
      i_max = static_cast<int>(k);
    } else if (kv.w > w_sec) {
      w_sec = kv.w;
      i_sec = static_cast<int>(k);
    }
    if (kv.w > o.update_cutoff) {
      const double yk = detail::update_field(rf, o, xn, yn, kv, scratch_);
      if (rf.trustworthy) {
        weighted_prediction += kv.w * yk;
        sum_w += kv.w;
      }
    }
  }

  if (w_max <= o.w_gen) {
    // No field is active enough: a new one at x, with the metric of the most active field if
    // that one is trustworthy and not too far (w > 0.1 w_gen), else with init_D.
    const LwprReceptiveField* tmpl = nullptr;
    if (i_max >= 0 && w_max > 0.1 * o.w_gen && fields[static_cast<size_t>(i_max)].trustworthy) {
      tmpl = &fields[static_cast<size_t>(i_max)];
    }
    LwprReceptiveField rf = detail::make_field(o, init_D_, init_M_, xn, yn, tmpl);
    fields.push_back(std::move(rf));
  } else if (w_sec > o.w_prune) {
    // Two fields overlap too much: remove the narrower one (larger trace of D); on a tie the
    // less active one.
    const double tr_max = fields[static_cast<size_t>(i_max)].D.trace();
    const double tr_sec = fields[static_cast<size_t>(i_sec)].D.trace();
    const int prune = tr_max > tr_sec ? i_max : i_sec;
    fields.erase(fields.begin() + prune);
    ++sub.n_pruned;
  }
  return sum_w > 0.0 ? weighted_prediction / sum_w : 0.0;
}

LwprWorkspace Lwpr::make_workspace() const {
  LwprWorkspace ws;
  ws.xn = Eigen::VectorXd::Zero(data_.n_in);
  ws.dx = Eigen::VectorXd::Zero(data_.n_in);
  ws.xres = Eigen::VectorXd::Zero(data_.n_in);
  ws.s = Eigen::VectorXd::Zero(data_.n_in);
  ws.max_activation = Eigen::VectorXd::Zero(data_.n_out);
  return ws;
}

namespace {

/// The blend of one sub-model at the normalised input ws.xn. Returns the prediction
/// (normalised), writes the max activation and, if confidence is non-null, the confidence
/// bound (normalised; +inf without contributing field). Does not allocate.
double predict_output(const LwprSubModel& sub, const LwprOptions& o, LwprWorkspace& ws,
                      double& max_activation, double* confidence) noexcept {
  double sum_w = 0.0, sum_wy = 0.0, sum_wyy = 0.0, sum_conf = 0.0;
  max_activation = 0.0;
  for (const LwprReceptiveField& rf : sub.fields) {
    // ws.xres serves as the D (x - c) buffer here and as the PLS residual below.
    const double q = detail::squared_distance(rf, ws.xn, ws.dx, ws.xres);
    const double w = detail::lwpr_kernel(o.kernel, q).w;
    if (w > max_activation) max_activation = w;
    if (!(w > o.predict_cutoff) || !rf.trustworthy) continue;
    double s2 = 0.0;
    const double yk =
        detail::local_prediction(rf, ws.xn, ws.xres, ws.s, confidence != nullptr ? &s2 : nullptr);
    sum_w += w;
    sum_wy += w * yk;
    if (confidence != nullptr) {
      // σ_k² of the library: the leave-one-out mse of the used projections, inflated by the
      // leverage of x. With no usable projection the first one's statistics are taken.
      const int last = std::max(detail::usable_projections(rf), 1) - 1;
      const double sigma2 = rf.sum_e_cv2[last] / (rf.sum_w[last] - rf.SSp) * (1.0 + w * s2);
      sum_conf += w * sigma2;
      sum_wyy += w * yk * yk;
    }
  }
  if (!(sum_w > 0.0)) {
    if (confidence != nullptr) *confidence = std::numeric_limits<double>::infinity();
    return 0.0;
  }
  const double y = sum_wy / sum_w;
  if (confidence != nullptr) {
    *confidence = std::sqrt(std::abs(sum_conf + sum_wyy - sum_wy * y)) / sum_w;
  }
  return y;
}

}  // namespace

void Lwpr::predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
                   LwprWorkspace& workspace) const noexcept {
  const LwprOptions& o = data_.options;
  workspace.xn = x.cwiseQuotient(o.norm_in);
  for (int d = 0; d < data_.n_out; ++d) {
    y[d] = predict_output(data_.outputs[static_cast<size_t>(d)], o, workspace,
                          workspace.max_activation[d], nullptr) *
           o.norm_out[d];
  }
}

void Lwpr::predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
                   Eigen::Ref<Eigen::VectorXd> confidence,
                   LwprWorkspace& workspace) const noexcept {
  const LwprOptions& o = data_.options;
  workspace.xn = x.cwiseQuotient(o.norm_in);
  for (int d = 0; d < data_.n_out; ++d) {
    double conf = 0.0;
    y[d] = predict_output(data_.outputs[static_cast<size_t>(d)], o, workspace,
                          workspace.max_activation[d], &conf) *
           o.norm_out[d];
    confidence[d] = conf * o.norm_out[d];
  }
}

Eigen::VectorXd Lwpr::predict(const Eigen::VectorXd& x) const {
  if (x.size() != data_.n_in) {
    throw Error("Lwpr::predict: x has " + std::to_string(x.size()) +
                    " entries, expected the input dimension " + std::to_string(data_.n_in),
                ErrorKind::argument);
  }
  if (!x.allFinite()) throw Error("Lwpr::predict: x has a non-finite entry", ErrorKind::argument);
  LwprWorkspace ws = make_workspace();
  Eigen::VectorXd y(data_.n_out);
  predict(x, y, ws);
  return y;
}

std::pair<Lwpr, LwprFitReport> fit_lwpr(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                                        int passes, const LwprOptions& options,
                                        const LwprProgress& progress) {
  check_data(X, Y, "fit_lwpr");
  if (passes < 1) {
    throw Error("fit_lwpr: passes = " + std::to_string(passes) + ", expected >= 1",
                ErrorKind::argument);
  }
  Lwpr model(static_cast<int>(X.rows()), static_cast<int>(Y.rows()), options);
  LwprFitReport report;
  std::mt19937_64 rng(options.seed);
  const auto N = static_cast<uint64_t>(X.cols());
  std::vector<Eigen::Index> order(N);
  for (uint64_t i = 0; i < N; ++i) order[i] = static_cast<Eigen::Index>(i);
  Eigen::VectorXd x(X.rows()), y(Y.rows());
  for (int pass = 1; pass <= passes; ++pass) {
    for (uint64_t i = N - 1; i > 0; --i) std::swap(order[i], order[uniform_index(rng, i + 1)]);
    for (const Eigen::Index i : order) {
      x = X.col(i);
      y = Y.col(i);
      model.update(x, y);
    }
    const double nmse = training_nmse(model, X, Y);
    report.nmse.push_back(nmse);
    report.passes = pass;
    if (progress) progress(pass, nmse);
  }
  for (int d = 0; d < model.n_out(); ++d) {
    report.num_receptive_fields.push_back(model.num_receptive_fields(d));
  }
  return {std::move(model), std::move(report)};
}

int lwpr_field_count(const Lwpr& model) {
  int count = 0;
  for (int d = 0; d < model.n_out(); ++d) count = std::max(count, model.num_receptive_fields(d));
  return count;
}

LwprFieldCountFit fit_lwpr_with_field_count(
    const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, int target_count, int passes,
    const LwprOptions& options, int max_fits,
    const std::function<void(int, int, double, int)>& on_fit) {
  if (target_count < 1) {
    throw Error("fit_lwpr_with_field_count: target_count = " + std::to_string(target_count) +
                    ", expected >= 1",
                ErrorKind::argument);
  }
  if (max_fits < 1) {
    throw Error(
        "fit_lwpr_with_field_count: max_fits = " + std::to_string(max_fits) + ", expected >= 1",
        ErrorKind::argument);
  }
  validate(options, static_cast<int>(X.rows()), static_cast<int>(Y.rows()));
  std::vector<double> tried_w;
  std::vector<int> tried_counts;
  std::optional<std::pair<Lwpr, LwprFitReport>> best;
  double best_w = options.w_gen;
  int best_gap = std::numeric_limits<int>::max();

  // Returns the field count at w_gen and keeps the closest fit.
  auto attempt = [&](double w_gen) {
    LwprOptions o = options;
    o.w_gen = w_gen;
    auto fit = fit_lwpr(X, Y, passes, o);
    const int count = lwpr_field_count(fit.first);
    tried_w.push_back(w_gen);
    tried_counts.push_back(count);
    if (on_fit) on_fit(static_cast<int>(tried_w.size()), max_fits, w_gen, count);
    const int gap = std::abs(count - target_count);
    if (gap < best_gap) {
      best_gap = gap;
      best_w = w_gen;
      best.emplace(std::move(fit));
    }
    return count;
  };

  // Bisection on w_gen. Its upper limit is w_prune (exclusive: w_gen < w_prune is required,
  // and w_prune <= 1); the lower one is 0 (exclusive). The count grows with w_gen.
  double lo = 0.0, hi = options.w_prune;
  int count = attempt(options.w_gen);
  if (count < target_count) {
    lo = options.w_gen;
  } else {
    hi = options.w_gen;
  }
  for (int fit = 1; fit < max_fits && best_gap > 0; ++fit) {
    const double w = 0.5 * (lo + hi);
    count = attempt(w);
    if (count < target_count) {
      lo = w;
    } else {
      hi = w;
    }
  }
  return LwprFieldCountFit{std::move(best->first), std::move(best->second), best_w,
                           std::move(tried_w), std::move(tried_counts)};
}

}  // namespace mimic::math
