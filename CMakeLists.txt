cmake_minimum_required(VERSION 3.20)
project(kin VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Kinematics of particle trajectories from sheared granular flows")

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/KinWarnings.cmake)
include(cmake/KinLibrary.cmake)

option(KIN_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(KIN_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(KIN_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
# The Python module, against Debian's interpreter (a pyenv python3 first on PATH has no numpy).
# Not under the sanitizers: Python would have to be started with their runtime preloaded.
option(KIN_PYTHON "Build the Python module kin (pybind11)" ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python module is built for")
if(KIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(ZLIB REQUIRED)
# HDF5 from its static library: Debian's shared one loads libcurl and some thirty libraries
# behind it (for an S3 driver kin never opens), and loading them was three fifths of the start
# of every kin process (20.4 -> 7.8 ms: bench/README.md, "Tool start"). The static library's
# own dependencies are named here; --as-needed leaves out those nothing calls (curl, crypto).
set(HDF5_USE_STATIC_LIBRARIES ON)
find_package(HDF5 REQUIRED COMPONENTS C)
set(kin_hdf5_dependencies ${HDF5_C_LIBRARIES})
list(REMOVE_ITEM kin_hdf5_dependencies ${HDF5_C_LIBRARY_hdf5})
set_property(TARGET hdf5::hdf5 APPEND PROPERTY INTERFACE_LINK_LIBRARIES ${kin_hdf5_dependencies})
add_link_options(LINKER:--as-needed)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_subdirectory(libkin)
add_subdirectory(formats)
add_subdirectory(sim)
if(KIN_PYTHON AND NOT KIN_SANITIZE)
  set(PYBIND11_FINDPYTHON ON)  # CMake's FindPython, which takes Python_EXECUTABLE
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND EXISTS ${Python_EXECUTABLE})
    add_subdirectory(python)
  else()
    message(STATUS "kin: the Python module is not built (needs pybind11-dev, python3-dev and ${Python_EXECUTABLE})")
    set(KIN_PYTHON OFF)
  endif()
endif()

if(PROJECT_IS_TOP_LEVEL)
  find_package(CLI11 REQUIRED)
  add_subdirectory(tools)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
  if(KIN_FUZZ)
    add_subdirectory(fuzz)
  endif()
  if(KIN_BENCH)
    find_package(benchmark QUIET)
  endif()
  if(KIN_BENCH AND benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# The package config: find_package(kin) gives kin::kin, kin::formats and kin::sim.
include(CMakePackageConfigHelpers)
install(EXPORT kinTargets NAMESPACE kin:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kin)
configure_package_config_file(cmake/kinConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/kinConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kin)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kinConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kinConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/kinConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kin)
