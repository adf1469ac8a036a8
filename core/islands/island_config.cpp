#include "core/islands/island_config.hpp"

#include "core/error.hpp"
#include "core/islands/migration_policy.hpp"
#include "core/rng.hpp"
#include "core/schema.hpp"

namespace gnp {

namespace {

const schema& islands_schema() {
  static const schema s = [] {
    schema t;
    t.integer("count", 4, 1, 4096, "islands; with MPI, one per rank (mpirun -np count)");
    t.integer("migration_interval", 10, 1, std::nullopt,
              "migrate after every this many generations");
    t.integer("migrants", 2, 0, std::nullopt,
              "individuals sent along each edge of the topology per migration; 0: isolated");
    t.string("topology", "ring", {"ring", "fully_connected", "random"},
             "ring: from island i-1; fully_connected: from all others; random: from one other "
             "island drawn at each migration");
    t.any("selection", "best", "who emigrates: a policy {id, params} (best, random)");
    t.any("replacement", "worst", "whom immigrants replace: a policy {id, params} (worst, random)");
    t.number("timeout_seconds", 600, 1, std::nullopt,
             "wait at most this long for the other islands, then fail (not part of the identity)");
    return t;
  }();
  return s;
}

}  // namespace

nlohmann::json resolve_islands(const nlohmann::json& given, std::size_t population_size,
                               long long keep_last) {
  if (!given.is_null() && !given.is_object())
    throw input_error("islands", "must be an object, got " + given.dump());
  nlohmann::json out = islands_schema().resolve(given, "islands");
  out["selection"] =
      emigrant_selection_registry().resolve(out.at("selection"), "islands.selection");
  out["replacement"] = replacement_registry().resolve(out.at("replacement"), "islands.replacement");
  const auto count = out.at("count").get<std::size_t>();
  const auto migrants = out.at("migrants").get<std::size_t>();
  const std::size_t sources = out.at("topology") == "fully_connected" ? count - 1 : 1;
  if (count > 1 && migrants * sources >= population_size)
    throw input_error("islands.migrants",
                      "an island would receive " + std::to_string(migrants * sources) +
                          " immigrants per migration (" + std::to_string(migrants) + " from " +
                          std::to_string(sources) +
                          " island(s)), which must be less than "
                          "population_size " +
                          std::to_string(population_size));
  if (keep_last < 3)
    throw input_error("checkpoint.keep_last",
                      "must be >= 3 with islands (the newest complete manifest must outlive the "
                      "next checkpoints), got " +
                          std::to_string(keep_last));
  return out;
}

std::vector<std::pair<std::string, std::string>> island_field_docs() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& p : islands_schema().params())
    out.emplace_back("/islands/" + p.name, p.doc);
  return out;
}

island_config island_config::from_json(const nlohmann::json& r) {
  island_config c;
  c.count = r.at("count").get<std::size_t>();
  c.migration_interval = r.at("migration_interval").get<std::size_t>();
  c.migrants = r.at("migrants").get<std::size_t>();
  const std::string t = r.at("topology").get<std::string>();
  c.topology = t == "ring"              ? island_topology::ring
               : t == "fully_connected" ? island_topology::fully_connected
                                        : island_topology::random;
  c.selection = r.at("selection");
  c.replacement = r.at("replacement");
  c.timeout_seconds = r.at("timeout_seconds").get<double>();
  return c;
}

std::uint64_t island_seed(std::uint64_t run_seed, std::size_t index) noexcept {
  return derive_key(run_seed, {tag("island"), static_cast<std::uint64_t>(index)});
}

std::vector<std::size_t> migration_sources(const island_config& c, std::size_t index,
                                           std::uint64_t run_seed, std::uint64_t generation) {
  const std::size_t k = c.count;
  if (k < 2) return {};
  switch (c.topology) {
    case island_topology::ring:
      return {(index + k - 1) % k};
    case island_topology::fully_connected: {
      std::vector<std::size_t> out;
      for (std::size_t j = 1; j < k; ++j)
        out.push_back((index + k - j) % k);
      return out;
    }
    case island_topology::random: {
      rng r = rng::stream(run_seed, {generation, index, tag("islands.topology")});
      return {(index + 1 + static_cast<std::size_t>(r.below(k - 1))) % k};
    }
  }
  return {};
}

}  // namespace gnp
