#include "core/runtime/reproduction.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/common/error.hpp"
#include "core/data/perturbation.hpp"
#include "core/runtime/cancellation.hpp"
#include "core/runtime/robot_joints.hpp"
#include "mimic/ext/robot_kinematics.h"

namespace mimic {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Why an attempt stopped at a plugin's failed call.
std::string step_failure(const PluginInstance& who, const char* what, const mimic_error& err,
                         std::size_t attempt, int64_t step, mimic_status status) {
  return who.plugin().describe() + ": " + what + " failed at attempt " +
         std::to_string(attempt + 1) + ", step " + std::to_string(step) + ": " +
         who.error_text(status, err, what);
}

/// Why an attempt stopped at a value that is not finite.
std::string not_finite(const PluginInstance& who, const char* what, std::size_t attempt,
                       int64_t step) {
  return who.plugin().describe() + ": " + what + " at attempt " + std::to_string(attempt + 1) +
         ", step " + std::to_string(step) + " is not finite (NaN or inf)";
}

/// Keeps the samples of an attempt's first `steps` steps.
void keep_steps(Attempt& a, int64_t steps) {
  const Eigen::Index n = steps > 0 ? static_cast<Eigen::Index>((steps - 1) / a.stride + 1) : 0;
  a.t.conservativeResize(n);
  for (Eigen::MatrixXd* m :
       {&a.position, &a.velocity, &a.target_position, &a.target_velocity, &a.weights, &a.joints})
    if (m->rows() > 0) m->conservativeResize(m->rows(), n);
  a.kp.conservativeResize(n);
  a.log_likelihood.conservativeResize(n);
}

std::string start_name(const ReproductionStart& start) {
  if (start.demo >= 0)
    return std::string("from the start of ") + (start.held_out ? "held-out " : "") +
           "demonstration " + std::to_string(start.demo + 1);
  std::string s = "from [";
  for (Eigen::Index d = 0; d < start.position.size(); ++d)
    s += (d ? ", " : "") + std::to_string(start.position(d));
  return s + "]";
}

/// The attempts' records (time, x, ẋ, x̂, ẋ̂, κP, L, the weights and the joints of every kept
/// sample) are allocated before the loop; refused, naming the key, when they would need more
/// than half of the machine's memory.
void check_record_size(const ReproductionOptions& o, int num_components, std::size_t num_joints) {
  Eigen::Index D = 0;
  for (const auto& s : o.starts) D = std::max(D, s.position.size());
  const double per_step =
      8.0 * static_cast<double>(3 + 4 * D + std::max(0, std::min(o.max_weights, num_components)) +
                                static_cast<Eigen::Index>(num_joints));
  const int64_t kept = (o.steps - 1) / kept_stride(o.steps, o.kept_samples) + 1;
  const double bytes = per_step * static_cast<double>(kept) * static_cast<double>(o.starts.size());
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return;
  const double half = 0.5 * static_cast<double>(pages) * static_cast<double>(page);
  if (bytes > half) {
    std::ostringstream m;
    m.precision(3);
    m << "[reproduction] kept_samples = " << o.kept_samples << ": the records of "
      << o.starts.size() << " attempts need " << bytes / double(1 << 30)
      << " GiB, more than half of this machine's " << half * 2 / double(1 << 30)
      << " GiB; keep fewer samples or use fewer starts";
    throw Error(m.str());
  }
}

}  // namespace

int64_t kept_stride(int64_t steps, int64_t kept_samples) {
  if (steps <= kept_samples || kept_samples < 1) return 1;
  return (steps + kept_samples - 1) / kept_samples;  // ⌈steps / kept_samples⌉
}

std::vector<Attempt> reproduce(EncoderHandle& encoder, ControllerHandle& controller,
                               RobotHandle& robot, const ReproductionOptions& o,
                               StepStream* stream) {
  if (o.steps < 1) throw Error("reproduction: steps must be >= 1");
  if (o.kept_samples < 2) throw Error("reproduction: kept_samples must be >= 2");
  if (!(o.dt > 0)) throw Error("reproduction: dt must be > 0");
  if (o.duration > 0) controller.set_time_scale(o.duration, o.sample_interval);
  std::vector<Attempt> attempts;
  const std::optional<RobotJoints> joints = robot_joints(robot);  // for the clamps' names
  check_record_size(o, encoder.info().num_components, joints ? joints->joints.size() : 0);
  for (std::size_t a = 0; a < o.starts.size(); ++a) {
    const ReproductionStart& start = o.starts[a];
    const int D = static_cast<int>(start.position.size());
    const int64_t T = o.steps;

    try {  // a start a plugin refuses is named with its attempt
      encoder.reset(start.position, start.velocity, o.dt);
      controller.reset(D, o.dt);
      robot.reset(start.position, start.velocity);
    } catch (const Error& e) {
      throw Error("attempt " + std::to_string(a + 1) + " (" + start_name(start) + "): " + e.what(),
                  e.kind());
    }
    const int K = std::max(0, std::min(o.max_weights, encoder.info().num_components));
    std::optional<PerturbationForce> force;
    if (o.perturbation.sigma > 0)
      force.emplace(D, T, o.dt, o.perturbation.sigma, o.perturbation.seed + a,
                    o.perturbation.keypoints);

    Attempt out;
    out.start = start;
    out.stride = kept_stride(T, o.kept_samples);
    const int64_t stride = out.stride;
    const auto kept = static_cast<Eigen::Index>((T - 1) / stride + 1);
    out.t.resize(kept);
    out.position.resize(D, kept);
    out.velocity.resize(D, kept);
    out.target_position.setConstant(D, kept, kNaN);
    out.target_velocity.setConstant(D, kept, kNaN);
    out.kp.setConstant(kept, kNaN);
    out.log_likelihood.setConstant(kept, kNaN);
    out.weights.setConstant(K, kept, kNaN);

    // Buffers of the loop, all allocated here.
    Eigen::VectorXd x(D), v(D), x_hat(D), v_hat(D), acc(D), push(D), h(std::max(K, 1));
    mimic_state_buffer buffer{sizeof(mimic_state_buffer), D, D, x.data(), v.data(), 0.0};
    mimic_target target = target_over(D, x_hat.data(), v_hat.data(), K > 0 ? h.data() : nullptr, K);
    mimic_command command{sizeof(mimic_command), D, acc.data(), kNaN, kNaN};
    mimic_error err;
    err.message[0] = '\0';
    std::chrono::steady_clock::duration retrieval{0};
    // The robot's joints, where it tells them (in task space they are what DLS made of it).
    const auto* kinematics =
        static_cast<const mimic_robot_kinematics*>(robot.extension(MIMIC_EXT_ROBOT_KINEMATICS));
    void* robot_self = const_cast<void*>(robot.instance());
    const int dof = kinematics ? kinematics->num_joints(robot_self) : 0;
    Eigen::VectorXd q(std::max(dof, 1));
    if (dof > 0) out.joints.setConstant(dof, kept, kNaN);
    // at_robot_limit = "stop": the robot's clamp counts, read after every step.
    const ClampCountsFn count_clamps =
        o.stop_at_robot_limit && dof > 0 ? clamp_counter(robot) : nullptr;
    JointClamps held;
    for (auto* c : {&held.position, &held.velocity, &held.effort})
      c->assign(count_clamps ? static_cast<std::size_t>(dof) : 0, 0);

    // A plugin's failed call or a value that is not finite stops this attempt only: what it
    // did so far is kept, the reason recorded, and the next attempt runs (issue 14, item 5).
    int64_t k = 0;
    for (; k < T; ++k) {
      // Ctrl-C stops a long reproduction too (checked between steps, off the plugins' calls).
      if ((k & 1023) == 0 && cancel_requested())
        throw Error("stopped during reproduction " + std::to_string(a + 1), ErrorKind::cancelled);
      mimic_status s = robot.read_state(buffer, err);
      if (s != MIMIC_OK) {
        out.failure = step_failure(robot, "read_state", err, a, k, s);
        break;
      }
      if (buffer.dim != D) {
        mimic_error e{};
        std::snprintf(e.message, sizeof e.message, "robot state has dimension %d, expected %d",
                      buffer.dim, D);
        out.failure = step_failure(robot, "read_state", e, a, k, MIMIC_E_ARGUMENT);
        break;
      }
      if (!x.allFinite() || !v.allFinite()) {
        out.failure = not_finite(robot, "the state", a, k);
        break;
      }
      const mimic_state now{sizeof(mimic_state), D, x.data(), v.data(), buffer.t};
      const bool keep = k % stride == 0;  // this step's sample is kept, in column j
      const auto j = static_cast<Eigen::Index>(k / stride);
      const double t = static_cast<double>(k) * o.dt;
      if (keep) {
        out.t(j) = t;
        out.position.col(j) = x;
        out.velocity.col(j) = v;
      }
      if (dof > 0) {
        if (kinematics->joint_state(robot_self, q.data(), nullptr, dof, &err) != MIMIC_OK)
          q.setConstant(kNaN);
        if (keep) out.joints.col(j) = q;
      }

      target.valid = 0;
      target.num_weights = 0;
      const auto t0 = std::chrono::steady_clock::now();
      s = encoder.step(now, o.dt, target, err);
      if (s != MIMIC_OK) {
        out.failure = step_failure(encoder, "step", err, a, k, s);
        break;
      }
      if (((target.valid & MIMIC_TARGET_VELOCITY) && !v_hat.allFinite()) ||
          ((target.valid & MIMIC_TARGET_POSITION) && !x_hat.allFinite())) {
        out.failure = not_finite(encoder, "the target", a, k);
        break;
      }
      s = controller.step(now, target, o.dt, command, err);
      const auto t1 = std::chrono::steady_clock::now();
      if (s != MIMIC_OK) {
        out.failure = step_failure(controller, "step", err, a, k, s);
        break;
      }
      if (!acc.allFinite()) {
        out.failure = not_finite(controller, "the command", a, k);
        break;
      }
      retrieval += t1 - t0;

      const double log_likelihood =
          (target.valid & MIMIC_TARGET_LOG_LIKELIHOOD) ? target.log_likelihood : kNaN;
      if (keep) {
        if (target.valid & MIMIC_TARGET_POSITION) out.target_position.col(j) = x_hat;
        if (target.valid & MIMIC_TARGET_VELOCITY) out.target_velocity.col(j) = v_hat;
        out.log_likelihood(j) = log_likelihood;
        if ((target.valid & MIMIC_TARGET_WEIGHTS) && K > 0) {
          const int n = std::clamp(target.num_weights, 0, K);  // never trust a plugin's count
          out.weights.col(j).head(n) = h.head(n);
        }
        out.kp(j) = command.kp;
      }
      // The step as it stands, told to the stream once it is whole (after the robot's apply).
      const StepRecord record{a,          k,
                              t,          D,
                              x.data(),   v.data(),
                              command.kp, log_likelihood,
                              dof,        dof > 0 ? q.data() : nullptr};

      if (force) {
        force->at(k, push.data());
        acc += push;  // Sec. III-C: added to ẍ
      }
      s = robot.apply(acc.data(), D, o.dt, err);
      if (s != MIMIC_OK) {
        out.failure = step_failure(robot, "apply", err, a, k, s);
        break;
      }
      if (count_clamps) {
        s = count_clamps(robot_self, held.position.data(), held.velocity.data(), held.effort.data(),
                         dof, &err);
        if (s != MIMIC_OK) {
          out.failure = step_failure(robot, "clamp_counts", err, a, k, s);
          break;
        }
        if (held.any()) {  // this step is whole: it is kept
          if (stream) stream->record(record);
          out.failure = robot.plugin().describe() + ": at attempt " + std::to_string(a + 1) +
                        ", step " + std::to_string(k) + ", " +
                        (joints ? describe_clamps(held, *joints)
                                : std::string("a joint was held at a limit")) +
                        " (at_robot_limit = \"stop\")";
          ++k;
          break;
        }
      }
      if (stream) stream->record(record);
    }
    out.steps = k;
    if (!out.failure.empty()) {
      keep_steps(out, k);
      spdlog::warn("attempt {} stopped after {} of {} steps: {}", a + 1, k, T, out.failure);
    }
    out.retrieval_seconds =
        k > 0 ? std::chrono::duration<double>(retrieval).count() / static_cast<double>(k) : 0.0;
    // The robot's clamps in this attempt, named (robots that count them).
    out.clamps = robot_clamps(robot);
    if (out.clamps && out.clamps->any() && joints)
      spdlog::warn("attempt {}: robot '{}' was clamped: {}", a + 1, robot.id(),
                   describe_clamps(*out.clamps, *joints));
    attempts.push_back(std::move(out));
  }
  return attempts;
}

}  // namespace mimic
