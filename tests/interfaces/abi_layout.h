/* The ABI 2.0 layout, pinned for LP64 (x86-64, AArch64 Linux): every struct's size and every
 * field's offset. A change to any of them breaks plugins already built, so it must fail a test:
 * abi_c11.c checks these with a C11 compiler, abi_test.cpp with C++20, and both report what
 * their compiler computes so that the two are compared too. */
#ifndef MIMIC_TEST_ABI_LAYOUT_H
#define MIMIC_TEST_ABI_LAYOUT_H

#include "mimic/mimic.h"

// clang-format off
/* X(struct, size): every struct, and those that start with uint32_t struct_size. */
#define MIMIC_ABI_STRUCTS(X) X(mimic_error, 512) X(mimic_library, 40) MIMIC_ABI_SIZED_STRUCTS(X)
#define MIMIC_ABI_SIZED_STRUCTS(X) \
  X(mimic_state, 32) X(mimic_writer, 24) X(mimic_host, 80) \
  X(mimic_plugin, 64) X(mimic_capability_set, 24) X(mimic_demo, 40) \
  X(mimic_demo_set, 32) X(mimic_target, 88) X(mimic_encoder_info, 12) \
  X(mimic_encoder_api, 88) X(mimic_command, 32) X(mimic_controller_api, 48) \
  X(mimic_robot_info, 12) X(mimic_state_buffer, 40) X(mimic_robot_api, 72) \
  X(mimic_linear_state, 72) X(mimic_encoder_state_space, 32) X(mimic_gain_range, 40) \
  X(mimic_controller_gain_range, 16) X(mimic_score, 24) X(mimic_encoder_score, 16) \
  X(mimic_frame, 24) X(mimic_frame_set, 24) X(mimic_encoder_task_parameters, 40) \
  X(mimic_joint, 48) X(mimic_pose, 64) X(mimic_ik_result, 32) \
  X(mimic_robot_kinematics, 120) X(mimic_time_scale, 24) X(mimic_controller_time_scale, 16)

/* X(struct, field, offset) */
#define MIMIC_ABI_FIELDS(X) \
  X(mimic_state, struct_size, 0) X(mimic_state, dim, 4) X(mimic_state, position, 8) \
  X(mimic_state, velocity, 16) X(mimic_state, t, 24) X(mimic_writer, context, 8) \
  X(mimic_writer, write, 16) X(mimic_host, abi_major, 4) X(mimic_host, abi_minor, 8) \
  X(mimic_host, name, 16) X(mimic_host, version, 24) X(mimic_host, plugin_path, 32) \
  X(mimic_host, context, 40) X(mimic_host, log, 48) X(mimic_host, progress, 56) \
  X(mimic_host, cancelled, 64) X(mimic_host, get_extension, 72) X(mimic_plugin, kind, 4) \
  X(mimic_plugin, id, 8) X(mimic_plugin, version, 16) X(mimic_plugin, summary, 24) \
  X(mimic_plugin, params_toml, 32) X(mimic_plugin, provides, 40) X(mimic_plugin, needs, 48) \
  X(mimic_plugin, api, 56) X(mimic_capability_set, provides, 8) X(mimic_capability_set, needs, 16) \
  X(mimic_library, abi_major, 0) X(mimic_library, abi_minor, 4) X(mimic_library, struct_size, 8) \
  X(mimic_library, count, 16) X(mimic_library, descriptor, 24) X(mimic_library, create, 32) \
  X(mimic_demo, length, 8) X(mimic_demo, t, 16) X(mimic_demo, position, 24) \
  X(mimic_demo, velocity, 32) X(mimic_demo_set, dim, 4) X(mimic_demo_set, count, 8) \
  X(mimic_demo_set, demo_stride, 16) X(mimic_demo_set, demos, 24) X(mimic_target, dim, 4) \
  X(mimic_target, position, 8) X(mimic_target, velocity, 16) X(mimic_target, position_covariance, 24) \
  X(mimic_target, velocity_covariance, 32) X(mimic_target, log_likelihood, 40) X(mimic_target, log_likelihood_min, 48) \
  X(mimic_target, log_likelihood_max, 56) X(mimic_target, weights, 64) X(mimic_target, weights_capacity, 72) \
  X(mimic_target, num_weights, 76) X(mimic_target, valid, 80) X(mimic_encoder_info, dim, 4) \
  X(mimic_encoder_info, num_components, 8) X(mimic_encoder_api, destroy, 8) X(mimic_encoder_api, get_extension, 16) \
  X(mimic_encoder_api, capabilities, 24) X(mimic_encoder_api, fit, 32) X(mimic_encoder_api, reset, 40) \
  X(mimic_encoder_api, step, 48) X(mimic_encoder_api, save, 56) X(mimic_encoder_api, load, 64) \
  X(mimic_encoder_api, inspect, 72) X(mimic_encoder_api, info, 80) X(mimic_command, dim, 4) \
  X(mimic_command, acceleration, 8) X(mimic_command, kp, 16) X(mimic_command, kv, 24) \
  X(mimic_controller_api, destroy, 8) X(mimic_controller_api, get_extension, 16) X(mimic_controller_api, capabilities, 24) \
  X(mimic_controller_api, reset, 32) X(mimic_controller_api, step, 40) X(mimic_robot_info, dim, 4) \
  X(mimic_robot_info, dof, 8) X(mimic_state_buffer, capacity, 4) X(mimic_state_buffer, dim, 8) \
  X(mimic_state_buffer, position, 16) X(mimic_state_buffer, velocity, 24) X(mimic_state_buffer, t, 32) \
  X(mimic_robot_api, destroy, 8) X(mimic_robot_api, get_extension, 16) X(mimic_robot_api, capabilities, 24) \
  X(mimic_robot_api, info, 32) X(mimic_robot_api, limits, 40) X(mimic_robot_api, reset, 48) \
  X(mimic_robot_api, read_state, 56) X(mimic_robot_api, apply, 64) X(mimic_linear_state, dim, 4) \
  X(mimic_linear_state, weight, 8) X(mimic_linear_state, mean, 16) X(mimic_linear_state, covariance, 24) \
  X(mimic_linear_state, A, 32) X(mimic_linear_state, b, 40) X(mimic_linear_state, P, 48) \
  X(mimic_linear_state, Q, 56) X(mimic_linear_state, r, 64) X(mimic_encoder_state_space, num_states, 8) \
  X(mimic_encoder_state_space, state, 16) X(mimic_encoder_state_space, velocity, 24) X(mimic_gain_range, kp_min, 8) \
  X(mimic_gain_range, kp_max, 16) X(mimic_gain_range, kv_min, 24) X(mimic_gain_range, kv_max, 32) \
  X(mimic_controller_gain_range, gain_range, 8) X(mimic_score, log_likelihood, 8) X(mimic_score, samples, 16) \
  X(mimic_encoder_score, score, 8) \
  X(mimic_frame, dim, 4) X(mimic_frame, A, 8) X(mimic_frame, b, 16) \
  X(mimic_frame_set, count, 4) X(mimic_frame_set, frame_stride, 8) X(mimic_frame_set, frames, 16) \
  X(mimic_encoder_task_parameters, num_frames, 8) X(mimic_encoder_task_parameters, set_demo_frames, 16) \
  X(mimic_encoder_task_parameters, set_frames, 24) X(mimic_encoder_task_parameters, update_frame, 32) \
  X(mimic_joint, name, 8) X(mimic_joint, position_min, 16) X(mimic_joint, position_max, 24) \
  X(mimic_joint, velocity_max, 32) X(mimic_joint, effort_max, 40) \
  X(mimic_pose, position, 8) X(mimic_pose, orientation, 32) \
  X(mimic_ik_result, status, 4) X(mimic_ik_result, iterations, 8) \
  X(mimic_ik_result, position_residual, 16) X(mimic_ik_result, orientation_residual, 24) \
  X(mimic_robot_kinematics, num_joints, 8) X(mimic_robot_kinematics, joint, 16) \
  X(mimic_robot_kinematics, num_frames, 24) X(mimic_robot_kinematics, frame_name, 32) \
  X(mimic_robot_kinematics, forward_kinematics, 40) X(mimic_robot_kinematics, jacobian, 48) \
  X(mimic_robot_kinematics, inverse_kinematics, 56) X(mimic_robot_kinematics, joint_state, 64) \
  X(mimic_robot_kinematics, task_state, 72) X(mimic_robot_kinematics, command_modes, 80) \
  X(mimic_robot_kinematics, set_command_mode, 88) \
  X(mimic_robot_kinematics, command_mode, 96) X(mimic_robot_kinematics, frame_parent, 104) \
  X(mimic_robot_kinematics, clamp_counts, 112) \
  X(mimic_time_scale, duration, 8) X(mimic_time_scale, sample_interval, 16) \
  X(mimic_controller_time_scale, set_time_scale, 8)
// clang-format on

#endif
