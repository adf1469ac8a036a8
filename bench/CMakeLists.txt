# Google Benchmark micro-benchmarks: bench/<name>_bench.cpp -> gnp_bench_<name>.
# The whole-generation suites live in the library folders and run through `gnp bench`.
find_package(benchmark REQUIRED)
find_library(GNP_FUZZYLITE_LIBRARY fuzzylite)
# Eigen is no dependency of the framework (no source of it pays for Eigen: docs/fuzzy.md); only
# the fuzzy benchmark's comparison of Eigen's arrays with the engine's loop over the samples uses
# it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})
  set(exe gnp_bench_${name})
  add_executable(${exe} ${source})
  gnp_link_framework(${exe})
  target_link_libraries(${exe} PRIVATE benchmark::benchmark)
  target_compile_definitions(${exe} PRIVATE GNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  # fuzzylite is only an oracle: it is linked into the benchmark that compares against it.
  if(name STREQUAL "fuzzy")
    if(NOT GNP_FUZZYLITE_LIBRARY)
      message(FATAL_ERROR "libfuzzylite-dev is needed for gnp_bench_fuzzy (scripts/deps.sh test)")
    endif()
    # Eigen only for the comparison of its arrays with the engine's loop over the samples.
    target_link_libraries(${exe} PRIVATE ${GNP_FUZZYLITE_LIBRARY} Eigen3::Eigen)
  endif()
  # That every benchmark still runs to its end (a few iterations each, timings not looked at):
  # a benchmark that throws is a lost measurement, found only when someone wants the figure.
  if(GNP_BUILD_TESTS)
    add_test(NAME Bench.${name}.runs COMMAND ${exe} --benchmark_min_time=0.001)
  endif()
endforeach()
