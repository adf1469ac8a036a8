find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per source folder, built from tests/<folder>/*_test.cpp, which mirror the
# headers of <folder>/ file for file.
file(GLOB test_folders LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_folders})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(folder ${dir} NAME)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(sources)
    set(exe gnp_${folder}_tests)
    add_executable(${exe} ${sources})
    # A folder's tests link that folder and what it depends on; tests/cli links everything.
    if(folder STREQUAL "cli" OR folder STREQUAL "integration")
      gnp_link_framework(${exe})
    else()
      gnp_link_framework(${exe} ${folder})
    endif()
    target_link_libraries(${exe} PRIVATE GTest::gtest_main GTest::gmock)
    target_compile_definitions(${exe} PRIVATE GNP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              GNP_BINARY="$<TARGET_FILE:gnp>")
    gtest_discover_tests(${exe} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                         DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
  # Command-line scenarios: tests/<folder>/*.sh run against the built `gnp`.
  file(GLOB scripts CONFIGURE_DEPENDS ${dir}/*.sh)
  foreach(script ${scripts})
    get_filename_component(name ${script} NAME_WE)
    # Scenarios of the MPI transport exist only in builds that have it.
    if(name MATCHES "^mpi" AND NOT GNP_WITH_MPI)
      continue()
    endif()
    add_test(NAME Cli.${folder}.${name}
             COMMAND bash ${script} $<TARGET_FILE:gnp> ${PROJECT_SOURCE_DIR})
    set_tests_properties(Cli.${folder}.${name} PROPERTIES TIMEOUT 900)
  endforeach()
endforeach()
# ctest starts the costliest tests first only once it has timed them; on a clean build it would
# start the longest scenario last and run it alone at the end (2.5 of the 3 minutes of the
# sanitizer suite). Scenarios cost more than unit tests; the comparison most of all.
get_property(gnp_all_tests DIRECTORY PROPERTY TESTS)
foreach(t ${gnp_all_tests})
  if(t MATCHES "^Cli\\.")
    set_tests_properties(${t} PROPERTIES COST 10)
  endif()
endforeach()
if(TEST Cli.compare.compare_quick)
  set_tests_properties(Cli.compare.compare_quick PROPERTIES COST 1000)
endif()
