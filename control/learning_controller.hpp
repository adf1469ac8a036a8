#pragma once
// What the learning controllers (`rl-fuzzified`, `fuzzy-rl*`) share: the partition and the
// candidate actions, the mode, the stream, and the per-step protocol that fuzzifies each
// observation once.
//
// `act(obs)` encodes obs as the current state unless `learn` already did (it encodes the next
// state to learn from, which is the observation the next `act` gets), then chooses: explore by
// the learner's policy in learning mode, greedy otherwise. `learn(next, r)` (learning mode only)
// encodes next, updates and makes next the current state; a step is terminal only when the
// episode ends on a reach (on_reach = end), not on a time limit or a respawn. Exploration and
// greedy ties draw from gnp::rng::stream(seed, {episode_index, tag("controller")}), set by
// reset().
//
// A controller derives as `class c final : public learning_controller<c>` and provides
//   void encode_current(const sim::observation&);   the state of obs becomes the current one
//   sim::command choose(bool explore);               the command for the current state
//   void update(const sim::observation& next, double reward, bool terminal);
//                                                    learn, then next becomes the current state
//   void end_learning_episode();                     the learners' end of episode
// (static dispatch: the controlled step of a trained node stays free of further virtual calls).

#include <cstdint>
#include <memory>

#include "control/action_set.hpp"
#include "control/fuzzy_partition.hpp"
#include "control/rl_controller_params.hpp"
#include "core/rng.hpp"
#include "sim/controller.hpp"

namespace gnp::control {

template <class Derived>
class learning_controller : public sim::controller {
 public:
  void reset(const sim::episode_context& ctx) override {
    m_rng = gnp::rng::stream(ctx.seed, {ctx.episode_index, gnp::tag("controller")});
    m_cached = false;
  }
  sim::command act(const sim::observation& obs) override {
    if (!m_cached || obs.step != m_cached_step) self().encode_current(obs);
    m_cached = false;
    return self().choose(m_mode == rl_mode::learning);
  }
  bool learns() const override { return m_mode == rl_mode::learning; }
  void learn(const sim::observation& next, double reward) override {
    if (m_mode != rl_mode::learning) return;
    const sim::step_events& ev = next.events;
    self().update(next, reward, ev.episode_end && ev.ball_reached && !ev.ball_respawned);
    m_cached = true;
    m_cached_step = next.step;
  }
  void end_episode(const sim::observation&) override {
    m_cached = false;
    if (m_mode == rl_mode::learning) self().end_learning_episode();
  }
  sim::controller_ptr clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }

  rl_mode mode() const noexcept { return m_mode; }
  void set_mode(rl_mode m) noexcept { m_mode = m; }
  const fuzzy_partition& partition() const noexcept { return m_partition; }
  const action_set& actions() const noexcept { return *m_actions; }

 protected:
  explicit learning_controller(const rl_controller_params& p)
      : m_partition(*p.partition), m_actions(p.actions), m_mode(p.mode), m_speed_mps(p.speed_mps) {}

  fuzzy_partition m_partition;
  std::shared_ptr<const action_set> m_actions;
  gnp::rng m_rng;
  rl_mode m_mode;
  double m_speed_mps;

 private:
  Derived& self() noexcept { return static_cast<Derived&>(*this); }

  bool m_cached = false;  ///< the current state is already that of observation m_cached_step
  std::uint64_t m_cached_step = 0;
};

}  // namespace gnp::control
