mimic_add_plugin(adaptive_pd KIND controller SOURCES adaptive_pd.cpp stiffness.cpp euler_stability.cpp LIBRARIES mimic_sdk)
