#pragma once
// The trained nodes of a GNP node library, and node models trained with the run's seed.
//
// A library entry whose processing node drives a `trained` controller names the training config
// of its model inline:
//
//   {"id": "controller", "name": "frl_pursuit", "params": {"controller": {"id": "trained",
//     "params": {"train": {...a gnp train config without "seed"...}}}}}
//
// When that training config gives no `seed`, the seed is derived, as the config is resolved,
// from the run's seed and the entry's name (its id when it has none):
//
//   seed = derive_key(run_seed, {tag("soccer.node_training"), tag(name)}) >> 32
//
// (SplitMix64 folding, core/rng.hpp; 32 bits, so it reads the same in every JSON tool). The
// derived seed is written into the resolved config (RUN/config.json), so the model's key (the
// SHA-256 of its training config, control/model_store.hpp) differs from seed to seed:
// `gnp run --seed 7` and seed s of `gnp compare` train their own node models, and nodes of the
// same name and config in two methods of one seed are the same model. A training config that
// gives a `seed` keeps it (a fixed model shared by every seed, e.g. the after-run test's
// references, which are not library entries and are never derived).
//
// The derivation is registered as a config preparer of the `gnp` genome kind
// (core/experiment.hpp), so it applies wherever a config is resolved.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gnp::soccer {

/// Calls `f(train, name)` for the inline training config of every trained node in the library of
/// `config` (a raw or resolved experiment config), in library order; `name` is the entry's name
/// (its id when it has none). Anything that is not of that shape is passed over.
void for_each_node_training(nlohmann::json& config,
                            const std::function<void(nlohmann::json&, const std::string&)>& f);

/// `config` with the JSON merge patch `patch` applied to every inline training config of its
/// trained nodes (what the patch sets is checked when the config is resolved).
nlohmann::json patch_node_training(nlohmann::json config, const nlohmann::json& patch);

/// The training seed of the trained node `name` in a run with seed `run_seed`.
std::uint64_t node_training_seed(std::uint64_t run_seed, std::string_view name) noexcept;

/// `config` with the seed of every seedless inline training config of a trained node filled in.
nlohmann::json derive_node_training_seeds(nlohmann::json config, std::uint64_t run_seed);

}  // namespace gnp::soccer
