# Fuzz harnesses, one per reader of user files (README: Fuzzing, sanitizers and the soak). With
# GLASSBOT_FUZZ (the `fuzz` preset, clang) each links libFuzzer; otherwise each links
# replay_main.cpp. Either way CTest replays the committed corpus and the regression inputs.

# glassbot_add_fuzzer(NAME SOURCES ... LIBS ...): executable fuzz_NAME and test FuzzReplay.NAME
# over tests/fuzz/corpus/NAME and tests/data/fuzz/NAME.
function(glassbot_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(GLASSBOT_FUZZ)
    add_executable(fuzz_${name} ${ARG_SOURCES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(replay_flags -runs=0)
  else()
    add_executable(fuzz_${name} ${ARG_SOURCES} replay_main.cpp)
    set(replay_flags)
  endif()
  target_compile_options(fuzz_${name} PRIVATE ${GLASSBOT_WARNINGS})
  target_compile_definitions(fuzz_${name} PRIVATE GLASSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
    list(APPEND dirs ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
  endif()
  add_test(NAME FuzzReplay.${name} COMMAND fuzz_${name} ${replay_flags} ${dirs}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(FuzzReplay.${name} PROPERTIES TIMEOUT 600)
endfunction()

glassbot_add_fuzzer(scene SOURCES fuzz_scene.cpp LIBS glassbot::scenes)
glassbot_add_fuzzer(mesh SOURCES fuzz_mesh.cpp LIBS glassbot::scenes)
glassbot_add_fuzzer(sweep SOURCES fuzz_sweep.cpp LIBS glassbot::sim)
glassbot_add_fuzzer(datagen SOURCES fuzz_datagen.cpp LIBS glassbot::scenes)
glassbot_add_fuzzer(reward_model SOURCES fuzz_reward_model.cpp LIBS glassbot::detector)
glassbot_add_fuzzer(image SOURCES fuzz_image.cpp LIBS glassbot::detector ${OpenCV_LIBS})
glassbot_add_fuzzer(onnx SOURCES fuzz_onnx.cpp LIBS glassbot::detector ${OpenCV_LIBS})
