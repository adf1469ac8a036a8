# Soccer evaluation: controllers on scored scenarios, the GNP soccer problem, run directories,
# the test battery and the after-run test.
file(GLOB soccer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(soccer SOURCES ${soccer_sources} DEPENDS core sim fuzzy control evo fitness)
