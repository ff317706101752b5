# The pytest suite of the Python module, one CTest test per file (PythonTest.NAME), run from the
# source root by Debian's interpreter against the module in this build tree.
# Not under the sanitizer presets (asan and tsan build no module: GLASSBOT_BUILD_PYTHON OFF):
# an instrumented module needs the sanitizer runtime preloaded into /usr/bin/python3
# (LD_PRELOAD=libasan.so) and LeakSanitizer then reports the interpreter's own allocations; the
# C++ the module calls is covered by the C++ suites under those presets.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  return()
endif()
set(GLASSBOT_PYTEST_FILES render detect episode datagen memory)
foreach(name ${GLASSBOT_PYTEST_FILES})
  add_test(NAME PythonTest.${name}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(PythonTest.${name} PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GLASSBOT_CLI=$<TARGET_FILE:glassbot>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
