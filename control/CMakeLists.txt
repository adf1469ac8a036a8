file(GLOB_RECURSE control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(control_sources)
  gnp_add_folder_library(control SOURCES ${control_sources} DEPENDS core fuzzy rl sim)
endif()
