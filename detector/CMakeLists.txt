# glassbot::detector: the detector interface, the collective-reward based detector of
# semi-transparent objects and the learned segmenter (ONNX through OpenCV dnn).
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
    src/glass_columns.cpp
    src/glass_detector.cpp
    src/net_detector.cpp
    src/nodes.cpp
    src/onnx_info.cpp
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
