cmake_minimum_required(VERSION 3.20)
project(gnp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(gnp_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(gnp_top_level ON)
endif()

option(GNP_BUILD_TESTS "Build the GoogleTest suites" ${gnp_top_level})
option(GNP_BUILD_BENCH "Build the benchmarks" ${gnp_top_level})
option(GNP_WERROR "Treat warnings as errors" OFF)
option(GNP_WITH_MPI "Build the MPI island transport" OFF)
option(GNP_UNITY_BUILD "Compile each target as one batch of its sources (faster clean builds)" OFF)
set(GNP_SANITIZE "" CACHE STRING "Sanitizers: empty, 'address,undefined' or 'thread'")
# libFuzzer targets (fuzz/, docs/fuzzing.md): clang only, and built with AddressSanitizer and
# UndefinedBehaviorSanitizer unless other sanitizers are asked for.
option(GNP_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(GNP_BUILD_FUZZ AND NOT GNP_SANITIZE)
  set(GNP_SANITIZE "address,undefined" CACHE STRING
      "Sanitizers: empty, 'address,undefined' or 'thread'" FORCE)
endif()

include(cmake/gnp.cmake)

# Most of a clean build is spent instantiating and optimising the same nlohmann/json and
# GoogleTest templates in every file; one batch per target does it once, which halves the
# build. The scripts turn it on; an incremental build of one edited file is faster without it.
if(GNP_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)
endif()

find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# Header-only Boost.Math: the Student t distribution of the hypothesis tests in compare/.
find_package(Boost 1.74 REQUIRED)
# muParser evaluates the formulas of fuzzylite's Function terms (fuzzy/formula.cpp).
find_package(muparser 2.3 REQUIRED)

# Order follows the dependency direction of the layout: a folder only uses folders above it.
add_subdirectory(core)
# The MPI island transport (core/islands/mpi_link.cpp) is compiled in only on request; the
# default build needs no MPI. Only that file sees MPI's headers and flags; the rest of the
# framework just links the library.
if(GNP_WITH_MPI)
  # Only the C API is used; the deprecated C++ bindings stay out.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set_source_files_properties(core/islands/mpi_link.cpp TARGET_DIRECTORY gnp_core PROPERTIES
                              COMPILE_DEFINITIONS GNP_WITH_MPI
                              INCLUDE_DIRECTORIES "${MPI_CXX_INCLUDE_DIRS}")
  target_link_libraries(gnp_core PUBLIC $<LINK_ONLY:MPI::MPI_CXX>)
endif()
foreach(folder fuzzy rl sim control evo replay fitness soccer compare)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
add_subdirectory(cli)

if(GNP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
    add_subdirectory(examples)
  endif()
endif()
if(GNP_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(GNP_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
