file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(core SOURCES ${core_sources}
                       LINKS TBB::tbb nlohmann_json::nlohmann_json Threads::Threads)
