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
# Unity builds: every target compiles its sources in batches of 8 as one unit each, so the headers
# they share (Eigen, OpenCV, Bullet, CLI11, nlohmann-json, GoogleTest) are parsed and their inline
# code generated once a batch: 44 % less compile time for the libraries and the executable
# (release: 436 s -> 245 s of CPU). Names private to a file must therefore be unique in its target.
option(GLASSBOT_UNITY_BUILD "Compile each target in unity batches (CMAKE_UNITY_BUILD)" ON)
set(CMAKE_UNITY_BUILD ${GLASSBOT_UNITY_BUILD})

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
