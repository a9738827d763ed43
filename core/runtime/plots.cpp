#include "core/runtime/plots.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "core/common/atomic_file.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Points of the 1-σ ellipse of a 2-D covariance around mean.
void ellipse(std::ostream& out, const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Matrix2d scale =
      es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  for (int k = 0; k <= 64; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 64.0;
    const Eigen::Vector2d p = mean + scale * Eigen::Vector2d(std::cos(a), std::sin(a));
    out << p(0) << ' ' << p(1) << '\n';
  }
  out << '\n';
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string gnuplot_text(const std::string& s) {
  std::string q;
  for (const char c : s)
    q += c == '\'' ? std::string("''") : c == '\n' || c == '\r' ? " " : std::string(1, c);
  return q;
}

bool render_gnuplot(const fs::path& dir, const std::string& name) {
  const std::string cmd = "cd " + shell_quote(dir.string()) + " && gnuplot " +
                          shell_quote(name + ".gp") + " >/dev/null 2>" + shell_quote(name + ".log");
  if (std::system(cmd.c_str()) != 0) {
    spdlog::warn("gnuplot failed on {}; see {}", (dir / (name + ".gp")).string(),
                 (dir / (name + ".log")).string());
    std::error_code ec;
    std::filesystem::remove(dir / (name + ".png.tmp"), ec);
    return false;
  }
  std::error_code ec;
  fs::rename(dir / (name + ".png.tmp"), dir / (name + ".png"), ec);
  fs::remove(dir / (name + ".log"), ec);
  return !ec;
}

void write_run_plots(const fs::path& run_dir, const DemoSet& demos,
                     const std::vector<Attempt>& attempts, const std::string& inspect_json,
                     const std::string& title, const FieldFn& field_velocity) {
  const fs::path dir = run_dir / "plots";
  std::error_code ec;
  fs::create_directories(dir, ec);
  const int D = demos.dim();
  const bool planar = D >= 2;

  // Data: demos (one block each), reproductions (one block each), ellipses.
  write_file_atomically(dir / "trajectories.dat", [&](std::ostream& out) {
    out << "# index 0: demonstrations (t x1 x2), index 1: reproductions from the "
           "demonstrations' starts, index 2: 1-sigma ellipses, index 3: reproductions from other "
           "starts\n";
    for (const auto& d : demos.demos) {
      for (Eigen::Index k = 0; k < d.length(); ++k)
        out << d.t(k) << ' ' << d.position(0, k) << ' ' << (planar ? d.position(1, k) : 0.0)
            << '\n';
      out << '\n';
    }
    out << '\n';
    auto attempts_block = [&](bool from_demo) {
      bool any = false;
      for (const auto& a : attempts) {
        // An attempt stopped before its first step has nothing to draw (and a lone blank line
        // would end gnuplot's data set early).
        if ((a.start.demo >= 0) != from_demo || a.t.size() == 0) continue;
        any = true;
        for (Eigen::Index k = 0; k < a.t.size(); ++k)
          out << a.t(k) << ' ' << a.position(0, k) << ' ' << (planar ? a.position(1, k) : 0.0)
              << '\n';
        out << '\n';
      }
      if (!any) out << "nan nan nan\n\n";
      out << '\n';
    };
    attempts_block(true);
    bool any = false;
    if (planar) {
      const auto j = nlohmann::json::parse(inspect_json, nullptr, false);
      if (j.is_object() && j.contains("gaussians"))
        for (const auto& g : j["gaussians"]) {
          Eigen::Vector2d mu(g["mean"][0].get<double>(), g["mean"][1].get<double>());
          Eigen::Matrix2d cov;
          for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c) cov(r, c) = g["covariance"][r][c].get<double>();
          ellipse(out, mu, cov);
          any = true;
        }
    }
    if (!any) out << "nan nan\n";
    out << "\n\n";
    attempts_block(false);
  });
  const std::string quoted_title = gnuplot_text(title);
  std::ostringstream gp;
  gp << "# Demonstrations (grey), reproductions from the demonstrations' starts (blue) and from "
        "other starts (orange), dots = starts, the Gaussians' 1-sigma ellipses (green).\n"
     << "set terminal pngcairo size 900,700 noenhanced\nset output 'trajectories.png.tmp'\n"
     << "set title '" << quoted_title << "'\n"
     << "set key outside bottom center horizontal\nset grid\n";
  if (planar) {
    gp << "set size ratio -1\nset xlabel 'x1" << (D > 2 ? " (of " + std::to_string(D) + ")" : "")
       << "'\nset ylabel 'x2'\n"
       << "plot 'trajectories.dat' index 0 using 2:3 with lines lc rgb '#aaaaaa' lw 2 title "
          "'demonstrations', \\\n"
       << "     '' index 2 using 1:2 with lines lc rgb '#2a9d8f' lw 1.5 title "
          "'states, 1-sigma', \\\n"
       << "     '' index 1 using 2:3 with lines lc rgb '#1f77b4' lw 2.5 title "
          "'from the demonstrations'' starts', \\\n"
       << "     '' index 3 using 2:3 with lines lc rgb '#e07b00' lw 2.5 title "
          "'from another start', \\\n"
       << "     '' index 1 every ::0::0 using 2:3 with points pt 7 ps 1.5 lc rgb 'black' title "
          "'starts', \\\n"
       << "     '' index 3 every ::0::0 using 2:3 with points pt 7 ps 1.5 lc rgb 'black' notitle\n";
  } else {
    gp << "set xlabel 't (s)'\nset ylabel 'x1'\n"
       << "plot 'trajectories.dat' index 0 using 1:2 with lines lc rgb '#aaaaaa' lw 2 title "
          "'demonstrations', \\\n"
       << "     '' index 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 title "
          "'from the demonstrations'' starts', \\\n"
       << "     '' index 3 using 1:2 with lines lc rgb '#e07b00' lw 2.5 title "
          "'from another start'\n";
  }
  write_file_atomically(dir / "trajectories.gp", gp.str());

  // κP(t), L(t) and h(t) of every attempt.
  write_file_atomically(dir / "gains.dat", [&](std::ostream& out) {
    out << "# t kp log_likelihood h1..hK, one block per attempt\n";
    for (const auto& a : attempts) {
      for (Eigen::Index k = 0; k < a.t.size(); ++k) {
        out << a.t(k) << ' ' << a.kp(k) << ' ' << a.log_likelihood(k);
        for (Eigen::Index i = 0; i < a.weights.rows(); ++i) out << ' ' << a.weights(i, k);
        out << '\n';
      }
      out << "\n\n";
    }
  });
  const Eigen::Index K = attempts.empty() ? 0 : attempts.front().weights.rows();
  std::ostringstream g2;
  g2 << "# Stiffness kP(t) (Eq. 4), log-likelihood L(t) and activation weights h(t), attempt 1.\n"
     << "set terminal pngcairo size 900,900 noenhanced\nset output 'gains.png.tmp'\n"
     << "set multiplot layout 3,1\nset grid\nset key off\n"
     << "set ylabel 'kP'\nplot 'gains.dat' index 0 using 1:2 with lines lw 2\n"
     << "set ylabel 'L(x)'\n";
  // An encoder without a log-likelihood (DMP's fixed gains) leaves L(t) all NaN.
  if (!attempts.empty() && attempts.front().log_likelihood.array().isFinite().any()) {
    g2 << "plot 'gains.dat' index 0 using 1:3 with lines lw 2\n";
  } else {
    g2 << "set label 1 'no log-likelihood from this encoder' at graph 0.35, 0.5\n"
       << "plot 0 with lines lc rgb '#cccccc'\nunset label 1\n";
  }
  g2 << "set ylabel 'h_i'\nset xlabel 't (s)'\nset yrange [0:1.05]\n";
  if (K > 0) {
    g2 << "plot for [i=4:" << K + 3 << "] 'gains.dat' index 0 using 1:i with lines lw 2\n";
  } else {
    g2 << "plot 0 with lines\n";
  }
  g2 << "unset multiplot\n";
  write_file_atomically(dir / "gains.gp", g2.str());

  // Vector field of the model's autonomous dynamics for D = 2, f(x) on a grid, as the encoder
  // computes it (mimic.encoder.state_space/1: for hmm, Eq. (2) with spatial weights; the
  // forward variable depends on the path, so a field can only show the spatial reading).
  bool field = false;
  if (D == 2) {
    if (field_velocity) {
      Eigen::MatrixXd all(2, 0);
      for (const auto& d : demos.demos) {
        all.conservativeResize(2, all.cols() + d.length());
        all.rightCols(d.length()) = d.position;
      }
      const Eigen::Vector2d lo = all.rowwise().minCoeff(), hi = all.rowwise().maxCoeff();
      const Eigen::Vector2d pad = 0.15 * (hi - lo);
      const int n = 25;
      const double arrow = 0.6 * (hi - lo).maxCoeff() / n;
      write_file_atomically(dir / "field.dat", [&](std::ostream& out) {
        out << "# x1 x2 dx1 dx2 (arrows scaled to a common length; speed in column 5)\n";
        Eigen::VectorXd x(2);
        for (int a = 0; a < n; ++a)
          for (int b = 0; b < n; ++b) {
            x << lo(0) - pad(0) + (hi(0) - lo(0) + 2 * pad(0)) * a / (n - 1),
                lo(1) - pad(1) + (hi(1) - lo(1) + 2 * pad(1)) * b / (n - 1);
            const Eigen::VectorXd v = field_velocity(x);  // the encoder's f(x), through the ABI
            const double speed = v.norm();
            if (!(speed > 0) || !std::isfinite(speed)) continue;
            out << x(0) << ' ' << x(1) << ' ' << arrow * v(0) / speed << ' ' << arrow * v(1) / speed
                << ' ' << speed << '\n';
          }
      });
      std::ostringstream g3;
      g3 << "# Vector field of the basic model, Eq. (2), spatial weights; demonstrations in grey.\n"
         << "set terminal pngcairo size 900,700 noenhanced\nset output 'field.png.tmp'\n"
         << "set key off\nset size ratio -1\nset xlabel 'x1'\nset ylabel 'x2'\n"
         << "plot 'field.dat' using 1:2:3:4 with vectors head size 0.008,20 lc rgb '#457b9d', \\\n"
         << "     'trajectories.dat' index 0 using 2:3 with lines lc rgb '#999999' lw 2\n";
      write_file_atomically(dir / "field.gp", g3.str());
      field = true;
    }
  }

  // Model selection: the BIC curve (Sec. V), when the encoder chose K by BIC.
  bool bic = false;
  {
    const auto j = nlohmann::json::parse(inspect_json, nullptr, false);
    if (j.is_object() && j.contains("bic") && j["bic"].is_array() && !j["bic"].empty()) {
      write_file_atomically(run_dir / "bic.csv", [&](std::ostream& out) {
        out.precision(17);
        out << "num_states,bic,log_likelihood,iterations\n";
        for (const auto& p : j["bic"])
          out << p.value("num_states", 0) << ',' << p.value("bic", 0.0) << ','
              << p.value("log_likelihood", 0.0) << ',' << p.value("iterations", 0) << '\n';
      });
      write_file_atomically(
          dir / "bic.gp",
          "# BIC = -2 LL + n_p ln N for each number of states; the lowest is kept.\n"
          "set terminal pngcairo size 700,500 noenhanced\nset output 'bic.png.tmp'\n"
          "set datafile separator ','\nset key off\nset grid\n"
          "set xlabel 'number of states K'\nset ylabel 'BIC'\n"
          "plot '../bic.csv' skip 1 using 1:2 with linespoints pt 7 lw 2\n");
      bic = true;
    }
  }

  if (!gnuplot_available()) {
    spdlog::warn("gnuplot not found: wrote the plot data and scripts to {} but no PNG",
                 dir.string());
    return;
  }
  render_gnuplot(dir, "trajectories");
  render_gnuplot(dir, "gains");
  if (field) render_gnuplot(dir, "field");
  if (bic) render_gnuplot(dir, "bic");
}

}  // namespace mimic
