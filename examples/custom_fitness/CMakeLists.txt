# A fitness function written outside the framework (docs/fitness.md, "Adding one in C++"). Its
# source is compiled into every executable that should know it; the static registration object
# in it adds the plug-in to the registry at load time, like the framework's own plug-ins.

# The demo: finds the plug-in in the registry and scores scripted simulator episodes with it.
add_executable(example_custom_fitness main.cpp time_near_ball.cpp)
gnp_link_framework(example_custom_fitness fitness)
add_test(NAME example.custom_fitness COMMAND example_custom_fitness)
set_tests_properties(example.custom_fitness PROPERTIES TIMEOUT 300)

# The framework's conformance suite (tests/fitness/conformance_test.cpp) over every fitness
# function linked here, the example's included, plus the example's own unit test.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(example_custom_fitness_tests time_near_ball.cpp time_near_ball_test.cpp
                                            ${PROJECT_SOURCE_DIR}/tests/fitness/conformance_test.cpp)
gnp_link_framework(example_custom_fitness_tests fitness)
target_link_libraries(example_custom_fitness_tests PRIVATE GTest::gtest_main)
target_include_directories(example_custom_fitness_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(example_custom_fitness_tests TEST_PREFIX example.custom_fitness.
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
