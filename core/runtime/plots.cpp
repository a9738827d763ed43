#include "core/runtime/plots.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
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

std::string gnuplot_terminal(const std::string& name, int width, int height,
                             const std::string& font) {
  std::ostringstream s;
  const std::string f = font.empty() ? "" : " font '" + font + "'";
  s << "if (!exists(\"vector\")) vector = 0\n"
    << "if (vector) {\n  set terminal svg size " << width << "," << height << " noenhanced" << f
    << "\n  set output '" << name << ".svg.tmp'\n} else {\n  set terminal pngcairo size " << width
    << "," << height << " noenhanced" << f << "\n  set output '" << name << ".png.tmp'\n}\n";
  return s.str();
}

bool render_gnuplot(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  for (const char* ext : {"png", "svg"}) {
    const std::string vector = std::string(ext) == "svg" ? " -e 'vector=1'" : "";
    const std::string cmd = "cd " + shell_quote(dir.string()) + " && gnuplot" + vector + " " +
                            shell_quote(name + ".gp") + " >/dev/null 2>" +
                            shell_quote(name + ".log");
    const fs::path tmp = dir / (name + "." + ext + ".tmp");
    if (std::system(cmd.c_str()) != 0) {
      spdlog::warn("gnuplot failed on {}; see {}", (dir / (name + ".gp")).string(),
                   (dir / (name + ".log")).string());
      fs::remove(tmp, ec);
      return false;
    }
    fs::rename(tmp, dir / (name + "." + ext), ec);
    if (ec) return false;
  }
  fs::remove(dir / (name + ".log"), ec);
  return true;
}

namespace {

/// The pairs of dimensions a trajectory plot shows: (1, 2) for D = 2; for D > 2 every pair of
/// the first four (the plot says so), for D = 1 none (x1 against time).
std::vector<std::pair<int, int>> shown_pairs(int D) {
  std::vector<std::pair<int, int>> pairs;
  const int P = std::min(D, 4);
  for (int i = 0; i < P; ++i)
    for (int j = i + 1; j < P; ++j) pairs.emplace_back(i, j);
  return pairs;
}

/// "from the start of demonstration 2", "from the start of held-out demonstration 5" or
/// "from another start".
std::string attempt_name(const Attempt& a, std::size_t index) {
  std::string s = "attempt " + std::to_string(index + 1);
  if (a.start.demo < 0) return s + ", another start";
  return s + (a.start.held_out ? ", held-out demo " : ", demo ") + std::to_string(a.start.demo + 1);
}

/// Whether any kept sample of any attempt has a finite value in `values(a)`.
template <class F>
bool any_finite(const std::vector<Attempt>& attempts, F values) {
  for (const auto& a : attempts)
    if (values(a).size() > 0 && values(a).array().isFinite().any()) return true;
  return false;
}

}  // namespace

void write_run_plots(const fs::path& run_dir, const DemoSet& demos,
                     const std::vector<Attempt>& attempts, const std::string& inspect_json,
                     const std::string& title, const FieldFn& field_velocity,
                     const DemoSet& held_out) {
  const fs::path dir = run_dir / "plots";
  std::error_code ec;
  fs::create_directories(dir, ec);
  const int D = demos.dim();
  const auto pairs = shown_pairs(D);
  const double t_end = [&] {
    double t = 0.0;
    for (const auto& a : attempts)
      if (a.t.size() > 0) t = std::max(t, a.t(a.t.size() - 1));
    return t > 0.0 ? t : 1.0;
  }();

  // Data: demos (index 0), reproductions from the demonstrations' starts (1), from other starts
  // (2), each block t x1 .. xD; the Gaussians' 1-sigma ellipses, one index per pair shown.
  write_file_atomically(dir / "trajectories.dat", [&](std::ostream& out) {
    out << "# index 0: demonstrations, index 1: reproductions from the demonstrations' starts, "
           "index 2: reproductions from other starts, index 3: held-out demonstrations; columns "
           "t x1 .. x"
        << D << "\n";
    const auto row = [&](double t, const auto& x) {
      out << t;
      for (Eigen::Index d = 0; d < x.size(); ++d) out << ' ' << x(d);
      out << '\n';
    };
    for (const auto& d : demos.demos) {
      for (Eigen::Index k = 0; k < d.length(); ++k) row(d.t(k), d.position.col(k));
      out << '\n';
    }
    out << '\n';
    for (const bool from_demo : {true, false}) {
      bool any = false;
      for (const auto& a : attempts) {
        // An attempt stopped before its first step has nothing to draw (and a lone blank line
        // would end gnuplot's data set early).
        if ((a.start.demo >= 0) != from_demo || a.t.size() == 0) continue;
        any = true;
        for (Eigen::Index k = 0; k < a.t.size(); ++k) row(a.t(k), a.position.col(k));
        out << '\n';
      }
      if (!any) {  // an empty block keeps the indices: NaN rows gnuplot skips
        out << "nan";
        for (int d = 0; d < D; ++d) out << " nan";
        out << "\n\n";
      }
      out << '\n';
    }
    for (const auto& d : held_out.demos) {
      for (Eigen::Index k = 0; k < d.length(); ++k) row(d.t(k), d.position.col(k));
      out << '\n';
    }
    if (held_out.empty()) out << "nan\n";
  });
  const bool held = !held_out.empty();
  // Each state's centre in each pair shown, where its number is written (the states' key).
  std::vector<std::vector<Eigen::Vector2d>> centres(pairs.size());
  write_file_atomically(dir / "ellipses.dat", [&](std::ostream& out) {
    out << "# the Gaussians' 1-sigma ellipses in each pair of dimensions shown, one index per "
           "pair\n";
    const auto j = nlohmann::json::parse(inspect_json, nullptr, false);
    const bool has = j.is_object() && j.contains("gaussians") && j["gaussians"].is_array() &&
                     !j["gaussians"].empty();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [a, b] = pairs[k];
      bool any = false;
      if (has)
        for (const auto& g : j["gaussians"]) {
          if (!g.contains("mean") || !g.contains("covariance") ||
              static_cast<int>(g["mean"].size()) <= b)
            continue;
          const Eigen::Vector2d mu(g["mean"][a].get<double>(), g["mean"][b].get<double>());
          Eigen::Matrix2d cov;
          cov << g["covariance"][a][a].get<double>(), g["covariance"][a][b].get<double>(),
              g["covariance"][b][a].get<double>(), g["covariance"][b][b].get<double>();
          if (!mu.allFinite() || !cov.allFinite()) continue;
          ellipse(out, mu, cov);
          centres[k].push_back(mu);
          any = true;
        }
      if (!any) out << "nan nan\n";
      out << "\n\n";
    }
  });

  // The figure: one panel per pair (x1 against time for D = 1).
  const int panels = pairs.empty() ? 1 : static_cast<int>(pairs.size());
  const int cols = panels <= 1 ? 1 : 3;
  const int rows = (panels + cols - 1) / cols;
  std::ostringstream gp;
  gp << "# Demonstrations (grey), reproductions from the demonstrations' starts (blue) and from "
        "other starts (orange), dots = starts, the Gaussians' 1-sigma ellipses (green).\n"
     << gnuplot_terminal("trajectories", panels <= 1 ? 900 : 1500, panels <= 1 ? 760 : 560 * rows)
     << "set multiplot layout " << rows << "," << cols
     << (panels > 1 ? " margins 0.06,0.98,0.13,0.93 spacing 0.07,0.1" : "") << " title '"
     << gnuplot_text(title)
     << (D > 2 ? gnuplot_text(": pairs of x1..x" + std::to_string(std::min(D, 4)) + " of " +
                              std::to_string(D) + " dimensions")
               : std::string())
     << "'\n"
     << "set key outside bottom center horizontal\nset grid\n";
  if (panels > 1) {  // one legend for all the panels, in colour along the bottom
    gp << "set key off\n";
    std::vector<std::pair<const char*, const char*>> legend = {
        {"#888888", "demonstrations"},
        {"#2a9d8f", "states, 1-sigma (numbered)"},
        {"#1f77b4", "from the demonstrations' starts"},
        {"#e07b00", "from another start"},
        {"#000000", "dots: starts"}};
    if (held) legend.insert(legend.begin() + 1, {"#888888", "dashed: held-out demonstrations"});
    const double n = static_cast<double>(legend.size());
    for (std::size_t i = 0; i < legend.size(); ++i)
      gp << "set label " << 100 + i << " '" << gnuplot_text(legend[i].second) << "' at screen "
         << (static_cast<double>(i) + 0.5) / n << ",0.03 center textcolor rgb '" << legend[i].first
         << "'\n";
  }
  const auto column = [](int d) { return std::to_string(d + 2); };  // t is column 1
  if (pairs.empty()) {
    gp << "set xlabel 't (s)'\nset ylabel 'x1'\n"
       << "plot 'trajectories.dat' index 0 using 1:2 with lines lc rgb '#aaaaaa' lw 2 title "
          "'demonstrations', \\\n"
       << (held ? "     '' index 3 using 1:2 with lines lc rgb '#aaaaaa' lw 2 dt 2 title "
                  "'held-out demonstrations', \\\n"
                : "")
       << "     '' index 1 using 1:2 with lines lc rgb '#1f77b4' lw 2.5 title "
          "'from the demonstrations'' starts', \\\n"
       << "     '' index 2 using 1:2 with lines lc rgb '#e07b00' lw 2.5 title "
          "'from another start'\n";
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [a, b] = pairs[k];
    const std::string u = column(a) + ":" + column(b);
    for (std::size_t i = 0; i < centres[k].size(); ++i)  // state i's number at its centre
      gp << "set label " << i + 1 << " '" << i + 1 << "' at " << centres[k][i](0) << ","
         << centres[k][i](1) << " center front textcolor rgb '#1b6b61'\n";
    gp << "set size ratio -1\nset xlabel 'x" << a + 1 << "'\nset ylabel 'x" << b + 1 << "'\n"
       << "plot 'trajectories.dat' index 0 using " << u
       << " with lines lc rgb '#aaaaaa' lw 2 title 'demonstrations', \\\n"
       << (held ? "     '' index 3 using " + u +
                      " with lines lc rgb '#aaaaaa' lw 2 dt 2 title 'held-out demonstrations', "
                      "\\\n"
                : std::string())
       << "     'ellipses.dat' index " << k
       << " using 1:2 with lines lc rgb '#2a9d8f' lw 1.5 title 'states, 1-sigma (numbered)', \\\n"
       << "     'trajectories.dat' index 1 using " << u
       << " with lines lc rgb '#1f77b4' lw 2.5 title 'from the demonstrations'' starts', \\\n"
       << "     '' index 2 using " << u
       << " with lines lc rgb '#e07b00' lw 2.5 title 'from another start', \\\n"
       << "     '' index 1 every ::0::0 using " << u
       << " with points pt 7 ps 1.5 lc rgb 'black' title 'starts', \\\n"
       << "     '' index 2 every ::0::0 using " << u
       << " with points pt 7 ps 1.5 lc rgb 'black' notitle\n";
    for (std::size_t i = 0; i < centres[k].size(); ++i) gp << "unset label " << i + 1 << "\n";
    if (k == 0 && panels > 1)
      for (int i = 0; i < 6; ++i) gp << "unset label " << 100 + i << "\n";  // drawn once
  }
  gp << "unset multiplot\n";
  write_file_atomically(dir / "trajectories.gp", gp.str());

  // κP(t) and L(t) of every attempt, a line each; h(t) of the first attempt and of the first one
  // from another start (the uncovered start, where the weights say most).
  write_file_atomically(dir / "gains.dat", [&](std::ostream& out) {
    out << "# t kp log_likelihood h1..hK, one block per attempt (NaN: not given)\n";
    for (const auto& a : attempts) {
      for (Eigen::Index k = 0; k < a.t.size(); ++k) {
        out << a.t(k) << ' ' << a.kp(k) << ' ' << a.log_likelihood(k);
        for (Eigen::Index i = 0; i < a.weights.rows(); ++i) out << ' ' << a.weights(i, k);
        out << '\n';
      }
      if (a.t.size() == 0) out << "nan nan nan\n";
      out << "\n\n";
    }
  });
  std::vector<std::size_t> weight_panels;  // attempts whose h(t) is drawn
  if (!attempts.empty()) weight_panels.push_back(0);
  for (std::size_t i = 1; i < attempts.size(); ++i)
    if (attempts[i].start.demo < 0) {
      weight_panels.push_back(i);
      break;
    }
  const Eigen::Index K = attempts.empty() ? 0 : attempts.front().weights.rows();
  std::ostringstream g2;
  g2 << "# Stiffness kP(t) (Eq. 4) and log-likelihood L(t) of every attempt; activation weights "
        "h(t) of the first attempt and of the first from another start.\n"
     << gnuplot_terminal("gains", 1000, 300 * static_cast<int>(2 + weight_panels.size()) + 80)
     << "set multiplot layout " << 2 + weight_panels.size() << ",1 title '" << gnuplot_text(title)
     << ": gains along each attempt'\nset grid\nset xrange [0:" << t_end << "]\n"
     << "set key outside right top vertical\nset xlabel 't (s)'\n"
     << "set lmargin at screen 0.09\nset rmargin at screen 0.70\n";  // the panels aligned
  const auto per_attempt = [&](int col, const std::string& ylabel, const std::string& none,
                               bool any) {
    g2 << "set ylabel '" << ylabel << "'\n";
    if (!any) {  // a controller (or encoder) that gives none: say so, on the time axis
      g2 << "set label 1 '" << gnuplot_text(none) << "' at graph 0.3, 0.5\nset yrange [0:1]\n"
         << "plot NaN notitle\nunset label 1\nset autoscale y\n";
      return;
    }
    g2 << "plot ";
    for (std::size_t i = 0; i < attempts.size(); ++i)
      g2 << (i ? ", \\\n     " : "") << "'gains.dat' index " << i << " using 1:" << col
         << " with lines lw 2 title '" << gnuplot_text(attempt_name(attempts[i], i)) << "'";
    g2 << "\n";
  };
  per_attempt(
      2, "kP (1/s^2)", "no kP from this controller (NaN)",
      any_finite(attempts, [](const Attempt& a) -> const Eigen::VectorXd& { return a.kp; }));
  per_attempt(3, "log-likelihood L(x)", "no log-likelihood from this encoder",
              any_finite(attempts, [](const Attempt& a) -> const Eigen::VectorXd& {
                return a.log_likelihood;
              }));
  for (const std::size_t i : weight_panels) {
    g2 << "set ylabel 'h_i, " << gnuplot_text(attempt_name(attempts[i], i))
       << "'\nset yrange [0:1.05]\n";
    if (K > 0 && attempts[i].weights.array().isFinite().any())
      g2 << "plot for [i=4:" << K + 3 << "] 'gains.dat' index " << i
         << " using 1:i with lines lw 2 title sprintf('h_%d', i - 3)\n";
    else
      g2 << "set label 1 'no activation weights from this encoder' at graph 0.3, 0.5\n"
         << "plot NaN notitle\nunset label 1\n";
    g2 << "set autoscale y\n";
  }
  g2 << "unset multiplot\n";
  write_file_atomically(dir / "gains.gp", g2.str());

  // Vector field of the model's autonomous dynamics for D = 2, f(x) on a grid, as the encoder
  // computes it (mimic.encoder.state_space/1: for hmm, Eq. (2) with spatial weights; the
  // forward variable depends on the path, so a field can only show the spatial reading).
  bool field = false;
  if (D == 2 && field_velocity) {
    const Eigen::MatrixXd all = demos.all_positions();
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
       << gnuplot_terminal("field", 900, 760) << "set title '" << gnuplot_text(title)
       << ": the model''s field f(x) (Eq. 2, spatial weights)'\n"
       << "set key outside bottom center horizontal\nset grid\nset size ratio -1\n"
       << "set xlabel 'x1'\nset ylabel 'x2'\n"
       << "plot 'field.dat' using 1:2:3:4 with vectors head size 0.008,20 lc rgb '#457b9d' title "
          "'direction of f(x)', \\\n"
       << "     'trajectories.dat' index 0 using 2:3 with lines lc rgb '#999999' lw 2 title "
          "'demonstrations'\n";
    write_file_atomically(dir / "field.gp", g3.str());
    field = true;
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
      write_file_atomically(dir / "bic.gp",
                            "# BIC = -2 LL + n_p ln N for each number of states; the lowest is "
                            "kept.\n" +
                                gnuplot_terminal("bic", 760, 540) + "set title '" +
                                gnuplot_text(title) +
                                ": model selection by BIC (the lowest is kept)'\n"
                                "set datafile separator ','\nset key top right\nset grid\n"
                                "set xlabel 'number of states K'\nset ylabel 'BIC'\n"
                                "plot '../bic.csv' skip 1 using 1:2 with linespoints pt 7 lw 2 "
                                "title 'BIC = -2 log L + n_p ln N'\n");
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
