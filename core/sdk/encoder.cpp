#include "core/sdk/encoder.hpp"

#include <string>

namespace mimic::sdk {

Demonstration to_demonstration(const mimic_demo& d, int dim, const std::string& label) {
  if (d.struct_size < sizeof(mimic_demo))
    throw Error(label + ": struct_size " + std::to_string(d.struct_size) +
                " is smaller than ABI 2.0's mimic_demo");
  if (dim <= 0) throw Error(label + ": dimension " + std::to_string(dim));
  if (d.length < 0 || (d.length > 0 && (!d.t || !d.position || !d.velocity)))
    throw Error(label + " has null arrays");
  Demonstration demo;
  demo.t = Eigen::Map<const Eigen::VectorXd>(d.t, d.length);
  demo.position = Eigen::Map<const Eigen::MatrixXd>(d.position, dim, d.length);
  demo.velocity = Eigen::Map<const Eigen::MatrixXd>(d.velocity, dim, d.length);
  demo.label = label;
  return demo;
}

DemoSet to_demo_set(const mimic_demo_set& view) {
  if (view.struct_size < sizeof(mimic_demo_set))
    throw Error("demonstration set: struct_size smaller than ABI 2.0's mimic_demo_set");
  if (view.dim <= 0) throw Error("demonstration set has dimension " + std::to_string(view.dim));
  if (view.count < 0 || (view.count > 0 && !view.demos))
    throw Error("demonstration set has no demonstrations array");
  if (view.count > 0 && view.demo_stride < static_cast<int64_t>(sizeof(mimic_demo)))
    throw Error("demonstration set: demo_stride " + std::to_string(view.demo_stride) +
                " is smaller than ABI 2.0's mimic_demo");
  DemoSet set;
  set.source = "host";
  for (int64_t m = 0; m < view.count; ++m)
    set.demos.push_back(to_demonstration(*MIMIC_DEMO_AT(&view, m), view.dim,
                                         "demonstration " + std::to_string(m + 1)));
  return set;
}

std::vector<Frame> to_frames(const mimic_frame_set& set, const std::string& label) {
  if (set.struct_size < sizeof(mimic_frame_set))
    throw Error(label + ": frame set smaller than ABI 2.0's mimic_frame_set");
  if (set.count < 1 || !set.frames) throw Error(label + ": no frames");
  if (set.frame_stride < static_cast<int64_t>(sizeof(mimic_frame)))
    throw Error(label + ": frame_stride is smaller than ABI 2.0's mimic_frame");
  std::vector<Frame> out;
  for (int32_t j = 0; j < set.count; ++j) {
    const mimic_frame& f = *MIMIC_FRAME_AT(&set, j);
    const std::string at = label + ": frame " + std::to_string(j + 1);
    if (f.struct_size < sizeof(mimic_frame)) throw Error(at + ": struct_size too small");
    if (f.dim < 1 || !f.A || !f.b) throw Error(at + ": no A or b");
    Frame frame{Eigen::Map<const Eigen::MatrixXd>(f.A, f.dim, f.dim),
                Eigen::Map<const Eigen::VectorXd>(f.b, f.dim)};
    if (!frame.A.allFinite() || !frame.b.allFinite()) throw Error(at + ": not finite");
    out.push_back(std::move(frame));
  }
  return out;
}

namespace {
void write_matrix(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, double* out,
                  const char* what) {
  if (!out) return;
  if (m.rows() != rows || m.cols() != cols)
    throw Error(std::string("state_space: ") + what + " has the wrong size", ErrorKind::internal);
  Eigen::Map<Eigen::MatrixXd>(out, rows, cols) = m;
}
}  // namespace

void write_linear_state(const LinearState& s, mimic_linear_state& out) {
  if (out.struct_size < sizeof(mimic_linear_state))
    throw Error("state_space: struct_size smaller than ABI 2.0's mimic_linear_state");
  const Eigen::Index D = s.A.rows();
  if (out.dim != D)
    throw Error("state_space: buffers of dimension " + std::to_string(out.dim) +
                " for a model of D = " + std::to_string(D));
  out.weight = s.weight;
  write_matrix(s.mean, 2 * D, 1, out.mean, "mean");
  write_matrix(s.covariance, 2 * D, 2 * D, out.covariance, "covariance");
  write_matrix(s.A, D, D, out.A, "A");
  write_matrix(s.b, D, 1, out.b, "b");
  write_matrix(s.P, D, D, out.P, "P");
  write_matrix(s.Q, D, D, out.Q, "Q");
  write_matrix(s.r, D, 1, out.r, "r");
}

}  // namespace mimic::sdk
