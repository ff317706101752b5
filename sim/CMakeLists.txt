# glassbot::sim: the Bullet world, the differential-drive robot, collisions, the episode loop.
glassbot_add_library(sim
  SOURCES
    src/footprint.cpp
    src/world.cpp
  PUBLIC_DEPS glassbot::base glassbot::scenes glassbot::controller Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::BULLET nlohmann_json::nlohmann_json ${OpenCV_LIBS})
