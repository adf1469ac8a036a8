#pragma once
// Stage `migrate`: the island model's synchronous migration.
//
// After every `islands.migration_interval` generations each island picks its emigrants with the
// selection policy (copies of evaluated individuals, fitness kept), all islands exchange them
// (island_link::all_gather of CBOR), and each island lets the immigrants from its sources in
// the topology replace natives chosen by the replacement policy. Immigrants keep their id,
// which names their island of birth (island_of_id), and their fitness.
//
// The stage runs right before `checkpoint` (resolving a config with `islands` puts it there),
// so the checkpoint holds the population after migration and a resumed run, which re-enters
// after the checkpoint stage, never migrates twice. What it did is left in
// `island_link::migration_record` for the manifest:
//   {"generation": g, "from": [island per immigrant], "ids": [...], "replaced": [ids replaced]}
// In a run without islands the stage does nothing.

#include <optional>

#include "core/islands/island_config.hpp"
#include "core/islands/island_link.hpp"
#include "core/islands/migration_policy.hpp"
#include "core/stage.hpp"

namespace gnp {

template <Genome G>
class migrate_stage final : public stage<G> {
 public:
  void run(engine_state<G>& s) override {
    if (s.islands == nullptr) return;
    island_link& link = *s.islands;
    link.migration_record = nullptr;
    if (!m_config) {
      m_config = island_config::from_json(s.config.at("islands"));
      m_select = emigrant_selection_registry().create(m_config->selection, "islands.selection");
      m_replace = replacement_registry().create(m_config->replacement, "islands.replacement");
    }
    const island_config& c = *m_config;
    if (!c.migrates_after(s.generation)) return;

    std::vector<double> fitness;
    fitness.reserve(s.pop.size());
    for (const auto& ind : s.pop)
      fitness.push_back(ind.fitness);
    rng pick = rng::stream(s.seed, {s.generation, tag("islands.emigrants")});
    nlohmann::json out = nlohmann::json::array();
    for (const std::size_t i : m_select(fitness, c.migrants, pick))
      out.push_back(s.pop[i]);
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(out);
    const auto all = link.all_gather(std::string(bytes.begin(), bytes.end()));

    const auto run_seed = s.config.at("seed").template get<std::uint64_t>();
    std::vector<individual<G>> incoming;
    nlohmann::json from = nlohmann::json::array(), ids = nlohmann::json::array();
    for (const std::size_t src : migration_sources(c, link.index(), run_seed, s.generation)) {
      const std::string& b = all.at(src);
      const nlohmann::json group = nlohmann::json::from_cbor(b.begin(), b.end());
      for (const auto& j : group) {
        incoming.push_back(j.get<individual<G>>());
        from.push_back(src);
        ids.push_back(incoming.back().id);
      }
    }
    rng place = rng::stream(s.seed, {s.generation, tag("islands.replace")});
    const auto slots = m_replace(fitness, incoming.size(), place);
    nlohmann::json replaced = nlohmann::json::array();
    for (std::size_t k = 0; k < incoming.size(); ++k) {
      replaced.push_back(s.pop[slots[k]].id);
      s.pop[slots[k]] = std::move(incoming[k]);
    }
    link.migration_record = {
        {"generation", s.generation}, {"from", from}, {"ids", ids}, {"replaced", replaced}};
  }

 private:
  std::optional<island_config> m_config;
  migration_policy m_select, m_replace;
};

}  // namespace gnp
