# Test suites, one folder per library; fuzz harnesses in fuzz/; benchmarks in bench/.
add_subdirectory(detector)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(GLASSBOT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The ThreadSanitizer build (the tsan preset) runs only the tests that run threads (its test
# preset's filter names them). They are compiled into one executable of their own, so that build
# compiles the libraries and these five files, and none of the other test files.
if(GLASSBOT_TSAN)
  glassbot_add_test(threads_test
    SOURCES detector/detector_test.cpp render/renderer_test.cpp sim/closed_loop_test.cpp
            sim/frame_worker_test.cpp sim/sweep_test.cpp
    LIBS glassbot::sim glassbot::render glassbot::detector glassbot::scenes
         nlohmann_json::nlohmann_json ${OpenCV_LIBS})
  target_include_directories(threads_test PRIVATE
    ${PROJECT_SOURCE_DIR}/detector/src ${PROJECT_SOURCE_DIR}/sim/src)
endif()
