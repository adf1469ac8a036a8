#pragma once
// What the fuzz targets share: the input handed over as the file the command line would read,
// and the rule that `gnp::input_error` is the expected, clean refusal of bad input. Any other
// exception is left to escape, so libFuzzer reports it (as an abort) with the input that threw.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace gnp::fuzz {

/// Writes `data` to `name` in a folder of this process under the temporary directory (the
/// entry points under test take a path, and some choose the format by its extension).
inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size,
                                        const std::string& name) {
  // Removed when the process ends normally; one that crashed leaves it with the input.
  static const struct folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("gnp-fuzz-" + std::to_string(getpid()));
    folder() { std::filesystem::create_directories(path); }
    ~folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } dir;
  const std::filesystem::path file = dir.path / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

/// With GNP_FUZZ_VERBOSE set, refusals are printed: what a seed or a kept input reaches.
inline void report_refusal(const char* what) {
  static const bool verbose = std::getenv("GNP_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "refused: %s\n", what);
}

/// Runs `f`, treating an input_error as the expected outcome of bad input.
template <class F>
void refusing(F&& f) {
  try {
    f();
  } catch (const gnp::input_error& e) {
    report_refusal(e.what());
  }
}

}  // namespace gnp::fuzz
