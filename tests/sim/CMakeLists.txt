glassbot_add_test(sim_test
  SOURCES world_test.cpp episode_test.cpp footprint_test.cpp
  LIBS glassbot::sim)
# footprint_test exercises an internal helper of sim/src
target_include_directories(sim_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)

# the closed loop needs the renderer and the detector
if(GLASSBOT_SIM_CLOSED_LOOP)
  glassbot_add_test(closed_loop_test
    SOURCES closed_loop_test.cpp
    LIBS glassbot::sim glassbot::scenes ${OpenCV_LIBS})
endif()
