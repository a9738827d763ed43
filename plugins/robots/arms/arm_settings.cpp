#include "arm_settings.hpp"

namespace mimic::arms {

const ParamTable<ArmSettings>& table() {
  static const ParamTable<ArmSettings> t = [] {
    using S = ArmSettings;
    ParamTable<S> t;
    t.text("urdf", &S::urdf, "")
        .doc(
            "The robot's URDF file (a relative path is taken from the working directory); "
            "empty: the description shipped with mimic (configs/robots/<robot>.urdf, built "
            "into the plugin), whose comments cite the published tables it was written from");
    t.choice("backend", &S::backend, "kinematic",
             {{"kinematic", Backend::kinematic}, {"mujoco", Backend::mujoco}})
        .doc(
            "kinematic: integrates the joint commands, clamped to the position and velocity "
            "limits; mujoco: MuJoCo 2.2.2 simulates the robot's dynamics with gravity from the "
            "same URDF, the commanded joint accelerations tracked by computed torque (MuJoCo's "
            "inverse dynamics) within the effort limits. Every clamp is reported in the log");
    t.choice("space", &S::space, "joint", {{"joint", Space::joint}, {"task", Space::task}})
        .doc(
            "What the encoder learns and the controller commands. joint: every joint's "
            "angle (the state is q, q̇; dim = the robot's joints); task: the frame `frame`'s "
            "position (and orientation), mapped to the joints by damped least squares with a "
            "null-space term (Sec. V)");
    t.text("frame", &S::frame, "")
        .doc(
            "With space = \"task\": the frame commanded (see the frames in the summary); "
            "empty: the robot's end effector");
    t.flag("orientation", &S::orientation, false)
        .doc(
            "With space = \"task\": also the frame's orientation, as the paper's "
            "three-component quaternion (Sec. V; dim 6), or the position alone (dim 3)");
    t.choice("resolution", &S::resolution, "velocity",
             {{"velocity", Resolution::velocity}, {"acceleration", Resolution::acceleration}})
        .doc(
            "With space = \"task\": how a task acceleration ÿ becomes joint motion. velocity: "
            "the rate it asks for, ẏ + ÿ Δt, resolved into q̇ by damped least squares at the "
            "posture where the step ends (no J̇ needed; the default, stable for any gains). "
            "acceleration: q̈ = J#(ẍ - J̇ q̇) + (I - J# J) q̈₀ at the current posture, with the "
            "null-space acceleration q̈₀ = g (q̇₀ - q̇) (g = null_space_gain, q̇₀ the null-space "
            "velocity below; null_space = \"none\" leaves self-motion undamped)");
    t.numbers("rest_posture", &S::rest_posture)
        .doc(
            "The rest posture, one angle per joint (rad): where a task-space reproduction's "
            "inverse kinematics starts and what null_space = \"rest_posture\" pulls toward; "
            "empty: the middle of every joint's range");
    t.choice("null_space", &S::null_space, "rest_posture",
             {{"rest_posture", NullSpace::rest_posture},
              {"joint_limits", NullSpace::joint_limits},
              {"none", NullSpace::none}})
        .doc(
            "The null-space task of task-space control: toward rest_posture (by default the "
            "middle of every range, so also away from the limits), down the gradient of "
            "Liégeois's joint-limit distance, or none. Measured on the shipped task pipelines: "
            "the same paths on wam and icub; on the 4-joint hoap3 joint_limits (a gradient "
            "that is weak at gain 1) let the shoulder roll reach its stop for 75 steps, "
            "rest_posture never");
    t.number("null_space_gain", &S::null_space_gain, 1.0)
        .min(0)
        .max(1e4)
        .doc("Gain of the null-space task (1/s)");
    // Upper bounds: a damping or region of a metre is larger than any of these arms' Jacobian
    // singular values (at most about their reach), so it would damp every motion, not the
    // singular ones.
    t.number("max_damping", &S::max_damping, 0.01)
        .min(0)
        .max(1.0)
        .doc(
            "λ_max of damped least squares (m): the damping reached at a singularity, "
            "λ² = (1 - (σ_min/ε)²) λ_max² below ε = singular_region");
    t.number("singular_region", &S::singular_region, 0.02)
        .min(0)
        .max(1.0)
        .doc("ε (m): damped least squares damps once the smallest singular value is below it");
    return t;
  }();
  return t;
}

}  // namespace mimic::arms
