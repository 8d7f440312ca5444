cmake_minimum_required(VERSION 3.25)
project(tarsus VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Environment-specific evolution of 3D-printable robot legs")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(TARSUS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(TARSUS_TOP_LEVEL ON)
endif()

option(TARSUS_BUILD_TESTS "Build the GoogleTest suite" ${TARSUS_TOP_LEVEL})
option(TARSUS_BUILD_BENCH "Build the Google Benchmark kernels" ${TARSUS_TOP_LEVEL})
option(TARSUS_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TARSUS_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(TARSUS_WITH_OPENMP "Use OpenMP inside physics kernels" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TarsusHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
if(TARSUS_WITH_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
# MPI evaluator (run/mpi_evaluator.cpp, `--mpi`): on by default when MPI is found.
find_package(MPI QUIET COMPONENTS CXX)
option(TARSUS_WITH_MPI "Build the MPI evaluator (tarsus evolve/experiment --mpi)" ${MPI_CXX_FOUND})
if(TARSUS_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/tarsus/core/version.hpp @ONLY)

# Modules, in dependency order (each may use only the ones above it).
foreach(module core genome shape fea robot env sim evo run analysis)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/tarsus/${module}/CMakeLists.txt)
    add_subdirectory(src/tarsus/${module})
  endif()
endforeach()

add_subdirectory(apps/tarsus)

if(TARSUS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TARSUS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TARSUS_FUZZ)
  add_subdirectory(fuzz)
endif()
