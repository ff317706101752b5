# glassbot::controller: Algorithm 1's turn maneuver and the baselines; no Bullet, no GL.
glassbot_add_library(controller
  SOURCES
    src/controller.cpp
  PUBLIC_DEPS glassbot::base glassbot::detector Eigen3::Eigen)
