file(GLOB_RECURSE fuzzy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(fuzzy SOURCES ${fuzzy_sources} DEPENDS core LINKS muparser::muparser)
