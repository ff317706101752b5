glassbot_add_test(scenes_test
  SOURCES scene_test.cpp primitives_test.cpp mesh_io_test.cpp loader_test.cpp fittings_test.cpp
          shipped_scenes_test.cpp
  LIBS glassbot::scenes)
glassbot_add_test(texture_test
  SOURCES texture_test.cpp
  LIBS glassbot::scenes)
glassbot_add_test(synth2d_test
  SOURCES synth2d_test.cpp
  LIBS glassbot::scenes)
glassbot_add_test(datagen_spec_test
  SOURCES datagen_spec_test.cpp
  LIBS glassbot::scenes nlohmann_json::nlohmann_json)
