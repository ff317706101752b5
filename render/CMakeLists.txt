# glassbot::render: the OSMesa off-screen glass renderer with per-pixel ground truth.
glassbot_add_library(render
  SOURCES
    src/camera.cpp
    src/gl.cpp
    src/mirrors.cpp
    src/ground_truth.cpp
    src/options.cpp
    src/renderer.cpp
    src/robot_view.cpp
    src/sensor.cpp
    src/shaders.cpp
    src/texture_tiles.cpp
  PUBLIC_DEPS glassbot::scenes glassbot::base Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE_DEPS PkgConfig::OSMESA)
