/* Compiled as C11 with -Wall -Wextra -Wpedantic -Werror: the ABI is plain C. Pins the 2.0
 * layout (abi_layout.h) for a C compiler, and reports what it computes for the C++ side. */
#include "abi_layout.h"

_Static_assert(sizeof(int32_t) == 4, "fixed-width types");
_Static_assert(MIMIC_ERROR_MESSAGE_SIZE == sizeof(((mimic_error*)0)->message), "error buffer");

#if UINTPTR_MAX == 0xffffffffffffffffu
#define PIN_SIZE(S, n) _Static_assert(sizeof(S) == n, "size of " #S);
#define PIN_FIELD(S, f, o) _Static_assert(offsetof(S, f) == o, "offset of " #S "." #f);
MIMIC_ABI_STRUCTS(PIN_SIZE)
MIMIC_ABI_FIELDS(PIN_FIELD)
#endif

#define C_SIZE(S, n) sizeof(S),
#define C_FIELD(S, f, o) offsetof(S, f),
static const size_t c_sizes[] = {MIMIC_ABI_STRUCTS(C_SIZE) 0};
static const size_t c_offsets[] = {MIMIC_ABI_FIELDS(C_FIELD) 0};

const size_t* mimic_test_c_sizes(void);
const size_t* mimic_test_c_offsets(void);
const size_t* mimic_test_c_sizes(void) { return c_sizes; }
const size_t* mimic_test_c_offsets(void) { return c_offsets; }
