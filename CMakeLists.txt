cmake_minimum_required(VERSION 3.25)
project(bulkshift VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BULKSHIFT_GUI "Build the Qt6 desktop application bulkshift-gui" OFF)
option(BULKSHIFT_OPENMP "Use OpenMP in the DEM core" ON)
option(BULKSHIFT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BULKSHIFT_WERROR "Treat warnings as errors (CI)" OFF)
option(BULKSHIFT_TESTS "Build the tests" ON)
option(BULKSHIFT_BENCH "Build the Google Benchmark programs" ON)
# PDF reports through Qt (gui/pdf, bulkshift_pdf): also `bulkshift assess --format pdf`.
option(BULKSHIFT_PDF "Build the Qt PDF report renderer (gui/pdf) and link it into the CLI" ${BULKSHIFT_GUI})
option(BULKSHIFT_NATIVE "Tune for the build machine (-march=native); off for portable binaries" OFF)
# `mpirun -np N bulkshift sweep ...` spreads the cases over the ranks (cli/sweep_mpi.cpp, docs/mpi.md).
option(BULKSHIFT_MPI "Build bulkshift sweep with MPI (OpenMPI) to spread its cases over ranks" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings and floating point: no FMA contraction, so that every code path that computes
# the same expression gives the same bits (thread-count determinism, docs/architecture.md).
add_library(bulkshift_flags INTERFACE)
target_compile_options(bulkshift_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -ffp-contract=off $<$<BOOL:${BULKSHIFT_WERROR}>:-Werror>
  $<$<BOOL:${BULKSHIFT_NATIVE}>:-march=native>)
if(BULKSHIFT_SANITIZE)
  # (core/CMakeLists.txt leaves UBSan's per-access checks out of the DEM integrator's sources.)
  target_compile_options(bulkshift_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(bulkshift_flags INTERFACE -fsanitize=address,undefined)
endif()
# Test programs whose own code only drives what they test (subprocesses, parsers, the rule
# engine's fixtures, widgets): compiled without optimisation (-O0 after the build type's -O3 or
# -O2), which compiles them 2.4x faster; the code under test is built as every other target.
add_library(bulkshift_driver_flags INTERFACE)
target_compile_options(bulkshift_driver_flags INTERFACE -O0)

include(cmake/Precompiled.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
if(BULKSHIFT_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
if(BULKSHIFT_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the deprecated C++ bindings
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

add_subdirectory(core)
add_subdirectory(rules)
add_subdirectory(assess)
if(BULKSHIFT_PDF OR BULKSHIFT_GUI)
  add_subdirectory(gui/pdf)  # bulkshift-gui always renders PDF through it
endif()
add_subdirectory(cli)
if(BULKSHIFT_GUI)
  add_subdirectory(gui)
endif()
if(BULKSHIFT_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BULKSHIFT_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
