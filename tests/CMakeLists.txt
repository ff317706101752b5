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
# compiles the libraries and these six files, and none of the other test files.
#
# The datagen tests run with TSan's deadlock detector off. Each of their renders compiles new
# shaders, and TSan's detector then counts more than the 64 locks a thread may hold (it stops
# with an internal CHECK inside LLVM's MCJIT under llvmpipe): the reports before it name
# mutexes as held that were already destroyed, all Mesa's, and they add up render by render.
# Races stay checked in them, as in every test here.
if(GLASSBOT_TSAN)
  glassbot_add_test(threads_test NO_DISCOVERY
    SOURCES detector/detector_test.cpp render/renderer_test.cpp sim/closed_loop_test.cpp
            sim/frame_worker_test.cpp sim/sweep_test.cpp sim/datagen_test.cpp
    LIBS glassbot::sim glassbot::render glassbot::detector glassbot::scenes
         nlohmann_json::nlohmann_json ${OpenCV_LIBS})
  target_include_directories(threads_test PRIVATE
    ${PROJECT_SOURCE_DIR}/detector/src ${PROJECT_SOURCE_DIR}/sim/src)
  glassbot_discover_tests(threads_test FILTER -DatagenTest.*)
  glassbot_discover_tests(threads_test FILTER DatagenTest.*
    ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 detect_deadlocks=0 suppressions=${PROJECT_SOURCE_DIR}/tests/tsan.supp")
endif()
