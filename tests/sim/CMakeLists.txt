glassbot_add_test(sim_test
  SOURCES world_test.cpp episode_test.cpp footprint_test.cpp closed_loop_test.cpp sweep_test.cpp
          frame_worker_test.cpp
  LIBS glassbot::sim glassbot::scenes)
# footprint_test and frame_worker_test exercise internal helpers of sim/src
target_include_directories(sim_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
glassbot_add_test(datagen_test
  SOURCES datagen_test.cpp
  LIBS glassbot::sim glassbot::scenes)
# the shipped segmenter on rendered frames of the shipped scenes
glassbot_add_test(net_scenes_test
  SOURCES net_scenes_test.cpp
  LIBS glassbot::render glassbot::detector glassbot::scenes)
