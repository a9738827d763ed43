#include "core/runtime/joint_record.hpp"

#include <cmath>

#include "core/common/atomic_file.hpp"
#include "core/runtime/plots.hpp"

namespace mimic {

namespace fs = std::filesystem;

void write_joint_plots(const fs::path& run_dir, const std::vector<Attempt>& attempts,
                       const RobotJoints& joints, const std::string& title) {
  const fs::path dir = run_dir / "plots";
  std::error_code ec;
  fs::create_directories(dir, ec);
  const int n = static_cast<int>(joints.joints.size());
  write_file_atomically(dir / "joints.dat", [&](std::ostream& out) {
    out << "# t q1..q" << n << " (rad), one block per attempt\n";
    for (const auto& a : attempts) {
      for (Eigen::Index k = 0; k < a.joints.cols(); ++k) {
        out << a.t(k);
        for (Eigen::Index j = 0; j < a.joints.rows(); ++j) out << ' ' << a.joints(j, k);
        out << '\n';
      }
      out << "\n\n";
    }
  });
  const int cols = n <= 4 ? 2 : n <= 9 ? 3 : 4;
  const int rows = (n + cols - 1) / cols;
  std::ostringstream gp;
  gp << "# Each joint's angle over time (one line per attempt) against its limits (dashed).\n"
     << gnuplot_terminal("joints", 300 * cols, 220 * rows + 60, ",9") << "set multiplot layout "
     << rows << ',' << cols << " title '" << gnuplot_text(title)
     << ": joints against their limits (dashed), one line per attempt'\n"
     << "set grid\nset xlabel 't (s)'\nset key top right font ',8'\n";
  for (int j = 0; j < n; ++j) {
    const RobotJoint& J = joints.joints[static_cast<std::size_t>(j)];
    if (j == 1) gp << "set key off\n";  // the legend once, in the first panel
    gp << "set title '" << gnuplot_text(J.name) << " (rad)'\n";
    gp << "plot for [a=0:" << std::max<std::size_t>(attempts.size(), 1) - 1
       << "] 'joints.dat' index a using 1:" << j + 2
       << " with lines lw 1.5 title sprintf('attempt %d', a + 1)";
    if (std::isfinite(J.position_min))
      gp << ", " << J.position_min << " with lines dt 2 lc rgb '#c0392b' title 'limits'";
    if (std::isfinite(J.position_max))
      gp << ", " << J.position_max << " with lines dt 2 lc rgb '#c0392b' notitle";
    gp << '\n';
  }
  gp << "unset multiplot\n";
  write_file_atomically(dir / "joints.gp", gp.str());
  render_gnuplot(dir, "joints");
}

}  // namespace mimic
