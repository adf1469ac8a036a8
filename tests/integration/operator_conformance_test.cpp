// The variation operator contract (core/operators.hpp), on every registered crossover and
// mutation (moves included) of every genome type: it builds from its defaults against a default
// space; from the same parents and stream it makes the same children, which the space accepts
// and which survive a JSON round trip with their hash; apply_into makes what apply makes; a
// move confined to no units moves as apply does; a parameter it does not have is refused by
// name.

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core/genomes/real_vector.hpp"
#include "core/operators.hpp"
#include "evo/gnp_genome.hpp"
#include "evo/gnp_space.hpp"
#include "tests/integration/conformance_support.hpp"

namespace gnp {
namespace {

using nlohmann::json;

template <Genome G>
const typename G::space_type& default_space() {
  static const typename G::space_type s(G::space_type::param_schema().resolve(json::object(), ""));
  return s;
}

template <Genome G>
G random_genome(std::uint64_t seed) {
  rng r = rng::stream(seed, {tag("operator-conformance")});
  return default_space<G>().random(r);
}

/// The space accepts `g`, and `g` comes back from JSON with the same hash.
template <Genome G>
void expect_sound(const G& g, const std::string& id) {
  EXPECT_NO_THROW(default_space<G>().validate(g)) << id;
  const json j = g;
  const G back = j.get<G>();
  EXPECT_EQ(json(back), j) << id;
  EXPECT_EQ(genome_hash(back), genome_hash(g)) << id;
}

template <Genome G>
struct CrossoverConformance : ::testing::TestWithParam<std::string> {
  void check() {
    const auto& space = default_space<G>();
    const auto op = crossover_registry<G>().create(GetParam(), "crossover", space);
    const auto again = crossover_registry<G>().create(GetParam(), "crossover", space);
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const G a = random_genome<G>(2 * seed), b = random_genome<G>(2 * seed + 1);
      rng r1(seed), r2(seed), r3(seed);
      const auto [c1, c2] = op->apply(a, b, r1);
      const auto [d1, d2] = again->apply(a, b, r2);
      EXPECT_EQ(json(c1), json(d1)) << GetParam() << " seed " << seed;
      EXPECT_EQ(json(c2), json(d2)) << GetParam() << " seed " << seed;
      G e1 = a, e2 = b;
      op->apply_into(a, b, e1, e2, r3);
      EXPECT_EQ(json(e1), json(c1)) << GetParam() << " apply_into, seed " << seed;
      EXPECT_EQ(json(e2), json(c2)) << GetParam() << " apply_into, seed " << seed;
      expect_sound(c1, GetParam());
      expect_sound(c2, GetParam());
    }
  }
};

template <Genome G>
struct MutationConformance : ::testing::TestWithParam<std::string> {
  void check() {
    const auto& space = default_space<G>();
    const auto op = mutation_registry<G>().create(GetParam(), "mutation", space);
    const auto again = mutation_registry<G>().create(GetParam(), "mutation", space);
    bool changed = false;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const G parent = random_genome<G>(seed);
      G a = parent, b = parent, c = parent;
      rng r1(seed), r2(seed), r3(seed);
      op->apply(a, r1);
      again->apply(b, r2);
      op->apply_within(c, r3, {});
      EXPECT_EQ(json(a), json(b)) << GetParam() << " seed " << seed;
      EXPECT_EQ(json(c), json(a)) << GetParam() << " apply_within no units, seed " << seed;
      expect_sound(a, GetParam());
      changed = changed || json(a) != json(parent);
    }
    EXPECT_TRUE(changed) << GetParam() << " changed none of 20 genomes with its defaults";
  }
};

#define GNP_OPERATOR_SUITES(G, Name)                                                            \
  using Name##Crossover = CrossoverConformance<G>;                                              \
  TEST_P(Name##Crossover, DeterministicSoundChildren) {                                         \
    check();                                                                                    \
  }                                                                                             \
  TEST_P(Name##Crossover, AParameterItDoesNotHaveIsRefusedByName) {                             \
    conformance::refuses_an_unknown_parameter(crossover_registry<G>(), GetParam(), "crossover", \
                                              default_space<G>());                              \
  }                                                                                             \
  INSTANTIATE_TEST_SUITE_P(Registered, Name##Crossover,                                         \
                           ::testing::ValuesIn(crossover_registry<G>().ids()),                  \
                           conformance::param_name);                                            \
  using Name##Mutation = MutationConformance<G>;                                                \
  TEST_P(Name##Mutation, DeterministicSoundAndMoving) {                                         \
    check();                                                                                    \
  }                                                                                             \
  TEST_P(Name##Mutation, AParameterItDoesNotHaveIsRefusedByName) {                              \
    conformance::refuses_an_unknown_parameter(mutation_registry<G>(), GetParam(), "mutation",   \
                                              default_space<G>());                              \
  }                                                                                             \
  INSTANTIATE_TEST_SUITE_P(Registered, Name##Mutation,                                          \
                           ::testing::ValuesIn(mutation_registry<G>().ids()),                   \
                           conformance::param_name)

GNP_OPERATOR_SUITES(real_vector, RealVector);
GNP_OPERATOR_SUITES(evo::gnp_genome, Gnp);

TEST(OperatorConformance, EveryGenomeTypeHasOperatorsInTheSuite) {
  EXPECT_FALSE(crossover_registry<real_vector>().ids().empty());
  EXPECT_FALSE(mutation_registry<real_vector>().ids().empty());
  EXPECT_FALSE(crossover_registry<evo::gnp_genome>().ids().empty());
  EXPECT_FALSE(mutation_registry<evo::gnp_genome>().ids().empty());
}

}  // namespace
}  // namespace gnp
