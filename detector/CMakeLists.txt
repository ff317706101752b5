# glassbot::base: header-only error type and whole-file IO that every library uses at its boundaries.
# here because the detector is the lowest layer; it needs nothing but the standard library.
add_library(glassbot_base INTERFACE)
add_library(glassbot::base ALIAS glassbot_base)
target_include_directories(glassbot_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# glassbot::detector: the collective-reward based detector of semi-transparent objects.
glassbot_add_library(detector
  SOURCES
    src/detection.cpp
  PUBLIC_DEPS glassbot::base ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
