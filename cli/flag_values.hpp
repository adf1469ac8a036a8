#pragma once
// Values of flags shared by several subcommands (`gnp sim`, `gnp eval`, `gnp replay`).

#include <string>

#include <nlohmann/json.hpp>

#include "sim/controller.hpp"
#include "sim/world.hpp"

namespace gnp::cli {

/// A plug-in reference given on the command line: an id, or a JSON object when the text starts
/// with '{'. Bad JSON is an input_error naming `flag`.
nlohmann::json plugin_flag(const std::string& text, const std::string& flag);

/// The controller of a resolved `--controller` reference, ready to drive: a `trained` controller
/// is trained now, in memory, and reported on stderr (control/model_store.hpp).
sim::controller_ptr controller_flag(const nlohmann::json& resolved);

/// The world of a `--world FILE` flag (the FIRA default when `file` is empty); errors name the
/// file and the field.
sim::world_def world_flag(const std::string& file);

}  // namespace gnp::cli
