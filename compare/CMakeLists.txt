# The experiment suite (`gnp compare`): config, plan, run, report, hypothesis tests.
file(GLOB compare_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(compare SOURCES ${compare_sources} DEPENDS core sim control evo fitness
                       soccer replay LINKS Boost::headers)
