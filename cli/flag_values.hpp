#pragma once
// Values of flags shared by several subcommands (`gnp sim`, `gnp eval`).

#include <string>

#include <nlohmann/json.hpp>

#include "sim/world.hpp"

namespace gnp::cli {

/// A plug-in reference given on the command line: an id, or a JSON object when the text starts
/// with '{'. Bad JSON is an input_error naming `flag`.
nlohmann::json plugin_flag(const std::string& text, const std::string& flag);

/// The world of a `--world FILE` flag (the FIRA default when `file` is empty); errors name the
/// file and the field.
sim::world_def world_flag(const std::string& file);

}  // namespace gnp::cli
