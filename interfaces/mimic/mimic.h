/* mimic C ABI: everything a plugin author needs, in one include. */
#ifndef MIMIC_MIMIC_H
#define MIMIC_MIMIC_H
#include "mimic/abi.h"
#include "mimic/controller.h"
#include "mimic/encoder.h"
#include "mimic/robot.h"
#endif
