// Locally Weighted Projection Regression (LWPR; Vijayakumar, D'Souza & Schaal, "Incremental
// Online Learning in High Dimensions", Neural Computation 17, 2005): the LWPR baseline of
// Sec. III-B. Section names below refer to that paper; the algorithm facts and the safety
// heuristics follow the reference library lwpr (Klanke, Vijayakumar & Schaal), whose
// defaults LwprOptions carries.
//
// The model is a set of receptive fields (lwpr_receptive_field.hpp), each a Gaussian
// activation w_k(x) = exp(-½ (x - c_k)ᵀ D_k (x - c_k)) with its own learned metric D_k = M_kᵀM_k
// and a local linear model fitted by incremental PLS. The prediction blends them:
//     ŷ(x) = Σ_k w_k(x) ŷ_k(x) / Σ_k w_k(x)   over the trustworthy fields with w_k > cutoff.
//
// Multi-output: y ∈ R^m is learned as m independent sub-models, one set of receptive fields
// per output dimension (the reference library's design, not the paper's shared multi-output
// PLS), so each output gets the field sizes and the number of fields it needs; the field counts
// of the outputs may therefore differ.
//
// One update (update(x, y)), per output dimension, as in the library:
//  - every field with activation w > update_cutoff (0.001) is updated (means, PLS regression,
//    one distance-metric gradient step, projection test, counts; see the field header);
//  - if no field has activation above w_gen, a new field is created at x (with init_D, or with
//    the metric of the most active field when that one is trustworthy and active above
//    0.1 w_gen, as the library does);
//  - otherwise, if the two most active fields both exceed w_prune, the one with the larger
//    trace of D (the narrower one) is removed. Documented choice: the paper says to prune the
//    field with the larger D without saying how "larger" is measured; the library's Matlab
//    code compares traces and prunes the larger, its C code (with a "logic was reversed --
//    check" note) the smaller. We follow the Matlab code and the paper. On a tie the less
//    active one is removed. As w_prune > w_gen, creating and pruning never happen together.
//
// Far from every field (no trustworthy field above predict_cutoff) the prediction is 0 (in
// the original units, the library's choice: there is no global mean to fall back on in a
// purely local model), the confidence bound is +inf and the max activation tells the caller.
//
// Distances live in the normalised input space x ./ norm_in; outputs are learned as
// y ./ norm_out. Everything that predicts is const, noexcept and allocation-free given a
// workspace from make_workspace(); training allocates.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/math/lwpr_options.hpp"
#include "core/math/lwpr_receptive_field.hpp"

namespace mimic::math {

/// The receptive fields of one output dimension.
struct LwprSubModel {
  std::vector<LwprReceptiveField> fields;
  int n_pruned = 0;  ///< how many fields have been pruned so far
};

/// Everything a trained model is: save it (e.g. as JSON, doubles written with 17 significant
/// digits) and construct Lwpr from it again to reproduce the predictions bit for bit (and
/// continue training identically).
struct LwprModelData {
  int n_in = 0;
  int n_out = 0;
  /// The options, with norm_in (n_in) and norm_out (n_out) filled in.
  LwprOptions options;
  std::vector<LwprSubModel> outputs;  ///< n_out sub-models
  int64_t n_updates = 0;              ///< training samples seen
};

/// Preallocated buffers of Lwpr::predict (make_workspace()). Sized by the model's dimensions
/// only, so it stays valid while the model trains and its fields come and go.
struct LwprWorkspace {
  Eigen::VectorXd xn, dx, xres, s;  ///< n_in each
  Eigen::VectorXd max_activation;   ///< n_out: the last prediction's max activation per output
};

class Lwpr {
 public:
  /// An empty model (no field yet) for n_in inputs and n_out outputs. Throws mimic::Error
  /// (argument) for invalid options (validate).
  Lwpr(int n_in, int n_out, const LwprOptions& options = {});
  /// A model from saved data. Throws mimic::Error (argument) if the options are invalid or a
  /// field is inconsistent (sizes, non-finite entries); the message names the field.
  explicit Lwpr(LwprModelData data);

  int n_in() const noexcept { return data_.n_in; }
  int n_out() const noexcept { return data_.n_out; }
  const LwprOptions& options() const noexcept { return data_.options; }
  const LwprModelData& data() const noexcept { return data_; }
  /// Number of receptive fields of output dimension `output`. Throws for a bad index.
  int num_receptive_fields(int output = 0) const;
  /// The fields of output dimension `output` (centres, metrics, regression parameters, all in
  /// normalised units). Throws for a bad index.
  const std::vector<LwprReceptiveField>& receptive_fields(int output = 0) const;

  /// One incremental training step on (x, y); x: n_in, y: n_out (original units). Returns the
  /// model's prediction of y made during the update (the blend of the updated trustworthy
  /// fields, before any field is added or pruned; 0 where there is none), for tracking the
  /// training error. Throws mimic::Error (argument) for a size mismatch or non-finite values.
  Eigen::VectorXd update(const Eigen::VectorXd& x, const Eigen::VectorXd& y);

  /// Buffers for predict, sized for this model.
  LwprWorkspace make_workspace() const;

  /// Real-time prediction: y (n_out) = Σ w_k ŷ_k / Σ w_k over the trustworthy fields with
  /// activation above predict_cutoff, 0 where there is none; workspace.max_activation gets
  /// the largest activation per output (a confidence in [0, 1]). x: n_in. Does not allocate.
  /// Preconditions (not checked in release builds): sizes as stated, workspace from
  /// make_workspace() of a model with the same dimensions.
  void predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
               LwprWorkspace& workspace) const noexcept;
  /// As predict, and confidence (n_out) gets the library's confidence bound: the standard
  /// deviation of the blended prediction,
  ///   sqrt(|Σ w_k σ_k² + Σ w_k ŷ_k² - (Σ w_k) ŷ²|) / Σ w_k,
  ///   σ_k² = Σe_cv²/(Σw - SSp) (1 + w_k Σ_r s_r²/SSs2_r),
  /// in output units; +inf where no field contributes. Does not allocate.
  void predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> y,
               Eigen::Ref<Eigen::VectorXd> confidence, LwprWorkspace& workspace) const noexcept;
  /// Convenience (allocates): checks x and returns the prediction. Throws mimic::Error
  /// (argument) for a wrong input dimension or non-finite x.
  Eigen::VectorXd predict(const Eigen::VectorXd& x) const;

 private:
  void validate_data() const;
  double update_output(int d, const Eigen::VectorXd& xn, double yn);

  LwprModelData data_;
  Eigen::MatrixXd init_D_, init_M_;  // resolved initial metric
  detail::LwprUpdateScratch scratch_;
  Eigen::VectorXd xn_;
};

/// What a batch fit did. nmse[p] is the normalised MSE on the training data after pass p + 1
/// (mean over the outputs of MSE_d / var(Y_d); an output of zero variance contributes its MSE).
struct LwprFitReport {
  int passes = 0;
  std::vector<double> nmse;
  std::vector<int> num_receptive_fields;  ///< per output, at the end
};

/// Called after every pass with (pass, 1-based; nmse on the training data). Off the real-time
/// path; may throw (the exception propagates out of the fit).
using LwprProgress = std::function<void(int pass, double nmse)>;

/// Batch training: `passes` passes over the columns of X (n x N) and Y (m x N), each in a fresh
/// shuffled order drawn from std::mt19937_64(options.seed) (Fisher-Yates on the raw 64-bit
/// output, so the order is the same with every standard library). Throws mimic::Error
/// (argument) for bad options, passes < 1, empty, mismatched or non-finite data.
std::pair<Lwpr, LwprFitReport> fit_lwpr(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                                        int passes, const LwprOptions& options,
                                        const LwprProgress& progress = {});

/// The field count that fit_lwpr_with_field_count matches: the largest number of fields over
/// the output dimensions (with one output, simply the number of fields).
int lwpr_field_count(const Lwpr& model);

struct LwprFieldCountFit {
  Lwpr model;
  LwprFitReport report;
  double w_gen = 0.0;               ///< the w_gen of the returned model
  std::vector<double> tried_w_gen;  ///< every w_gen fitted, in order
  std::vector<int> tried_counts;    ///< lwpr_field_count of each
};

/// Fits with w_gen adjusted until lwpr_field_count matches target_count, as in Calinon et al.
/// ("w_gen has been gradually increased until the number of receptive fields matches the
/// desired number of states"). A larger w_gen creates more fields, so starting from
/// options.w_gen: if there are too few fields w_gen is raised, bisecting in (w_gen, w_prune);
/// if there are too many it is lowered, bisecting in (0, w_gen) (the paper only raises it; we
/// also lower it so that targets below the count at the given w_gen can be met). At most
/// max_fits fits; stops on an exact match, otherwise returns the closest (first found on ties).
/// The count is not strictly monotone in w_gen, so an exact match is not guaranteed.
/// on_fit(fit, max_fits, w_gen, count) is called after every fit (progress; may be empty).
/// Throws as fit_lwpr, and for target_count < 1 or max_fits < 1.
LwprFieldCountFit fit_lwpr_with_field_count(
    const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, int target_count, int passes,
    const LwprOptions& options, int max_fits = 16,
    const std::function<void(int, int, double, int)>& on_fit = {});

}  // namespace mimic::math
