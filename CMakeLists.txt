# glassbot: a simulation testbed for detecting and avoiding semi-transparent obstacles.
cmake_minimum_required(VERSION 3.25)
project(glassbot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLASSBOT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GLASSBOT_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(GLASSBOT_FUZZ "Link the fuzz harnesses with libFuzzer (clang; the fuzz preset)" OFF)
option(GLASSBOT_TSAN "Tests built for ThreadSanitizer (the tsan preset): OpenCV runs serially" OFF)
option(GLASSBOT_BUILD_PYTHON "Build the Python module glassbot (pybind11) in build/*/python" ON)

include(cmake/GlassbotDependencies.cmake)
include(cmake/GlassbotTargets.cmake)

add_subdirectory(base)
add_subdirectory(detector)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(cli)

if(GLASSBOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# after enable_testing, so that its pytest suite is registered
if(GLASSBOT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
