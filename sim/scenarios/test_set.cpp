#include "sim/scenarios/test_set.hpp"

#include "sim/scenarios/random.hpp"

namespace gnp::sim {

test_set_scenario::test_set_scenario(const world_def& world, std::uint64_t count,
                                     std::uint64_t list_seed)
    : m_place(world, 0.05, 0.3) {
  const random_scenario generator(world, 0.05, 0.3);
  m_starts.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i)
    m_starts.push_back(generator.start(list_seed, i));
}

start_state test_set_scenario::start(std::uint64_t, std::uint64_t episode_index) const {
  return m_starts[episode_index % m_starts.size()];
}

namespace {
[[maybe_unused]] const bool test_set_scenario_registered = [] {
  scenario_registry().add(
      {"test-set",
       "a fixed held-out list of starts for reports (independent of the run seed); episode i "
       "uses start i mod count",
       gnp::schema()
           .integer("count", 20, 1, 100000, "number of starts in the list")
           .integer("list_seed", static_cast<long long>(test_set_scenario::default_seed), 0, {},
                    "seed the list is generated from"),
       [](const nlohmann::json& p, const world_def& w) -> scenario_ptr {
         return std::make_unique<test_set_scenario>(
             w, static_cast<std::uint64_t>(p.at("count").get<long long>()),
             static_cast<std::uint64_t>(p.at("list_seed").get<long long>()));
       }});
  return true;
}();
}  // namespace

}  // namespace gnp::sim
