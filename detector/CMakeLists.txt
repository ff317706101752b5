# glassbot::base: header-only error type and whole-file IO that every library uses at its boundaries.
# here because the detector is the lowest layer; it needs nothing but the standard library.
add_library(glassbot_base INTERFACE)
add_library(glassbot::base ALIAS glassbot_base)
target_include_directories(glassbot_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# glassbot::detector: the collective-reward based detector of semi-transparent objects.
glassbot_add_library(detector
  SOURCES
    src/analysis.cpp
    src/baselines.cpp
    src/clustering.cpp
    src/collective.cpp
    src/dataset.cpp
    src/detection.cpp
    src/detector.cpp
    src/ensemble.cpp
    src/evaluation.cpp
    src/features.cpp
    src/fitness.cpp
    src/nodes.cpp
    src/options.cpp
    src/overlay.cpp
    src/regions.cpp
    src/reward_model.cpp
    src/rewards.cpp
    src/selection.cpp
    src/training.cpp
  PUBLIC_DEPS glassbot::base ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
target_compile_definitions(glassbot_detector PRIVATE
  GLASSBOT_DETECTOR_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
