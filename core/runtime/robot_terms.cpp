#include "core/runtime/robot_terms.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/math/orientation.hpp"
#include "core/runtime/robot_joints.hpp"
#include "core/signal/differentiation.hpp"

namespace mimic {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// For each wanted name, the row of the data holding it; every column must be wanted.
std::vector<Eigen::Index> rows_of(const std::vector<std::string>& wanted,
                                  const std::vector<std::string>& columns,
                                  const std::string& source, const std::string& what) {
  std::vector<Eigen::Index> rows;
  std::vector<std::string> missing, unknown;
  for (const auto& w : wanted) {
    const auto at = std::find(columns.begin(), columns.end(), w);
    if (at == columns.end())
      missing.push_back(w);
    else
      rows.push_back(at - columns.begin());
  }
  for (const auto& c : columns)
    if (std::find(wanted.begin(), wanted.end(), c) == wanted.end()) unknown.push_back(c);
  if (!missing.empty() || !unknown.empty())
    throw Error(source + ": expected columns demo,t," + joined(wanted) + " (" + what +
                ", in any order)" + (missing.empty() ? "" : "; missing: " + joined(missing)) +
                (unknown.empty() ? "" : "; not " + what + ": " + joined(unknown)));
  return rows;
}

Eigen::MatrixXd picked(const Eigen::MatrixXd& m, const std::vector<Eigen::Index>& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (std::size_t r = 0; r < rows.size(); ++r)
    out.row(static_cast<Eigen::Index>(r)) = m.row(rows[r]);
  return out;
}

Eigen::Quaterniond quaternion(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz(0), wxyz(1), wxyz(2), wxyz(3));
}

}  // namespace

DemoSet in_robot_terms(DemoSet set, const std::vector<std::string>& columns,
                       const DataSettings& data, RobotHandle& robot, const std::string& where) {
  if (data.space == DataSettings::Space::plain) return set;
  const std::string key = where + ".space = \"" + data.space_name + "\"";
  const std::optional<RobotJoints> R = robot_joints(robot);
  if (!R)
    throw Error(key +
                " needs a robot with joints and frames (" MIMIC_EXT_ROBOT_KINEMATICS "); robot '" +
                robot.id() + "' has none");
  const RobotKinematicsView view(robot);
  const int dof = R->dof();
  const int robot_dim = robot.info().dim;
  // The robot's command space: its own word (ABI 2.1), or for an ABI 2.0 robot, joint space
  // when its dimension is its number of joints.
  const bool robot_task = R->task_space ? *R->task_space : robot_dim != dof;
  if (robot_task && !R->task_space)
    throw Error(key + ": robot '" + robot.id() +
                "' does not say which frame it commands (an ABI 2.0 robot); give it joint-space "
                "data");
  const int robot_frame = R->task_frame;
  const std::string source = set.source.empty() ? data.source_name : set.source;

  if (data.space == DataSettings::Space::joint) {
    std::vector<std::string> names;
    for (const auto& j : R->joints) names.push_back(j.name);
    if (columns.empty()) {
      if (set.dim() != dof)
        throw Error(key + ": the data have D = " + std::to_string(set.dim()) + " but robot '" +
                    robot.id() + "' has " + std::to_string(dof) + " joints (" + joined(names) +
                    ")");
    } else {
      const auto rows = rows_of(names, columns, source, "the joints of robot '" + robot.id() + "'");
      for (auto& d : set.demos) {
        d.position = picked(d.position, rows);
        d.velocity = picked(d.velocity, rows);
      }
    }
    if (!robot_task) return set;
    // Joint angles -> the commanded frame's pose and rate.
    const int f = robot_frame;
    for (auto& d : set.demos) {
      Eigen::MatrixXd y(robot_dim, d.length()), yd(robot_dim, d.length());
      for (Eigen::Index k = 0; k < d.length(); ++k) {
        const Eigen::VectorXd q = d.position.col(k), qd = d.velocity.col(k);
        const Eigen::MatrixXd J = view.jacobian(q, f);
        y.col(k).head<3>() = view.position(q, f);
        yd.col(k).head<3>() = J.topRows<3>() * qd;
        if (robot_dim == 6) {
          const Eigen::Quaterniond rotation = quaternion(view.orientation(q, f));
          y.col(k).tail<3>() = math::quaternion_vector(rotation);
          yd.col(k).tail<3>() =
              math::quaternion_vector_rate(rotation) * (J.bottomRows<3>() * qd);  // v̇ = E ω
        }
      }
      d.position = std::move(y);
      d.velocity = std::move(yd);
    }
    spdlog::info("data: joint angles of robot '{}' turned into the {} of frame {}", robot.id(),
                 robot_dim == 6 ? "pose" : "position", R->frames[static_cast<std::size_t>(f)].name);
    return set;
  }

  // A frame's pose.
  int f = robot_task ? robot_frame : 0;
  if (!data.frame.empty()) {
    f = R->frame_index(data.frame);
    if (f < 0)
      throw Error(where + ".frame = \"" + data.frame + "\": robot '" + robot.id() +
                  "' has no such frame (its frames: " + R->frame_names() + ")");
  }
  if (R->frames.empty()) throw Error(key + ": robot '" + robot.id() + "' names no frame");
  const std::string frame = R->frames[static_cast<std::size_t>(f)].name;
  std::vector<Eigen::Index> rows = {0, 1, 2};
  bool with_orientation = false;
  if (!columns.empty()) {
    with_orientation = columns.size() == 7;
    rows =
        rows_of(with_orientation ? std::vector<std::string>{"x", "y", "z", "qw", "qx", "qy", "qz"}
                                 : std::vector<std::string>{"x", "y", "z"},
                columns, source, "a frame's position, and orientation as a unit quaternion");
  } else if (set.dim() != 3) {
    throw Error(key + ": the data have D = " + std::to_string(set.dim()) +
                ", a frame's position has 3");
  }
  if (robot_task && f != robot_frame)
    throw Error(key + ": the data hold frame '" + frame + "' but robot '" + robot.id() +
                "' commands frame '" + R->frames[static_cast<std::size_t>(robot_frame)].name +
                "' ([robot] frame)");
  if (robot_task && robot_dim == 6 && !with_orientation)
    throw Error(key + ": robot '" + robot.id() +
                "' commands position and orientation, and the data have a position only: give "
                "the columns x,y,z,qw,qx,qy,qz");
  for (auto& d : set.demos) {
    const Eigen::MatrixXd pose = picked(d.position, rows);
    for (Eigen::Index k = 0; with_orientation && k < d.length(); ++k)
      if (!(pose.col(k).tail<4>().norm() > 0.5 && pose.col(k).tail<4>().norm() < 2.0))
        throw Error(source + ": " + d.label + ", sample " + std::to_string(k + 1) +
                    ": qw,qx,qy,qz is no unit quaternion (norm " +
                    std::to_string(pose.col(k).tail<4>().norm()) + ")");
    if (robot_task) {  // the same frame: its coordinates as the robot reports them
      Eigen::MatrixXd y(robot_dim, d.length());
      for (Eigen::Index k = 0; k < d.length(); ++k) {
        y.col(k).head<3>() = pose.col(k).head<3>();
        if (robot_dim == 6)
          y.col(k).tail<3>() =
              math::quaternion_vector(quaternion(pose.col(k).tail<4>()).normalized());
      }
      d.velocity = central_differences(y, d.t);
      d.position = std::move(y);
      continue;
    }
    // Joint space: the robot's inverse kinematics, sample after sample.
    Eigen::VectorXd seed = view.joint_positions();
    Eigen::MatrixXd q(dof, d.length());
    for (Eigen::Index k = 0; k < d.length(); ++k) {
      const Eigen::Vector4d o = with_orientation
                                    ? Eigen::Vector4d(pose.col(k).tail<4>().normalized())
                                    : Eigen::Vector4d::Zero();  // position only
      mimic_ik_result r{};
      seed = view.inverse(f, pose.col(k).head<3>(), o, seed, r);
      if (r.status != MIMIC_IK_CONVERGED || !seed.allFinite())
        throw Error(source + ": " + d.label + ", sample " + std::to_string(k + 1) + ": frame '" +
                    frame + "' of robot '" + robot.id() +
                    "' cannot reach it: " + std::to_string(r.position_residual) + " m" +
                    (with_orientation ? " and " + std::to_string(r.orientation_residual) + " rad"
                                      : std::string()) +
                    " away at best");
      q.col(k) = seed;
    }
    d.velocity = central_differences(q, d.t);
    d.position = std::move(q);
  }
  spdlog::info("data: frame {}'s {} turned into {}", frame,
               with_orientation && (!robot_task || robot_dim == 6) ? "poses" : "positions",
               robot_task ? "the robot's task coordinates"
                          : "joint angles of robot '" + robot.id() + "' by its inverse kinematics");
  return set;
}

}  // namespace mimic
