# Helpers that give every library, test and benchmark the same shape.

# -Wsubobject-linkage: a unity batch #includes each source, so GCC takes a source's own class
# (Renderer::Impl) for a header's and warns of its fields whose types are private to the file
set(GLASSBOT_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter -Wno-subobject-linkage)

# glassbot_add_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds glassbot_NAME (alias glassbot::NAME) with NAME/include as its public include dir.
function(glassbot_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(glassbot_${name} STATIC ${ARG_SOURCES})
  add_library(glassbot::${name} ALIAS glassbot_${name})
  target_include_directories(glassbot_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(glassbot_${name} PRIVATE ${GLASSBOT_WARNINGS})
  target_link_libraries(glassbot_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # linked into the Python module, a shared object (executables keep their flags)
  set_target_properties(glassbot_${name} PROPERTIES POSITION_INDEPENDENT_CODE ${GLASSBOT_BUILD_PYTHON})
endfunction()

# glassbot_add_test(NAME SOURCES ... LIBS ...)
# One GoogleTest executable, registered test by test with CTest. Tests run from the source
# root so that shipped files (scenes/, detector/models/, tests/data/) resolve by relative path.
function(glassbot_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(GLASSBOT_TSAN)  # OpenCV's loops off TBB, whose synchronisation TSan cannot see
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/tsan_serial_opencv.cpp)
    target_link_libraries(${name} PRIVATE ${OpenCV_LIBS})
  endif()
  target_compile_options(${name} PRIVATE ${GLASSBOT_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    GLASSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLASSBOT_CLI="$<TARGET_FILE:glassbot>")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600)
endfunction()

# glassbot_add_benchmark(NAME SOURCES ... LIBS ...)
function(glassbot_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${GLASSBOT_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GLASSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
