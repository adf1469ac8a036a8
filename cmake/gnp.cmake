# Shared build settings and helpers for the gnp folders.

add_library(gnp_options INTERFACE)
target_compile_options(gnp_options INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off
                                             -fno-fast-math)
target_include_directories(gnp_options INTERFACE ${PROJECT_SOURCE_DIR})
if(GNP_WERROR)
  target_compile_options(gnp_options INTERFACE -Werror)
endif()
if(GNP_SANITIZE)
  target_compile_options(gnp_options INTERFACE -fsanitize=${GNP_SANITIZE} -fno-omit-frame-pointer
                                               -fno-sanitize-recover=all)
  target_link_options(gnp_options INTERFACE -fsanitize=${GNP_SANITIZE})
endif()

# Every folder is one OBJECT library, gnp_<folder>. Executables link all of them directly so
# the static registration objects of every plug-in are always linked in (an archive member
# nobody references would be dropped by the linker, and its plug-ins with it).
set_property(GLOBAL PROPERTY GNP_FOLDER_LIBRARIES "")

function(gnp_add_folder_library folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  set(target gnp_${folder})
  add_library(${target} OBJECT ${ARG_SOURCES})
  target_link_libraries(${target} PUBLIC gnp_options ${ARG_LINKS})
  set_property(GLOBAL APPEND PROPERTY GNP_FOLDER_LIBRARIES ${target})
endfunction()

function(gnp_link_framework target)
  get_property(libs GLOBAL PROPERTY GNP_FOLDER_LIBRARIES)
  target_link_libraries(${target} PRIVATE ${libs})
endfunction()
