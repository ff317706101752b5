# glassbot::sim: the Bullet world, the differential-drive robot, collisions, the episode loop.
# The closed loop (crba/oracle, video) needs the renderer and the detector's Detector; without
# them only the blind controller runs.
set(GLASSBOT_SIM_CLOSED_LOOP 0)
if(TARGET glassbot::render AND EXISTS ${PROJECT_SOURCE_DIR}/detector/include/glassbot/detector/detector.hpp)
  set(GLASSBOT_SIM_CLOSED_LOOP 1)
endif()
set(sim_sources src/footprint.cpp src/world.cpp src/episode.cpp)
set(sim_public glassbot::base glassbot::scenes glassbot::controller glassbot::detector Eigen3::Eigen)
if(GLASSBOT_SIM_CLOSED_LOOP)
  list(APPEND sim_sources src/video.cpp)
  list(APPEND sim_public glassbot::render)
endif()
glassbot_add_library(sim
  SOURCES ${sim_sources}
  PUBLIC_DEPS ${sim_public}
  PRIVATE_DEPS PkgConfig::BULLET nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_compile_definitions(glassbot_sim PUBLIC GLASSBOT_SIM_CLOSED_LOOP=${GLASSBOT_SIM_CLOSED_LOOP})
set(GLASSBOT_SIM_CLOSED_LOOP ${GLASSBOT_SIM_CLOSED_LOOP} PARENT_SCOPE)
