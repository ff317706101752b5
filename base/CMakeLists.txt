# glassbot::base: the shared utilities every library uses at its boundaries (the error type and
# GLASSBOT_CHECK, whole-file IO, enum names, named option fields and their checks, the text hash,
# degrees). Header-only and dependent on nothing but the standard library, so the scene loader
# and the renderer need not depend on the detector for them.
add_library(glassbot_base INTERFACE)
add_library(glassbot::base ALIAS glassbot_base)
target_include_directories(glassbot_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
