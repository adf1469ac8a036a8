// The conformance suite every registered fitness function runs (its id taken from the registry,
// so a new plug-in gets it by registering): clones give identical results and are independent,
// the resolved parameters round-trip through JSON to the same results, scoring a fixed scripted
// set of simulator episodes is deterministic and finite, and bad parameters are refused with a
// message naming the field. Any executable that links this file runs it over the fitness
// functions linked with it (examples/custom_fitness does).

#include <cctype>
#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "fitness/fitness_function.hpp"
#include "sim/controller.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace gnp::fitness {
namespace {

// Forwards each step to every fitness function given, in order.
class forwarder final : public sim::step_observer {
 public:
  explicit forwarder(std::vector<fitness_function*> fs) : m_fs(std::move(fs)) {}
  void on_step(const sim::observation& before, const sim::command& cmd,
               const sim::observation& after) override {
    for (fitness_function* f : m_fs)
      f->observe(before, cmd, after);
  }

 private:
  std::vector<fitness_function*> m_fs;
};

struct scripted {
  const char* controller;
  const char* scenario;
  std::uint64_t index;
};

// Pursuit reaches and respawns balls, random driving from near a wall touches walls and
// reverses, idle stands still: between them every per-step path of the shipped functions runs.
constexpr scripted episodes[] = {{"pursue", "random", 0},
                                 {"pursue", "random", 1},
                                 {"random", "near-wall", 0},
                                 {"random", "random", 2},
                                 {"idle", "random", 3}};
constexpr std::uint64_t seed = 20240611;

// Scores the scripted episodes with every function in `fs` at once (each sees the same steps).
std::vector<std::vector<episode_score>> score_all(const std::vector<fitness_function*>& fs) {
  static const sim::world_def world;
  sim::episode_options options;
  options.steps = 360;
  sim::episode_runner runner(world, options);
  forwarder fwd(fs);
  sim::episode_hooks hooks;
  hooks.observer = &fwd;
  std::vector<std::vector<episode_score>> out(fs.size());
  for (const scripted& e : episodes) {
    const auto sc = sim::scenario_registry().create(e.scenario, "scenario", world);
    const auto ctrl = sim::controller_registry().create(e.controller, "controller");
    for (fitness_function* f : fs)
      f->begin();
    runner.run(*sc, *ctrl, seed, e.index, hooks);
    for (std::size_t k = 0; k < fs.size(); ++k)
      out[k].push_back(fs[k]->finish());
  }
  return out;
}

std::vector<episode_score> score(fitness_function& f) {
  return score_all({&f}).front();
}

// Bit-for-bit equality, NaN equal to NaN.
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

void expect_same(const std::vector<episode_score>& a, const std::vector<episode_score>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t e = 0; e < a.size(); ++e) {
    EXPECT_TRUE(same_bits(a[e].score, b[e].score))
        << "episode " << e << ": " << a[e].score << " vs " << b[e].score;
    ASSERT_EQ(a[e].objectives.size(), b[e].objectives.size()) << "episode " << e;
    for (std::size_t k = 0; k < a[e].objectives.size(); ++k)
      EXPECT_TRUE(same_bits(a[e].objectives[k], b[e].objectives[k]))
          << "episode " << e << " objective " << k << ": " << a[e].objectives[k] << " vs "
          << b[e].objectives[k];
  }
}

class FitnessConformance : public testing::TestWithParam<std::string> {
 protected:
  fitness_function_ptr make() const { return fitness_function_registry().create(GetParam(), "f"); }
  const registry<fitness_function_ptr>::entry& entry() const {
    return fitness_function_registry().at(GetParam(), "f");
  }
};

TEST_P(FitnessConformance, ScoresAreFiniteAndObjectivesNamed) {
  auto f = make();
  const std::vector<std::string> names = f->objective_names();
  EXPECT_FALSE(names.empty());
  const std::set<std::string> distinct(names.begin(), names.end());
  EXPECT_EQ(distinct.size(), names.size()) << "objective names must be unique";
  for (const auto& n : names)
    EXPECT_FALSE(n.empty());
  const auto scores = score(*f);
  std::set<double> seen;
  for (const auto& s : scores) {
    EXPECT_TRUE(std::isfinite(s.score));
    EXPECT_EQ(s.objectives.size(), names.size());
    seen.insert(s.score);
  }
  // A function that ignored what happened would score the pursuer, the random driver and the
  // idle robot alike.
  EXPECT_GT(seen.size(), 1u) << "every scripted episode scored " << scores.front().score;
}

TEST_P(FitnessConformance, ScoringIsDeterministicAndBeginStartsOver) {
  auto a = make();
  auto b = make();
  const auto first = score(*a);
  expect_same(first, score(*b));
  // The same instance again: begin() must forget the previous episodes.
  expect_same(first, score(*a));
}

TEST_P(FitnessConformance, ClonesGiveIdenticalResultsAndAreIndependent) {
  auto original = make();
  auto fresh_clone = original->clone();
  const auto expected = score(*original);
  auto used_clone = original->clone();
  expect_same(expected, score(*fresh_clone));
  expect_same(expected, score(*used_clone));
  // Driven side by side on the same steps, clones must not share mutable state.
  auto c1 = original->clone();
  auto c2 = c1->clone();
  const auto both = score_all({c1.get(), original.get(), c2.get()});
  for (const auto& s : both)
    expect_same(expected, s);
  EXPECT_EQ(c1->objective_names(), original->objective_names());
}

TEST_P(FitnessConformance, ResolvedParametersRoundTripThroughJson) {
  const nlohmann::json resolved = fitness_function_registry().resolve(GetParam(), "f");
  EXPECT_EQ(resolved.at("id"), GetParam());
  EXPECT_TRUE(resolved.at("params").is_object());
  EXPECT_EQ(fitness_function_registry().resolve(resolved, "f"), resolved)
      << "resolving is not idempotent";
  const nlohmann::json reread = nlohmann::json::parse(resolved.dump());
  auto from_json = fitness_function_registry().create(reread, "f");
  auto from_id = make();
  EXPECT_EQ(from_json->objective_names(), from_id->objective_names());
  expect_same(score(*from_id), score(*from_json));
}

TEST_P(FitnessConformance, UnknownParameterIsRefusedByName) {
  try {
    fitness_function_registry().create({{"id", GetParam()}, {"params", {{"no_such_parameter", 1}}}},
                                       "fitness");
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("fitness.params.no_such_parameter"), std::string::npos)
        << e.what();
  }
}

TEST_P(FitnessConformance, WrongTypesAreRefusedByName) {
  for (const param_spec& p : entry().schema.params()) {
    nlohmann::json bad;
    switch (p.type) {
      case param_type::number:
      case param_type::integer:
      case param_type::boolean:
        bad = "not a value";
        break;
      case param_type::string:
        bad = 12;
        break;
      case param_type::array:
      case param_type::object:
        bad = true;
        break;
      case param_type::any:
        continue;  // checked by the function itself
    }
    try {
      fitness_function_registry().create({{"id", GetParam()}, {"params", {{p.name, bad}}}},
                                         "fitness");
      ADD_FAILURE() << p.name << " = " << bad.dump() << " was accepted";
    } catch (const input_error& e) {
      EXPECT_NE(std::string(e.what()).find("fitness.params." + p.name), std::string::npos)
          << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, FitnessConformance,
                         testing::ValuesIn(fitness_function_registry().ids()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace gnp::fitness
