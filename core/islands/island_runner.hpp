#pragma once
// Runs an island model: one engine per island, each evaluating with its own parallel_executor
// (`run_request::threads` threads per island), meeting the others at migrations and stop
// decisions through an island_link.
//
// In process (`gnp run --islands K`): K threads, one island each, joined by an in_process_hub.
// Distributed (`mpirun -np K gnp run`): one island per rank, this process's island on the link
// given (core/islands/mpi_link.hpp). Both write the layout of core/islands/manifest.hpp, the
// same bytes for the same config and seed.
//
// Exit status: 0 when a stop criterion ended the run, 128 + signal when a signal did. A failure
// of any island (an exception, a lost rank) ends every island with an error.

#include <string>

#include <nlohmann/json.hpp>

#include "core/experiment.hpp"
#include "core/islands/island_link.hpp"

namespace gnp {

/// A new in-process island run in `request.settings.dir` (config.json already written there).
int run_islands_in_process(const nlohmann::json& resolved, const run_request& request);

/// Continues an in-process island run from its newest complete manifest. `islands`: the island
/// count asked for on the command line, or 0; another count than the run's is an input_error.
int resume_islands_in_process(const nlohmann::json& resolved, const run_request& request,
                              std::size_t islands);

/// This process's island of a distributed run: a new run (`checkpoint` null) or a resume from
/// `checkpoint`, the island's document of the chosen manifest. `resume_command` is printed in the
/// message after a signal. Only island 0 prints.
int run_linked_island(const nlohmann::json& resolved, const run_request& request, island_link& link,
                      const nlohmann::json* checkpoint, const std::string& resume_command);

}  // namespace gnp
