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

/// "a,b,c": names as a CSV header spells them.
std::string header(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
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
    throw Error(source + ": expected the columns demo,t," + header(wanted) + " (" + what +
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

/// Every sample of joint data within the robot's limits.
void check_joint_limits(const Demonstration& d, const RobotJoints& R, const std::string& where) {
  for (Eigen::Index k = 0; k < d.length(); ++k)
    for (int j = 0; j < R.dof(); ++j) {
      const RobotJoint& J = R.joints[static_cast<std::size_t>(j)];
      const double q = d.position(j, k);
      if (q < J.position_min - 1e-9 || q > J.position_max + 1e-9)
        throw Error(where + d.label + ", sample " + std::to_string(k + 1) + ": joint '" + J.name +
                    "' at " + std::to_string(q) + " rad, outside its limits [" +
                    std::to_string(J.position_min) + ", " + std::to_string(J.position_max) + "]");
    }
}

/// Inverse kinematics from one sample to the next keeps to one solution: a joint that would
/// move by more than kJumpFactor times what its velocity limit allows in that interval has
/// jumped to another branch (near a limit, a singularity or the edge of the reach).
constexpr double kJumpFactor = 5.0;

void check_continuity(const Eigen::VectorXd& before, const Eigen::VectorXd& after, double dt,
                      const RobotJoints& R, const std::string& where, const Demonstration& d,
                      Eigen::Index k, const std::string& frame) {
  for (int j = 0; j < R.dof(); ++j) {
    const RobotJoint& J = R.joints[static_cast<std::size_t>(j)];
    const double step = std::abs(after(j) - before(j));
    const double allowed = std::isfinite(J.velocity_max) ? kJumpFactor * J.velocity_max * dt : 1.0;
    if (step > std::max(allowed, 1e-6))
      throw Error(where + d.label + ", sample " + std::to_string(k + 1) +
                  ": the inverse kinematics of frame '" + frame +
                  "' jumps to another solution there (joint '" + J.name + "' by " +
                  std::to_string(step) + " rad in " + std::to_string(dt) + " s, its limit " +
                  std::to_string(J.velocity_max) +
                  " rad/s): the path runs into a joint limit, a singularity or the edge of the "
                  "reach");
  }
}

/// The three-component quaternion folds where w = 0 (180° from the base frame's orientation):
/// a path through there would jump from v to -v.
void check_no_fold(const Eigen::MatrixXd& y, const std::string& where, const Demonstration& d) {
  for (Eigen::Index k = 1; k < y.cols(); ++k)
    if ((y.col(k).tail<3>() - y.col(k - 1).tail<3>()).norm() > 0.5)
      throw Error(where + d.label + ", sample " + std::to_string(k + 1) +
                  ": the orientation passes 180° from the base frame's, where the paper's "
                  "three-component quaternion (Sec. V) folds and the learned path would jump; "
                  "keep the motion's orientations on one side, or learn the position alone "
                  "([robot] orientation = false)");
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
  // Messages about a sample: the labels name the file ("x.csv demo 2"); generated data get the
  // source first.
  const std::string prefix = columns.empty() ? source + ": " : std::string();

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
    for (const auto& d : set.demos) check_joint_limits(d, *R, prefix);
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
      if (robot_dim == 6) check_no_fold(y, prefix, d);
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
    for (const auto& c : columns)
      with_orientation = with_orientation || c == "qw" || c == "qx" || c == "qy" || c == "qz";
    rows =
        rows_of(with_orientation ? std::vector<std::string>{"x", "y", "z", "qw", "qx", "qy", "qz"}
                                 : std::vector<std::string>{"x", "y", "z"},
                columns, source,
                with_orientation ? "a frame's position and its orientation as a unit quaternion"
                                 : "a frame's position");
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
                "' commands position and orientation, and the data have a position only" +
                (columns.empty() ? std::string(" (vite generates positions): learn the position "
                                               "alone ([robot] orientation = false)")
                                 : ": give the columns x,y,z,qw,qx,qy,qz"));
  if (robot_task && robot_dim == 3 && with_orientation)
    spdlog::warn(
        "data: the orientation columns are not used: robot '{}' commands the position "
        "of {} alone ([robot] orientation = false)",
        robot.id(), frame);
  for (auto& d : set.demos) {
    const Eigen::MatrixXd pose = picked(d.position, rows);
    for (Eigen::Index k = 0; with_orientation && k < d.length(); ++k)
      if (!(std::abs(pose.col(k).tail<4>().norm() - 1.0) <= 0.01))
        throw Error(prefix + d.label + ", sample " + std::to_string(k + 1) +
                    ": qw,qx,qy,qz is no unit quaternion (its norm is " +
                    std::to_string(pose.col(k).tail<4>().norm()) + ", expected 1 within 0.01)");
    // Each sample through the robot's inverse kinematics, from the previous sample's
    // solution: the joint angles for a joint-space robot, and for a task-space one the proof
    // that the frame can follow the whole path (a sample it cannot reach is named here, not
    // found as clamps during the reproduction).
    Eigen::VectorXd seed = view.joint_positions();
    Eigen::MatrixXd q(dof, d.length());
    for (Eigen::Index k = 0; k < d.length(); ++k) {
      const bool oriented = with_orientation && (!robot_task || robot_dim == 6);
      const Eigen::Vector4d o = oriented ? Eigen::Vector4d(pose.col(k).tail<4>().normalized())
                                         : Eigen::Vector4d::Zero();  // position only
      mimic_ik_result r{};
      const Eigen::VectorXd solved = view.inverse(f, pose.col(k).head<3>(), o, seed, r);
      if (r.status != MIMIC_IK_CONVERGED || !solved.allFinite())
        throw Error(
            prefix + d.label + ", sample " + std::to_string(k + 1) + ": frame '" + frame +
            "' of robot '" + robot.id() +
            "' cannot reach it: " + std::to_string(r.position_residual) + " m" +
            (oriented ? " and " + std::to_string(r.orientation_residual) + " rad" : std::string()) +
            " away at best");
      // (In task space the robot resolves rates, never jumps: there a branch change of the
      // IK only proves reachability.)
      if (k > 0 && !robot_task)
        check_continuity(seed, solved, d.t(k) - d.t(k - 1), *R, prefix, d, k, frame);
      seed = solved;
      q.col(k) = solved;
    }
    if (robot_task) {  // the same frame: its coordinates as the robot reports them
      Eigen::MatrixXd y(robot_dim, d.length());
      for (Eigen::Index k = 0; k < d.length(); ++k) {
        y.col(k).head<3>() = pose.col(k).head<3>();
        if (robot_dim == 6)
          y.col(k).tail<3>() =
              math::quaternion_vector(quaternion(pose.col(k).tail<4>()).normalized());
      }
      if (robot_dim == 6) check_no_fold(y, prefix, d);
      d.velocity = central_differences(y, d.t);
      d.position = std::move(y);
    } else {
      d.velocity = central_differences(q, d.t);
      d.position = std::move(q);
    }
  }
  spdlog::info("data: frame {}'s {} turned into {}", frame,
               with_orientation && (!robot_task || robot_dim == 6) ? "poses" : "positions",
               robot_task ? "the robot's task coordinates"
                          : "joint angles of robot '" + robot.id() + "' by its inverse kinematics");
  return set;
}

}  // namespace mimic
