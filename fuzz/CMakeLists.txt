# libFuzzer targets, one per kind of file a user hands to `gnp` (docs/fuzzing.md). Each calls the
# entry points the command line calls on that input; `gnp::input_error` is the expected refusal,
# anything else escaping (another exception, a crash, a sanitizer report, a leak) is a finding.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GNP_BUILD_FUZZ needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++")
endif()

# name, folders it links (with their dependency closure), extra sources
function(gnp_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "FOLDERS;SOURCES" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE gnp_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  gnp_link_framework(${name} ${ARG_FOLDERS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set_property(GLOBAL APPEND PROPERTY GNP_FUZZ_TARGETS ${name})
endfunction()

# Every plug-in the command line registers that a config, checkpoint or model can name: the
# folders below cli/ (compare/ and replay/ register none).
set(gnp_fuzz_all_plugins core fuzzy rl sim control evo fitness soccer)

gnp_add_fuzz_target(fll_reader_fuzz FOLDERS fuzzy)
# `gnp config validate` loads and resolves through cli/run_support.cpp; that file and the
# embedded default config it refers to are compiled in rather than the whole of cli/ (CLI11 and
# every command).
gnp_add_fuzz_target(config_fuzz FOLDERS ${gnp_fuzz_all_plugins}
                    SOURCES ${PROJECT_SOURCE_DIR}/cli/run_support.cpp
                            ${PROJECT_BINARY_DIR}/cli/default_config.cpp)
gnp_add_fuzz_target(checkpoint_fuzz FOLDERS ${gnp_fuzz_all_plugins})
gnp_add_fuzz_target(model_fuzz FOLDERS ${gnp_fuzz_all_plugins})
gnp_add_fuzz_target(start_file_fuzz FOLDERS sim)

get_property(gnp_fuzz_targets GLOBAL PROPERTY GNP_FUZZ_TARGETS)
add_custom_target(gnp_fuzz DEPENDS ${gnp_fuzz_targets})
