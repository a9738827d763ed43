# Written in plain C against interfaces/ alone (no SDK, no C++ runtime).
mimic_add_plugin(velocity KIND controller SOURCES velocity.c)
