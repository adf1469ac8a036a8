# The shipped fuzzy systems (configs/fuzzy/*.fll) are compiled in, so controllers that name them
# work from any directory (see control/shipped_systems.hpp).
file(GLOB control_fll CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/fuzzy/*.fll)
list(SORT control_fll)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${control_fll})
set(GNP_SHIPPED_ENTRIES "")
foreach(fll ${control_fll})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${fll})
  file(READ ${fll} text)
  string(APPEND GNP_SHIPPED_ENTRIES "    {\"${rel}\", R\"gnpfll(${text})gnpfll\"},\n")
endforeach()
configure_file(shipped_systems_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shipped_systems_data.cpp
               @ONLY)

file(GLOB_RECURSE control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(control_sources)
  gnp_add_folder_library(control SOURCES ${control_sources}
                         ${CMAKE_CURRENT_BINARY_DIR}/shipped_systems_data.cpp
                         DEPENDS core fuzzy rl sim)
endif()
