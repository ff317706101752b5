# glassbot::scenes: the scene model, its YAML loader, meshes (assimp), procedural textures.
glassbot_add_library(scenes
  SOURCES
    src/scene.cpp
    src/primitives.cpp
    src/mesh_io.cpp
    src/yaml_reader.cpp
    src/loader.cpp
    src/scene_checks.cpp
    src/fittings.cpp
    src/image_ops.cpp
    src/texture.cpp
    src/dirt.cpp
    src/synth2d.cpp
    src/datagen_spec.cpp
    src/datagen_fittings.cpp
  PUBLIC_DEPS Eigen3::Eigen glassbot::base ${OpenCV_LIBS} yaml-cpp
  PRIVATE_DEPS assimp::assimp nlohmann_json::nlohmann_json)

# Regenerates the lathed meshes in scenes/meshes/ (see scenes/README.md).
add_executable(glassbot_make_meshes tools/make_meshes.cpp)
target_compile_options(glassbot_make_meshes PRIVATE ${GLASSBOT_WARNINGS})
target_link_libraries(glassbot_make_meshes PRIVATE glassbot::scenes)
