glassbot_add_test(scenes_test
  SOURCES scene_test.cpp primitives_test.cpp mesh_io_test.cpp loader_test.cpp shipped_scenes_test.cpp
  LIBS glassbot::scenes)
