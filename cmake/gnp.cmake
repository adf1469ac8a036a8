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
# Fuzzing needs coverage feedback from the whole framework, not only from the fuzz targets; the
# targets themselves link libFuzzer's driver (fuzz/CMakeLists.txt).
if(GNP_BUILD_FUZZ)
  target_compile_options(gnp_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Every folder is one OBJECT library, gnp_<folder>, declaring the folders it uses (DEPENDS).
# Executables link the object libraries directly, with their whole dependency closure, so the
# static registration objects of every plug-in are always linked in (an archive member nobody
# references would be dropped by the linker, and its plug-ins with it).
set_property(GLOBAL PROPERTY GNP_FOLDERS "")

function(gnp_add_folder_library folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LINKS" ${ARGN})
  set(target gnp_${folder})
  if(NOT ARG_SOURCES)
    # A folder without sources yet contributes nothing.
    return()
  endif()
  add_library(${target} OBJECT ${ARG_SOURCES})
  target_link_libraries(${target} PUBLIC gnp_options ${ARG_LINKS})
  foreach(dep ${ARG_DEPENDS})
    # A folder that does not exist yet (or has no sources yet) is skipped.
    if(TARGET gnp_${dep})
      target_link_libraries(${target} PUBLIC gnp_${dep})
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY GNP_FOLDERS ${folder})
  set_property(GLOBAL PROPERTY GNP_DEPENDS_${folder} ${ARG_DEPENDS})
endfunction()

# Links `target` with the given folders and everything they depend on; with no folders, with
# every folder of the framework.
function(gnp_link_framework target)
  set(pending ${ARGN})
  if(NOT pending)
    get_property(pending GLOBAL PROPERTY GNP_FOLDERS)
  endif()
  set(closure "")
  while(pending)
    list(POP_FRONT pending folder)
    if(folder IN_LIST closure)
      continue()
    endif()
    get_property(known GLOBAL PROPERTY GNP_FOLDERS)
    if(NOT folder IN_LIST known)
      continue()
    endif()
    list(APPEND closure ${folder})
    get_property(deps GLOBAL PROPERTY GNP_DEPENDS_${folder})
    list(APPEND pending ${deps})
  endwhile()
  foreach(folder ${closure})
    target_link_libraries(${target} PRIVATE gnp_${folder})
  endforeach()
endfunction()
