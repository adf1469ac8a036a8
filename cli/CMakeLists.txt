# The default experiment of `gnp run` is compiled in, so a fresh binary runs it with no files:
# the flagship config once it exists, until then GNP-RL ball pursuit on the simulator.
set(GNP_DEFAULT_CONFIG configs/gnp-frl.json)
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${GNP_DEFAULT_CONFIG})
  set(GNP_DEFAULT_CONFIG configs/gnp-rl-pursuit.json)
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${GNP_DEFAULT_CONFIG})
file(READ ${PROJECT_SOURCE_DIR}/${GNP_DEFAULT_CONFIG} GNP_DEFAULT_CONFIG_TEXT)
configure_file(default_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp @ONLY)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
list(APPEND cli_sources ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp)
gnp_add_folder_library(cli SOURCES ${cli_sources} DEPENDS core fuzzy rl sim control evo replay fitness soccer compare
                       LINKS CLI11::CLI11)

add_executable(gnp main.cpp)
gnp_link_framework(gnp)
set_target_properties(gnp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
