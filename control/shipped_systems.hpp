#pragma once
// The fuzzy systems shipped under configs/fuzzy/, compiled into the binary.
//
// Controllers name their systems by path (`configs/fuzzy/flc-pursuit.fll`). `load_fuzzy_system`
// reads the file when it exists, so an edited copy is picked up while calibrating; a shipped path
// that does not exist relative to the working directory falls back to the copy compiled in, so
// the shipped controllers work from any directory.

#include <span>
#include <string>
#include <string_view>

#include "fuzzy/system.hpp"

namespace gnp::control {

struct shipped_file {
  std::string_view path;  ///< relative to the source tree, e.g. `configs/fuzzy/flc-pursuit.fll`
  std::string_view text;  ///< the FLL text
};

/// Every shipped FLL file, sorted by path.
std::span<const shipped_file> shipped_fuzzy_files() noexcept;

/// The compiled-in text of a shipped path, or an empty view.
std::string_view shipped_text(std::string_view path) noexcept;

/// A validated system from `path` (FLL for `.fll`, JSON for `.json`), or from the compiled-in
/// copy of a shipped path that does not exist on disk. Throws `gnp::input_error` naming the file
/// (and the line) for a missing file or a bad system.
fuzzy::system load_fuzzy_system(const std::string& path);

}  // namespace gnp::control
