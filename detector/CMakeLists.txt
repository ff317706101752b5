# glassbot::error: the header-only error type every library throws at its boundaries. It lives
# here because the detector is the lowest layer; it needs nothing but the standard library.
add_library(glassbot_error INTERFACE)
add_library(glassbot::error ALIAS glassbot_error)
target_include_directories(glassbot_error INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# glassbot::detector: the collective-reward based detector of semi-transparent objects.
glassbot_add_library(detector
  SOURCES
    src/detection.cpp
  PUBLIC_DEPS glassbot::error ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
