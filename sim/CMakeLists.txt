# glassbot::sim: the Bullet world, the differential-drive robot, collisions, the episode loop,
# the run video, scenario sweeps.
glassbot_add_library(sim
  SOURCES
    src/footprint.cpp
    src/world.cpp
    src/episode.cpp
    src/frame_worker.cpp
    src/video.cpp
    src/datagen.cpp
    src/sweep.cpp
    src/sweep_run.cpp
    src/sweep_report.cpp
  PUBLIC_DEPS glassbot::base glassbot::scenes glassbot::controller glassbot::detector
              glassbot::render Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE_DEPS PkgConfig::BULLET nlohmann_json::nlohmann_json)
