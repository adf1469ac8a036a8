file(GLOB_RECURSE evo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(evo SOURCES ${evo_sources} DEPENDS core rl sim control)
