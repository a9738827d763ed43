// mimic beside the peers a user would pick instead (issue 13, item 1), in one run on the same
// generated data: 3 VITE demonstrations of 201 samples, D = 7 ([x; ẋ]: d = 14), K = 4.
//
//   GMM EM, one iteration     mimic's fit_gmm      scikit-learn GaussianMixture, OpenCV cv::ml::EM
//   GMM/HMM learning          mimic's hmm (Baum-Welch, to convergence, through the ABI)
//                             beside GaussianMixture to its own convergence (EM only)
//   GMR query ẋ(x), Eq. (1)   mimic's Gmr           numpy, on the mixture scikit-learn fitted
//   M5, hmm + adaptive_pd     through the ABI       (the numpy query is the peer's nearest)
//
// Every figure is the median of --repeats runs; an EM iteration is (fit of 21 iterations - fit
// of 1) / 20, so the initialisation cancels out. Peers that are absent (no python3-sklearn, no
// libopencv-ml-dev at configure time) are skipped with a message. Prints a Markdown table
// (the README's speed section) and, with --json FILE, the figures as JSON. Exit code 1 if a
// mimic figure's own check failed (a fit of the wrong size, a failing step).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/data/vite.hpp"
#include "core/math/forward_variable.hpp"
#include "core/math/gmm.hpp"
#include "core/math/gmr.hpp"
#include "peers_opencv.hpp"
#include "step_loop.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int g_failed = 0;

void check(bool ok, const std::string& what) {
  if (ok) return;
  ++g_failed;
  std::fprintf(stderr, "check failed: %s\n", what.c_str());
}

double seconds(const std::function<void()>& fn) {
  const auto t0 = Clock::now();
  fn();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double median_of(int repeats, const std::function<double()>& one) {
  std::vector<double> v;
  for (int r = 0; r < repeats; ++r) v.push_back(one());
  return median(v);
}

/// [x; ẋ] of every sample, d x N.
Eigen::MatrixXd joint_data(const mimic::DemoSet& demos) {
  Eigen::Index N = 0;
  for (const auto& d : demos.demos) N += d.length();
  const int D = demos.dim();
  Eigen::MatrixXd out(2 * D, N);
  Eigen::Index n = 0;
  for (const auto& d : demos.demos) {
    out.block(0, n, D, d.length()) = d.position;
    out.block(D, n, D, d.length()) = d.velocity;
    n += d.length();
  }
  return out;
}

mimic::math::EmOptions em_options(int K, int iterations) {
  mimic::math::EmOptions o;
  o.num_states = K;
  o.max_iterations = iterations;
  o.min_iterations = iterations;  // the convergence test never stops it early
  o.tolerance = 0.0;
  return o;
}

struct Row {
  std::string figure;
  double mimic = NAN;
  std::string peer;
  double peer_seconds = NAN;
};

std::string time_text(double s) {
  char b[64];
  if (!std::isfinite(s)) return "–";
  if (s < 1e-3)
    std::snprintf(b, sizeof b, "%.3g µs", s * 1e6);
  else if (s < 1)
    std::snprintf(b, sizeof b, "%.3g ms", s * 1e3);
  else
    std::snprintf(b, sizeof b, "%.3g s", s);
  return b;
}

/// The scikit-learn and numpy figures (peers/sklearn_peer.py), or why there are none.
std::optional<nlohmann::json> sklearn_figures(const Eigen::MatrixXd& data, int K, int repeats,
                                              std::string& why_not) {
  const fs::path csv =
      fs::temp_directory_path() / ("mimic_peers_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(csv);
    out.precision(17);
    for (Eigen::Index n = 0; n < data.cols(); ++n)
      for (Eigen::Index r = 0; r < data.rows(); ++r)
        out << data(r, n) << (r + 1 < data.rows() ? ',' : '\n');
  }
  // Debian's python3, where python3-sklearn installs (a python3 earlier on the PATH, pyenv's
  // say, may not have it). One thread, as mimic's fit: the BLAS behind numpy would otherwise
  // use both cores.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 " +
                              python + " '" + std::string(MIMIC_PEER_SCRIPT) + "' '" +
                              csv.string() + "' " + std::to_string(K) + " " +
                              std::to_string(repeats) + " 2>&1";
  std::string output;
  int status = -1;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, p)) output += buffer;
    status = ::pclose(p);
  }
  fs::remove(csv);
  if (status != 0) {
    why_not = output.empty() ? "python3 did not run" : output;
    while (!why_not.empty() && why_not.back() == '\n') why_not.pop_back();
    return std::nullopt;
  }
  try {
    // The figures are its last line (warnings may come before).
    std::string last = output;
    while (!last.empty() && last.back() == '\n') last.pop_back();
    return nlohmann::json::parse(
        last.substr(last.rfind('\n') == std::string::npos ? 0 : last.rfind('\n') + 1));
  } catch (const std::exception& e) {
    why_not = std::string("its output was not JSON: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 7;
  std::string json_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--json" && i + 1 < argc) {
      json_path = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--repeats N] [--json FILE]\n", argv[0]);
      return 2;
    }
  }
  constexpr int K = 4, D = 7;
  mimic::ViteOptions vo;
  vo.dims = D;
  vo.demos = 3;
  const mimic::DemoSet demos = mimic::generate_vite(vo);
  const Eigen::MatrixXd data = joint_data(demos);  // 14 x 603
  std::vector<Row> rows;

  // GMM EM, one iteration.
  const double em_iteration = median_of(repeats, [&] {
    const double one = seconds([&] { mimic::math::fit_gmm(data, em_options(K, 1)); });
    std::pair<mimic::math::Gmm, mimic::math::FitReport> fit;
    const double many = seconds([&] { fit = mimic::math::fit_gmm(data, em_options(K, 21)); });
    check(fit.second.iterations == 21,
          "fit_gmm ran " + std::to_string(fit.second.iterations) + " iterations, not 21");
    return std::max(many - one, 0.0) / 20;
  });
  // Learning to convergence: the hmm encoder through the ABI (Baum-Welch, the paper's model).
  mimic::EncoderHandle hmm(mimic::bench::build_plugins().find(MIMIC_KIND_ENCODER, "hmm"),
                           "num_states = 4");
  const double hmm_learning = median_of(repeats, [&] { return seconds([&] { hmm.fit(demos); }); });
  check(hmm.info().num_components == K && hmm.info().dim == D, "hmm fit has the wrong size");
  // GMR query ẋ(x) on mimic's fitted mixture: densities, weights, Eq. (1).
  const auto gmm = mimic::math::fit_gmm(data, em_options(K, 50)).first;
  std::vector<int> in(D), out(D);
  for (int d = 0; d < D; ++d)
    in[static_cast<std::size_t>(d)] = d, out[static_cast<std::size_t>(d)] = D + d;
  const mimic::math::Gmr gmr(gmm.components, in, out);
  mimic::math::GmrWorkspace ws = gmr.make_workspace();
  Eigen::VectorXd log_b(K), h(K), v(D), log_priors = gmm.priors.array().log();
  double sink = 0;
  const double gmr_query = median_of(repeats, [&] {
    return seconds([&] {
             for (Eigen::Index n = 0; n < data.cols(); ++n) {
               const auto x = data.col(n).head(D);
               gmr.input_log_densities(x, log_b, ws);
               mimic::math::spatial_weights(log_priors, log_b, h);
               gmr.predict(x, h, v, nullptr, ws);
               sink += v(0);
             }
           }) /
           static_cast<double>(data.cols());
  });
  check(std::isfinite(sink), "the GMR queries gave a non-finite velocity");
  // M5 through the ABI.
  mimic::bench::StepLoop loop("hmm", "num_states = 4", "", demos, K);
  const double step = median_of(repeats, [&] {
    constexpr int kSteps = 20000;
    return seconds([&] {
             for (int s = 0; s < kSteps; ++s) loop.step();
           }) /
           kSteps;
  });
  check(loop.failure().empty(), loop.failure());

  // The peers.
  std::string why_not;
  const auto sk = sklearn_figures(data, K, repeats, why_not);
  if (!sk) std::printf("scikit-learn / numpy: skipped (%s)\n", why_not.c_str());
  auto peer = [&](const char* key) { return sk ? (*sk)[key].get<double>() : NAN; };
  const std::string sk_name =
      sk ? "scikit-learn " + (*sk)["versions"]["sklearn"].get<std::string>() : "scikit-learn";
  const std::string np_name =
      sk ? "numpy " + (*sk)["versions"]["numpy"].get<std::string>() : "numpy";
  rows.push_back({"GMM EM, one iteration (N = 603, d = 14, K = 4, full covariances)", em_iteration,
                  sk_name + " `GaussianMixture`", peer("gmm_iteration_s")});
  const mimic::bench::OpenCvEm cv = mimic::bench::opencv_em();
  if (cv.available) {
    const double cv_iteration = median_of(repeats, [&] {
      const double one = mimic::bench::opencv_em_seconds(data, K, 1);
      const double many = mimic::bench::opencv_em_seconds(data, K, 21);
      return std::max(many - one, 0.0) / 20;
    });
    rows.push_back({"GMM EM, one iteration (same)", em_iteration,
                    "OpenCV " + cv.version + " `cv::ml::EM`", cv_iteration});
  } else {
    std::printf("OpenCV cv::ml::EM: skipped (%s)\n", cv.why_not.c_str());
  }
  rows.push_back({"learning to convergence: mimic `hmm` (Baum-Welch) vs. GMM EM (tol 1e-3, " +
                      (sk ? std::to_string((*sk)["gmm_converged_iterations"].get<int>()) : "?") +
                      " iterations)",
                  hmm_learning, sk_name + " `GaussianMixture`", peer("gmm_converged_s")});
  rows.push_back(
      {"GMR query ẋ(x), Eq. (1), K = 4, D = 7", gmr_query, np_name + " GMR", peer("gmr_query_s")});
  rows.push_back({"M5: `hmm` + `adaptive_pd` step through the ABI, K = 4, D = 7", step,
                  np_name + " GMR query", peer("gmr_query_s")});

  std::printf("\n| figure | mimic | peer | peer's time | peer / mimic |\n|---|---|---|---|---|\n");
  nlohmann::json j = nlohmann::json::array();
  for (const Row& r : rows) {
    const double ratio = r.peer_seconds / r.mimic;
    char ratio_text[32] = "–";
    if (std::isfinite(ratio)) std::snprintf(ratio_text, sizeof ratio_text, "%.2fx", ratio);
    std::printf("| %s | %s | %s | %s | %s |\n", r.figure.c_str(), time_text(r.mimic).c_str(),
                r.peer.c_str(), time_text(r.peer_seconds).c_str(), ratio_text);
    j.push_back({{"figure", r.figure},
                 {"mimic_s", r.mimic},
                 {"peer", r.peer},
                 {"peer_s", std::isfinite(r.peer_seconds) ? nlohmann::json(r.peer_seconds)
                                                          : nlohmann::json()}});
  }
  std::printf("\nmedians of %d runs each\n", repeats);
  if (!json_path.empty()) std::ofstream(json_path) << j.dump(2) << "\n";
  if (g_failed > 0) std::fprintf(stderr, "%d check(s) failed\n", g_failed);
  return g_failed > 0 ? 1 : 0;
}
