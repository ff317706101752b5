# Every third-party dependency, found once for the whole build; all come from Debian packages
# that scripts/setup installs.
find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio dnn)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)

# Debian's BulletConfig.cmake carries relative paths; its pkg-config file is correct.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

if(GLASSBOT_BUILD_PYTHON)
  # Debian's interpreter, whose python3-numpy the module is for (not a pyenv first on PATH)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

if(GLASSBOT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(GLASSBOT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
