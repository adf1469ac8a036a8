# The replay page's template (replay/page/: HTML, CSS, JS) is compiled in, so `gnp replay` writes
# a self-contained page from any directory. Each file goes in as raw string chunks (ISO C++ only
# promises string literals of 65536 characters).
set(GNP_REPLAY_ENTRIES "")
foreach(name replay.html replay.css replay.js)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/page/${name})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} text)
  string(LENGTH "${text}" size)
  set(chunks "")
  set(offset 0)
  if(size GREATER 240000)
    message(FATAL_ERROR "replay/page/${name} is larger than the 8 chunks page_template_data.cpp.in holds")
  endif()
  while(offset LESS size)
    string(SUBSTRING "${text}" ${offset} 30000 chunk)
    string(APPEND chunks "R\"gnppage(${chunk})gnppage\", ")
    math(EXPR offset "${offset} + 30000")
  endwhile()
  string(APPEND GNP_REPLAY_ENTRIES "    {\"${name}\", {${chunks}}},\n")
endforeach()
configure_file(page_template_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page_template_data.cpp @ONLY)

file(GLOB replay_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
gnp_add_folder_library(replay SOURCES ${replay_sources}
                       ${CMAKE_CURRENT_BINARY_DIR}/page_template_data.cpp DEPENDS core sim evo)
