file(GLOB_RECURSE rl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(rl SOURCES ${rl_sources} DEPENDS core)
