#include "evo/gnp_program.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "tests/evo/test_util.hpp"

// Counts heap allocations, to show that a control step allocates nothing. The replacement
// pairs malloc with free, which GCC cannot see through once inlined.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace gnp::evo {
namespace {

using namespace test;

const char* k_library = R"({"library": [
    {"id": "ball-angle", "count": 1}, {"id": "forward-fast", "count": 1},
    {"id": "turn-left-large", "count": 1}, {"id": "turn-right-large", "count": 1},
    {"id": "stop", "count": 1}, {"id": "ball-distance", "count": 1}]})";

/// Steers towards the ball: right -> turn right, ahead -> forward, left -> turn left.
gnp_genome steering() {
  gnp_genome g;
  g.nodes = {start(1), node(node_type::judgment, 1, {sub("ball-angle", {4, 4, 2, 3, 3})}),
             node(node_type::processing, 5, {sub("forward-fast", {1}, 0.0, 0.5)}),
             node(node_type::processing, 5, {sub("turn-left-large", {1}, 0.0, 0.5)}),
             node(node_type::processing, 5, {sub("turn-right-large", {1}, 0.0, 0.5)})};
  return g;
}

sim::observation ball_at(double angle_deg, double distance_m = 0.5) {
  sim::observation o;
  o.ball_angle_deg = angle_deg;
  o.ball_distance_m = distance_m;
  return o;
}

nlohmann::json params_with(const char* extra) {
  nlohmann::json p = nlohmann::json::parse(k_library);
  p.update(nlohmann::json::parse(extra));
  return p;
}

TEST(GnpProgram, AJudgmentThenAProcessingFillTheDefaultBudget) {
  const gnp_space s = space_from(k_library);
  gnp_program p(s, steering());
  p.reset({});
  EXPECT_EQ(p.act(ball_at(0.0)), sim::command::steer(0.9, 0.0));
  EXPECT_EQ(p.act(ball_at(40.0)), sim::command::steer(0.9, 12.0));
  EXPECT_EQ(p.act(ball_at(-100.0)), sim::command::steer(0.9, -12.0));
  EXPECT_EQ(p.current_node(), 1u);
  // Visits: node 0 once per episode, the judgment every step, each action once.
  EXPECT_EQ(p.node_visits(), (std::vector<std::uint64_t>{1, 3, 1, 1, 1}));
}

TEST(GnpProgram, TheNextStepResumesWhereTheLastStopped) {
  gnp_space s(params_with(R"({"judgment_time": 1, "processing_time": 1, "step_budget": 1})"));
  gnp_genome g = steering();
  for (auto& n : g.nodes)
    if (n.type != node_type::start) n.time_delay = 1;
  gnp_program p(s, g);
  p.reset({});
  // One node per step: the judgment alone keeps the last command (stop at the start).
  EXPECT_EQ(p.act(ball_at(0.0)), sim::command::stop());
  EXPECT_EQ(p.current_node(), 2u);
  EXPECT_EQ(p.act(ball_at(90.0)), sim::command::steer(0.9, 0.0));
  EXPECT_EQ(p.current_node(), 1u);
  EXPECT_EQ(p.act(ball_at(90.0)), sim::command::steer(0.9, 0.0));
  EXPECT_EQ(p.act(ball_at(90.0)), sim::command::steer(0.9, 12.0));
  // A new episode starts over at the start node's successor with the robot stopped.
  p.reset({});
  EXPECT_EQ(p.current_node(), 1u);
}

TEST(GnpProgram, ALargerBudgetRunsSeveralNodesAndTurnsKeepTheSpeed) {
  gnp_space s(params_with(R"({"step_budget": 10})"));
  gnp_genome g;
  g.nodes = {start(1), node(node_type::processing, 5, {sub("forward-fast", {2}, 0.0, 0.5)}),
             node(node_type::processing, 5, {sub("turn-left-large", {3}, 0.0, 0.5)}),
             node(node_type::processing, 5, {sub("stop", {1})})};
  gnp_program p(s, g);
  p.reset({});
  // forward(5) + turn(5) = 10: the turn keeps the forward speed.
  EXPECT_EQ(p.act(ball_at(0.0)), sim::command::steer(0.9, 12.0));
  EXPECT_EQ(p.current_node(), 3u);
  // stop(5) + forward(5): the last processing node decides.
  EXPECT_EQ(p.act(ball_at(0.0)), sim::command::steer(0.9, 0.0));
}

TEST(GnpProgram, ForwardsLearningToTheNodeFunctionsThatLearn) {
  // One learning controller node behind a start node; GNP-RL itself is off.
  const gnp_space learning = space_from(R"({"library": [{"id": "controller", "count": 2,
      "params": {"controller": {"id": "fuzzy-rl", "params": {"mode": "learning",
        "learner": {"alpha": 0.5, "policy": {"schedule": {"start": 0.0}}}}},
      "reward": "pursuit"}}]})");
  gnp_genome g;
  g.nodes = {start(1), node(node_type::processing, 5, {sub("controller", {2})}),
             node(node_type::processing, 5, {sub("controller", {1})})};
  gnp_program p(learning, g, {});
  p.reset({});
  EXPECT_TRUE(p.learns());
  // Learning changes what the node does later in the episode (it kept its Q-table).
  gnp_program frozen_copy(p);
  for (int step = 0; step < 50; ++step) {
    const sim::observation before = ball_at(60.0), after = ball_at(55.0);
    p.act(before);
    p.learn(after, 0.0);
  }
  const gnp_space frozen = space_from(
      R"({"library": [{"id": "controller", "count": 2, "params": {"controller": "fuzzy-rl"}}]})");
  gnp_program q(frozen, g, {});
  q.reset({});
  EXPECT_FALSE(q.learns());
  EXPECT_NE(p.act(ball_at(60.0)), frozen_copy.act(ball_at(60.0)));
}

TEST(GnpProgram, TheGuardEndsEndlessJudgmentLoops) {
  gnp_space s(params_with(R"({"judgment_time": 0, "max_nodes_per_step": 10})"));
  gnp_genome g;
  g.nodes = {start(1), node(node_type::judgment, 0, {sub("ball-angle", {2, 2, 2, 2, 2})}),
             node(node_type::judgment, 0, {sub("ball-distance", {1, 1, 1})}),
             node(node_type::processing, 5, {sub("stop", {1})})};
  gnp_program p(s, g);
  p.reset({});
  EXPECT_EQ(p.act(ball_at(0.0)), sim::command::stop());
  EXPECT_EQ(p.guard_trips(), 1u);
  EXPECT_EQ(p.node_visits()[1] + p.node_visits()[2], 10u);
  EXPECT_EQ(p.node_visits()[3], 0u);
}

/// Node 2 has two processing alternatives: forward (q 1) and stop (q 0).
gnp_genome two_choices() {
  gnp_genome g;
  g.nodes = {
      start(1), node(node_type::judgment, 1, {sub("ball-distance", {2, 2, 2}, 0.0)}),
      node(node_type::processing, 5, {sub("forward-fast", {1}, 1.0, 0.5), sub("stop", {1}, 0.0)})};
  return g;
}

const char* k_two = R"({"library": [{"id": "ball-distance", "count": 1},
    {"id": "forward-fast", "count": 1}, {"id": "stop", "count": 0}], "sub_nodes": 2})";

TEST(GnpProgram, GreedyChoiceFollowsTheQValues) {
  gnp_space s(nlohmann::json::parse(k_two));
  rl_options rl;
  rl.set_epsilon(0.0);
  gnp_program p(s, two_choices(), rl);
  p.reset({});
  for (int k = 0; k < 5; ++k)
    EXPECT_EQ(p.act(ball_at(0.0)), sim::command::steer(0.9, 0.0));
  gnp_genome g = two_choices();
  g.nodes[2].subs[1].q = 2.0;
  gnp_program stopper(s, g, rl);
  stopper.reset({});
  EXPECT_EQ(stopper.act(ball_at(0.0)), sim::command::stop());
}

TEST(GnpProgram, GreedyTiesAreBrokenBySeededDrawsNotByOrder) {
  gnp_space s(nlohmann::json::parse(k_two));
  gnp_genome g = two_choices();
  g.nodes[2].subs[1].q = g.nodes[2].subs[0].q;  // forward and stop tie
  const rl_options rl = rl_options{}.frozen();
  int stops = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    gnp_program p(s, g, rl);
    p.reset({seed, 0});
    stops += p.act(ball_at(0.0)) == sim::command::stop();
  }
  EXPECT_NEAR(stops / 400.0, 0.5, 0.08);
  // The same seed gives the same choice.
  gnp_program a(s, g, rl), b(s, g, rl);
  a.reset({5, 0});
  b.reset({5, 0});
  EXPECT_EQ(a.act(ball_at(0.0)), b.act(ball_at(0.0)));
}

TEST(GnpProgram, EpsilonExploresUniformly) {
  gnp_space s(nlohmann::json::parse(k_two));
  rl_options rl;
  rl.set_epsilon(0.5);
  gnp_program p(s, two_choices(), rl);
  p.reset({7, 0});
  int stops = 0;
  for (int k = 0; k < 4000; ++k)
    stops += p.act(ball_at(0.0)) == sim::command::stop();
  // Stop is chosen when exploring picks it: probability 0.25.
  EXPECT_NEAR(stops / 4000.0, 0.25, 0.03);
}

TEST(GnpProgram, SarsaUpdatesAlongTheExecutedSequence) {
  gnp_space s(nlohmann::json::parse(k_two));
  rl_options rl;
  rl.learning = true;
  rl.set_epsilon(0.0);
  rl.learner.alpha = 0.5;
  rl.learner.gamma = 0.9;
  gnp_program p(s, two_choices(), rl);
  EXPECT_TRUE(p.learns());
  p.reset({});
  p.act(ball_at(0.0));  // judgment (q 0) then forward (q 1): Q(j) += 0.5 (0 + 0.9 - 0)
  EXPECT_DOUBLE_EQ(p.q_values()[1], 0.45);
  p.learn({}, 1.0);
  p.act(ball_at(0.0));  // Q(forward) += 0.5 (1 + 0.9 * 0.45 - 1)
  EXPECT_DOUBLE_EQ(p.q_values()[2], 1.0 + 0.5 * (1.0 + 0.9 * 0.45 - 1.0));
  EXPECT_DOUBLE_EQ(p.q_values()[3], 0.0);
  gnp_genome g = two_choices();
  p.write_back(g);
  EXPECT_DOUBLE_EQ(g.nodes[2].subs[0].q, p.q_values()[2]);
  EXPECT_EQ(p.to_json().at("q").size(), 4u);
}

TEST(GnpProgram, SarsaLambdaSpreadsTheErrorBackwards) {
  gnp_space s(nlohmann::json::parse(k_two));
  rl_options rl;
  rl.learning = true;
  rl.set_epsilon(0.0);
  rl.learner.alpha = 0.5;
  rl.learner.gamma = 1.0;
  rl.learner.lambda = 0.5;
  gnp_genome g = two_choices();
  g.nodes[2].subs[0].q = 0.0;
  gnp_program p(s, g, rl);
  p.reset({});
  p.act(ball_at(0.0));  // j -> forward: delta 0
  p.learn({}, 2.0);
  // forward -> j: delta 2 with e(j) = 0.5, e(fwd) = 1: Q(j) = 0.5, Q(fwd) = 1; traces halve.
  // j -> forward in the same step: delta = 1 - 0.5 with e(j) = 1.25, e(fwd) = 0.5.
  p.act(ball_at(0.0));
  EXPECT_DOUBLE_EQ(p.q_values()[1], 0.5 + 0.5 * 0.5 * 1.25);
  EXPECT_DOUBLE_EQ(p.q_values()[2], 1.0 + 0.5 * 0.5 * 0.5);
}

TEST(GnpProgram, LearningOffLeavesQValuesAlone) {
  gnp_space s(nlohmann::json::parse(k_two));
  gnp_program p(s, two_choices(), rl_options{});
  EXPECT_FALSE(p.learns());
  p.reset({});
  for (int k = 0; k < 10; ++k)
    p.act(ball_at(0.0));
  EXPECT_EQ(p.q_values(), (std::vector<double>{0.0, 0.0, 1.0, 0.0}));
}

TEST(GnpProgram, FuzzyJudgmentsDrawByMembership) {
  gnp_space s(params_with(R"({"fuzzy_judgments": true, "fuzzy_width": 0.5})"));
  gnp_program p(s, steering());
  p.reset({3, 0});
  // Threshold 15 deg: ramp half-width 0.25 * 30 = 7.5 deg; at 15 deg both branches are 1/2,
  // at 10 deg "left" has membership 1/6.
  auto left_share = [&](double angle) {
    int left = 0;
    for (int k = 0; k < 6000; ++k)
      left += p.act(ball_at(angle)).steer_deg > 0.0;
    return left / 6000.0;
  };
  EXPECT_NEAR(left_share(15.0), 0.5, 0.03);
  EXPECT_NEAR(left_share(10.0), 1.0 / 6.0, 0.03);
  EXPECT_EQ(left_share(0.0), 0.0);
  EXPECT_EQ(left_share(40.0), 1.0);
}

TEST(GnpProgram, ClonesAreIndependentAndEqual) {
  gnp_space s(nlohmann::json::parse(k_two));
  rl_options rl;
  rl.learning = true;
  rl.set_epsilon(0.3);
  gnp_program p(s, two_choices(), rl);
  auto c = p.clone();
  p.reset({1, 2});
  c->reset({1, 2});
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(p.act(ball_at(0.0)), c->act(ball_at(0.0)));
    p.learn({}, 1.0);
    c->learn({}, 1.0);
  }
  EXPECT_EQ(p.to_json(), c->to_json());
  gnp_program fresh(s, two_choices(), rl);
  fresh.from_json(p.to_json());
  EXPECT_EQ(fresh.q_values(), p.q_values());
  EXPECT_THROW(fresh.from_json({{"q", {1.0}}}), input_error);
}

TEST(GnpProgram, RejectsAGenomeThatDoesNotFitTheLibrary) {
  gnp_space s(nlohmann::json::parse(k_two));
  EXPECT_THROW(gnp_program(s, steering()), input_error);
}

TEST(GnpProgram, AControlledStepAllocatesNothing) {
  const gnp_space s(nlohmann::json::parse(R"({"sub_nodes": 3, "learning": true,
                                              "learner": {"lambda": 0.5}, "fuzzy_judgments": true})"));
  rng r(9);
  gnp_program p(s, s.random(r));
  const auto world = sim::world_def{};
  sim::episode_runner runner(world, sim::episode_options{});
  const auto sc = sim::scenario_registry().create("random", "scenario", world);
  sim::world w(world);
  const sim::start_state st = sc->start(1, 0);
  w.reset(st.robot, st.ball);
  p.reset({1, 0});
  sim::observation obs;
  w.sense(obs);
  const long before = g_allocations.load();
  for (int k = 0; k < 2000; ++k) {
    const sim::command c = p.act(obs);
    w.step(c);
    w.sense(obs);
    p.learn(obs, 0.1);
  }
  EXPECT_EQ(g_allocations.load(), before);
}

/// What a node observer saw: (node, sub-node) in order.
struct node_recorder final : gnp_program::node_observer {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> seen;
  void on_node(std::uint32_t node, std::uint32_t sub) override { seen.push_back({node, sub}); }
};
using node_list = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

TEST(GnpProgram, TheNodeObserverSeesEveryExecutedNodeInOrder) {
  const gnp_space s = space_from(k_library);
  gnp_program p(s, steering());
  gnp_program plain(s, steering());
  node_recorder r;
  p.reset({});
  plain.reset({});
  const double angles[] = {0.0, 40.0, -100.0};
  const node_list expected[] = {{{1, 0}, {2, 0}}, {{1, 0}, {3, 0}}, {{1, 0}, {4, 0}}};
  for (int i = 0; i < 3; ++i) {
    r.seen.clear();
    // Observed or not, the program does the same.
    EXPECT_EQ(p.act_observed(ball_at(angles[i]), r), plain.act(ball_at(angles[i])));
    EXPECT_EQ(r.seen, expected[i]) << angles[i];
    EXPECT_EQ(p.current_node(), plain.current_node());
  }
  EXPECT_EQ(p.node_visits(), plain.node_visits());
  // Observed and plain steps mix: the program keeps its place.
  r.seen.clear();
  p.act(ball_at(40.0));
  p.act_observed(ball_at(40.0), r);
  EXPECT_EQ(r.seen, (node_list{{1, 0}, {3, 0}}));
}

TEST(GnpProgram, TheNodeObserverGetsTheChosenSubNode) {
  gnp_space s(nlohmann::json::parse(k_two));
  rl_options rl;
  rl.set_epsilon(0.0);
  gnp_genome g = two_choices();
  g.nodes[2].subs[1].q = 2.0;  // stop is now the greedy choice
  gnp_program p(s, g, rl);
  node_recorder r;
  p.reset({});
  EXPECT_EQ(p.act_observed(ball_at(0.0), r), sim::command::stop());
  EXPECT_EQ(r.seen, (node_list{{1, 0}, {2, 1}}));
}

}  // namespace
}  // namespace gnp::evo
