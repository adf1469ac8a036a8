file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/command.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
gnp_add_folder_library(cli SOURCES ${cli_sources} DEPENDS core fuzzy rl sim control evo fitness
                       LINKS CLI11::CLI11)

add_executable(gnp main.cpp)
gnp_link_framework(gnp)
set_target_properties(gnp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
