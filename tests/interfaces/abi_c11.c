/* Compiled as C11 with -Wall -Wextra -Wpedantic -Werror: the ABI is plain C.
 * Reports the struct sizes a C compiler gives, for the C++ side to compare. */
#include "mimic/mimic.h"

_Static_assert(sizeof(int32_t) == 4, "fixed-width types");
_Static_assert(MIMIC_ERROR_MESSAGE_SIZE == sizeof(((mimic_error*)0)->message), "error buffer");

size_t mimic_test_c_sizeof(int which);
size_t mimic_test_c_sizeof(int which) {
  switch (which) {
    case 0:
      return sizeof(mimic_plugin);
    case 1:
      return sizeof(mimic_encoder_api);
    case 2:
      return sizeof(mimic_controller_api);
    case 3:
      return sizeof(mimic_robot_api);
    case 4:
      return sizeof(mimic_target);
    case 5:
      return sizeof(mimic_demo_set);
    case 6:
      return sizeof(mimic_command);
    case 7:
      return sizeof(mimic_state);
    case 8:
      return sizeof(mimic_state_buffer);
    case 9:
      return offsetof(mimic_plugin, api);
    case 10:
      return offsetof(mimic_target, valid);
    default:
      return 0;
  }
}
