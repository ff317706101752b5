glassbot_add_test(sim_test
  SOURCES world_test.cpp episode_test.cpp
  LIBS glassbot::sim)
