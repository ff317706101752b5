# glassbot::controller: Algorithm 1's turn maneuver and the baselines, and the local planner
# (floor-plane occupancy grid from camera and laser, dynamic window); no Bullet, no GL.
glassbot_add_library(controller
  SOURCES
    src/controller.cpp
    src/costmap.cpp
    src/floor_evidence.cpp
    src/occupancy_grid.cpp
    src/planner.cpp
    src/planner_options.cpp
    src/turn.cpp
  PUBLIC_DEPS glassbot::base glassbot::detector Eigen3::Eigen)
