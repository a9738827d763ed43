# Warnings on everywhere, for C and C++ alike.
add_library(mimic_warnings INTERFACE)
target_compile_options(mimic_warnings INTERFACE -Wall -Wextra -Wpedantic)
