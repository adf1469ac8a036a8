# Examples of extending gnp from outside the framework's folders. They are built and tested with
# the tests (GNP_BUILD_TESTS), so they keep compiling as the framework changes.
add_subdirectory(custom_fitness)
