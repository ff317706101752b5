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

# glassbot_discover_tests(TARGET [FILTER GTEST_FILTER] [ENVIRONMENT VAR=VALUE ...])
# Registers a GoogleTest executable's tests (those FILTER selects, all without one) with CTest,
# each run from the source root so that shipped files (scenes/, detector/models/, tests/data/)
# resolve by relative path, with ENVIRONMENT set for it.
function(glassbot_discover_tests target)
  cmake_parse_arguments(ARG "" "FILTER" "ENVIRONMENT" ${ARGN})
  set(properties TIMEOUT 600)
  if(ARG_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  set(filter)
  if(ARG_FILTER)
    set(filter TEST_FILTER ${ARG_FILTER})
  endif()
  gtest_discover_tests(${target}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    ${filter}
    PROPERTIES ${properties})
endfunction()

# glassbot_add_test(NAME SOURCES ... LIBS ... [NO_DISCOVERY])
# One GoogleTest executable, registered test by test with CTest (glassbot_discover_tests), unless
# NO_DISCOVERY leaves that to the caller.
function(glassbot_add_test name)
  cmake_parse_arguments(ARG "NO_DISCOVERY" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(GLASSBOT_TSAN)  # OpenCV made ready for TSan: loops off TBB, statics made before threads
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/tsan_opencv.cpp)
    target_link_libraries(${name} PRIVATE ${OpenCV_LIBS})
  endif()
  target_compile_options(${name} PRIVATE ${GLASSBOT_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    GLASSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLASSBOT_CLI="$<TARGET_FILE:glassbot>")
  if(NOT ARG_NO_DISCOVERY)
    glassbot_discover_tests(${name})
  endif()
endfunction()

# glassbot_add_benchmark(NAME SOURCES ... LIBS ...)
function(glassbot_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${GLASSBOT_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GLASSBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
