mimic_add_plugin(point_mass KIND robot SOURCES point_mass.cpp LIBRARIES mimic_sdk)
