glassbot_add_test(detector_test
  SOURCES
    dataset_test.cpp
    detection_test.cpp
    detector_test.cpp
    ensemble_test.cpp
    features_test.cpp
    fitness_test.cpp
    glass_detector_test.cpp
    net_detector_test.cpp
    regions_test.cpp
    reward_model_test.cpp
    rewards_test.cpp
    selection_test.cpp
    training_test.cpp
  LIBS glassbot::detector glassbot::scenes nlohmann_json::nlohmann_json)
# the element tests check internal modules against the paper's definitions
target_include_directories(detector_test PRIVATE ${PROJECT_SOURCE_DIR}/detector/src)

glassbot_add_test(evaluation_test
  SOURCES evaluation_test.cpp
  LIBS glassbot::detector)
