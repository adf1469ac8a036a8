#pragma once
// The controller id `gnp-run`: an individual of a finished (or running) GNP run, driving as a
// plain controller, so an evolved program can be tested and compared like any other:
//
//   {"id": "gnp-run", "params": {"run": "runs/flagship", "rank": 1}}
//
// `rank` 1 is the fittest individual of the run's newest valid checkpoint. It runs as the test
// battery tests individuals (soccer::test_program): no online learning and greedy sub-node
// choice unless `online` is true, so on the battery it scores exactly as the run's own test.

#include <filesystem>

#include "sim/controller.hpp"

namespace gnp::soccer {

/// The program of the `rank`-th fittest individual (1-based) of the newest valid checkpoint of
/// `run_dir`. Throws input_error naming the directory or the rank.
sim::controller_ptr run_individual_controller(const std::filesystem::path& run_dir,
                                              std::size_t rank, bool online);

}  // namespace gnp::soccer
