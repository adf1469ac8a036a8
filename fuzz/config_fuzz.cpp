// Experiment configs, as `gnp config validate FILE` reads them (and `gnp run --config FILE`
// before it starts): loaded (cli::load_config, JSON with comments), resolved against the genome
// kind, the plug-in registries and their schemas (cli::resolve_config_from), built
// (make_experiment), and identified (config_identity_hash), as the command prints it. None of
// that trains a trained node (a run does, when it starts), so every input goes the whole way.

#include <cstddef>
#include <cstdint>
#include <string>

#include "cli/run_support.hpp"
#include "core/experiment.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = gnp::fuzz::input_file(data, size, "config.json").string();
  gnp::fuzz::refusing([&] {
    const nlohmann::json raw = gnp::cli::load_config(file);
    const nlohmann::json resolved = gnp::cli::resolve_config_from(raw, file);
    gnp::make_experiment(resolved);
    (void)gnp::config_identity_hash(resolved);
    (void)resolved.at("genome").at("id").get<std::string>();
    (void)resolved.at("problem").at("id").get<std::string>();
  });
  return 0;
}
