# A third party's plugin project, built against an installed mimic only (tests/sdk/out_of_tree.sh):
# the README's C++ SDK controller and a plain-C controller.
cmake_minimum_required(VERSION 3.25)
project(mimic_consumer LANGUAGES C CXX)
find_package(mimic 0.2 REQUIRED)
mimic_add_plugin(damper KIND controller SOURCES ${DAMPER_SOURCE} LIBRARIES mimic::sdk)
mimic_add_plugin(damper_c KIND controller SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/../damper_c.c)
