# Test suites, one folder per library; benchmarks in bench/.
add_subdirectory(detector)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(cli)
if(GLASSBOT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
