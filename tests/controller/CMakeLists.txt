glassbot_add_test(controller_test
  SOURCES controller_test.cpp turn_test.cpp
  LIBS glassbot::controller)
glassbot_add_test(floor_evidence_test
  SOURCES floor_evidence_test.cpp
  LIBS glassbot::controller)
glassbot_add_test(occupancy_grid_test
  SOURCES occupancy_grid_test.cpp
  LIBS glassbot::controller)
glassbot_add_test(planner_test
  SOURCES planner_test.cpp
  LIBS glassbot::controller)
glassbot_add_test(costmap_test
  SOURCES costmap_test.cpp
  LIBS glassbot::controller)
# costmap_test exercises the planner's internal costmap of controller/src
target_include_directories(costmap_test PRIVATE ${PROJECT_SOURCE_DIR}/controller/src)
