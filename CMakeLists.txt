cmake_minimum_required(VERSION 3.25)
project(granclock VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(GRANCLOCK_BUILD_TESTS "Build the test suite" ON)
option(GRANCLOCK_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(GRANCLOCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRANCLOCK_NATIVE "Tune for the build machine (-march=native)" OFF)
option(GRANCLOCK_PYTHON "Build the Python module (import granclock; docs/PYTHON.md)" ON)

# The libraries link into the Python module as well as into the program, so they are
# position-independent; without semantic interposition, -fPIC inlines and calls as the default
# -fPIE does (the engine's speed is unchanged: docs/PERFORMANCE.md).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

include(cmake/Warnings.cmake)

find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # header-only: eigenvalues, QR (flux/Dynamics)

find_package(PkgConfig REQUIRED)
if(GRANCLOCK_PYTHON)
  # Debian's interpreter, whose packages (python3-numpy, python3-pytest) scripts/install-deps
  # installs, before any other python3 on the PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)  # python3-dev
  find_package(pybind11 CONFIG REQUIRED)                                    # pybind11-dev
endif()

pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)  # checkpoint checksums (libxxhash-dev)

# Random123 is header-only and ships no CMake package.
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
add_library(random123 INTERFACE)
target_include_directories(random123 SYSTEM INTERFACE ${RANDOM123_INCLUDE_DIR})

add_subdirectory(src)
if(GRANCLOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANCLOCK_BUILD_BENCH)
  find_package(benchmark REQUIRED)  # libbenchmark-dev (scripts/install-deps)
  add_subdirectory(bench)
endif()
