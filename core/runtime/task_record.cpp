#include "core/runtime/task_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/runtime/plots.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

/// The frame's path along joint trajectories q (dof x T; NaN where a column of q has one, a
/// step whose joints the robot did not tell).
Eigen::Matrix3Xd path_of(const Eigen::MatrixXd& q, int frame, const RobotKinematicsView& view) {
  Eigen::Matrix3Xd p(3, q.cols());
  for (Eigen::Index k = 0; k < q.cols(); ++k)
    p.col(k) = q.col(k).allFinite() ? view.position(q.col(k), frame)
                                    : Eigen::Vector3d::Constant(std::nan(""));
  return p;
}

Posture posture_at(const Eigen::VectorXd& q, double t, const RobotJoints& robot,
                   const RobotKinematicsView& view) {
  Posture p;
  p.t = t;
  std::vector<Eigen::Vector3d> at;
  for (std::size_t f = 0; f < robot.frames.size(); ++f)
    at.push_back(view.position(q, static_cast<int>(f)));
  for (std::size_t f = 0; f < robot.frames.size(); ++f) {
    const int parent = robot.frames[f].parent;
    p.from.push_back(parent < 0 ? Eigen::Vector3d::Zero() : at[static_cast<std::size_t>(parent)]);
    p.to.push_back(at[f]);
  }
  return p;
}

void write_path(std::ostream& out, const Eigen::Matrix3Xd& p) {
  for (Eigen::Index k = 0; k < p.cols(); ++k)
    out << p(0, k) << ' ' << p(1, k) << ' ' << p(2, k) << '\n';
  out << "\n\n";
}

}  // namespace

TaskPaths task_paths(const DemoSet& demos, const std::vector<Attempt>& attempts,
                     const RobotJoints& robot, const RobotKinematicsView& view) {
  TaskPaths out;
  if (robot.frames.empty()) return out;
  const bool task = robot.task_space.value_or(false);
  const int frame = task ? robot.task_frame : 0;
  out.frame = robot.frames[static_cast<std::size_t>(frame)].name;
  for (const auto& d : demos.demos) {
    if (task && d.dim() >= 3)
      out.demos.push_back(d.position.topRows(3));
    else if (!task && d.dim() == robot.dof())
      out.demos.push_back(path_of(d.position, frame, view));
  }
  for (const auto& a : attempts) {
    if (a.joints.rows() != robot.dof()) continue;
    out.attempts.push_back(path_of(a.joints, frame, view));
    out.times.push_back(a.t);
    out.strides.push_back(a.stride);
  }
  if (robot.has_tree && !attempts.empty() && attempts.front().joints.rows() == robot.dof()) {
    const Attempt& a = attempts.front();
    const Eigen::Index T = a.joints.cols();
    for (const double share : {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}) {
      const auto k =
          std::min<Eigen::Index>(T - 1, std::llround(share * static_cast<double>(T - 1)));
      if (k >= 0 && a.joints.col(k).allFinite())
        out.postures.push_back(posture_at(a.joints.col(k), a.t(k), robot, view));
    }
  }
  return out;
}

void write_task_csv(const fs::path& path, const TaskPaths& paths) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.precision(17);
    out << "attempt,step,t,x,y,z\n";
    for (std::size_t a = 0; a < paths.attempts.size(); ++a)
      for (Eigen::Index k = 0; k < paths.attempts[a].cols(); ++k) {
        out << a + 1 << ',' << k * paths.strides[a] << ',' << paths.times[a](k);
        for (int c = 0; c < 3; ++c) {
          out << ',';
          if (std::isfinite(paths.attempts[a](c, k))) out << paths.attempts[a](c, k);
        }
        out << '\n';
      }
  });
}

void write_task_plots(const fs::path& run_dir, const TaskPaths& paths, const std::string& title) {
  if (paths.attempts.empty()) return;
  const fs::path dir = run_dir / "plots";
  std::error_code ec;
  fs::create_directories(dir, ec);
  write_file_atomically(dir / "task_demos.dat", [&](std::ostream& out) {
    out << "# x y z (m) of frame " << paths.frame << ", one block per demonstration\n";
    for (const auto& p : paths.demos) write_path(out, p);
  });
  write_file_atomically(dir / "task_attempts.dat", [&](std::ostream& out) {
    out << "# x y z (m) of frame " << paths.frame << ", one block per attempt\n";
    for (const auto& p : paths.attempts) write_path(out, p);
  });
  write_file_atomically(dir / "task_posture.dat", [&](std::ostream& out) {
    out << "# the posture of attempt 1 as sticks (x y z of a frame's parent, then of the frame), "
           "one block per instant\n";
    for (const Posture& p : paths.postures) {
      for (std::size_t s = 0; s < p.from.size(); ++s)
        out << p.from[s](0) << ' ' << p.from[s](1) << ' ' << p.from[s](2) << '\n'
            << p.to[s](0) << ' ' << p.to[s](1) << ' ' << p.to[s](2) << "\n\n";
      out << '\n';
    }
  });
  const std::size_t nd = paths.demos.size(), na = paths.attempts.size(), np = paths.postures.size();
  std::ostringstream instants;
  for (std::size_t i = 0; i < np; ++i)
    instants << (i ? ", " : "") << std::defaultfloat << std::setprecision(3) << paths.postures[i].t;
  // One panel: using_cols are the data columns of its two axes (three: the 3-D view).
  auto panel = [&](const std::string& using_cols, bool key) {
    std::ostringstream p;
    std::string sep;
    const std::string cmd = using_cols.size() > 3 ? "splot" : "plot";
    p << cmd << ' ';
    if (nd > 0) {
      p << "for [i=0:" << nd - 1 << "] 'task_demos.dat' index i using " << using_cols
        << " with lines lw 1 lc rgb '#aaaaaa' title (i == 0 && " << key
        << " ? 'demonstrations' : '')";
      sep = ", ";
    }
    for (std::size_t a = 0; a < na; ++a) {
      p << sep << "'task_attempts.dat' index " << a << " using " << using_cols
        << " with lines lw 1.6 lc " << a + 1 << " title '"
        << (key ? "reproduction " + std::to_string(a + 1) : "") << "'";
      sep = ", ";
    }
    for (std::size_t i = 0; i < np; ++i) {
      // From light steel blue (the start) to navy (the end).
      const double u =
          static_cast<double>(i) / static_cast<double>(std::max<std::size_t>(np - 1, 1));
      char colour[16];
      std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(176 - 145 * u),
                    static_cast<int>(196 - 138 * u), static_cast<int>(222 - 126 * u));
      p << sep << "'task_posture.dat' index " << i << " using " << using_cols
        << " with linespoints lw 2 pt 7 ps 0.45 lc rgb '" << colour << "' title '"
        << (key && i + 1 == np ? "posture in attempt 1 (lighter: earlier)" : "") << "'";
      sep = ", ";
    }
    return p.str() + "\n";
  };
  std::ostringstream gp;
  gp << "# The path of frame " << gnuplot_text(paths.frame)
     << " in three projections and in 3-D: demonstrations grey, reproductions in colour, the\n"
     << "# robot's posture in attempt 1 as sticks from each frame to the one it hangs from.\n"
     << gnuplot_terminal("task", 1200, 1000, ",9")
     << "set multiplot layout 2,2 margins 0.07,0.97,0.1,0.92 spacing 0.1,0.1 title '"
     << gnuplot_text(title) << ": frame " << gnuplot_text(paths.frame) << " (m, base frame)"
     << (np > 0 ? "; posture of attempt 1 at t = " + instants.str() + " s" : std::string())
     << "'\nset grid\nset size ratio -1\n"
     << "set key at screen 0.5,0.015 center bottom horizontal Left reverse samplen 3 width 2\n"
     << "set title 'top (x-y)'\nset xlabel 'x'\nset ylabel 'y'\n"
     << panel("1:2", true) << "set key off\n"
     << "set title 'front (x-z)'\nset xlabel 'x'\nset ylabel 'z'\n"
     << panel("1:3", false) << "set title 'side (y-z)'\nset xlabel 'y'\nset ylabel 'z'\n"
     << panel("2:3", false)
     << "set size noratio\nset title '3-D'\nset xlabel 'x'\nset ylabel 'y'\nset zlabel 'z'\n"
     << "set view 60,30,0.85\nset view equal xy\nset xyplane at 0\n"
     << panel("1:2:3", false) << "unset multiplot\n";
  write_file_atomically(dir / "task.gp", gp.str());
  render_gnuplot(dir, "task");
}

}  // namespace mimic
