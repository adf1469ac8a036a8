# The fitness-function interface and its plug-ins (functions/).
file(GLOB_RECURSE fitness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(fitness SOURCES ${fitness_sources} DEPENDS core sim fuzzy control)
