/* mimic C ABI 2.0: everything a plugin author needs, in one include. */
#ifndef MIMIC_MIMIC_H
#define MIMIC_MIMIC_H
#include "mimic/abi.h"
#include "mimic/controller.h"
#include "mimic/encoder.h"
#include "mimic/ext/gain_range.h"
#include "mimic/ext/robot_kinematics.h"
#include "mimic/ext/score.h"
#include "mimic/ext/state_space.h"
#include "mimic/ext/task_parameters.h"
#include "mimic/ext/time_scale.h"
#include "mimic/host.h"
#include "mimic/plugin.h"
#include "mimic/robot.h"
#endif
