# The Python module `glassbot` (pybind11): build/<preset>/python/glassbot is the package
# (PYTHONPATH=build/release/python), `cmake --install` copies it to GLASSBOT_PYTHON_INSTALL_DIR.
set(GLASSBOT_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the glassbot package (relative to the prefix)")

# NO_EXTRAS: no LTO, whose link warns (GCC 12 -Wstringop-overflow false positives in std::string)
pybind11_add_module(glassbot_python MODULE NO_EXTRAS src/module.cpp src/sim_bindings.cpp)
set_target_properties(glassbot_python PROPERTIES
  OUTPUT_NAME _glassbot
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/glassbot)
target_compile_options(glassbot_python PRIVATE ${GLASSBOT_WARNINGS})
target_link_libraries(glassbot_python PRIVATE
  glassbot::base glassbot::scenes glassbot::render glassbot::detector glassbot::sim)

# the pure-Python parts beside the extension, so the build tree is an importable package
set(GLASSBOT_PYTHON_FILES __init__.py datagen.py torch_data.py)
foreach(file ${GLASSBOT_PYTHON_FILES})
  configure_file(glassbot/${file} ${CMAKE_CURRENT_BINARY_DIR}/glassbot/${file} COPYONLY)
  install(FILES glassbot/${file} DESTINATION ${GLASSBOT_PYTHON_INSTALL_DIR}/glassbot)
endforeach()
install(TARGETS glassbot_python LIBRARY DESTINATION ${GLASSBOT_PYTHON_INSTALL_DIR}/glassbot)

if(GLASSBOT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
