#include "replay/trace_recording.hpp"

#include <optional>
#include <sstream>
#include <stdexcept>

#include "evo/gnp_program.hpp"
#include "sim/trace.hpp"

namespace gnp::replay {
namespace {

/// Hands the nodes a program executes to the trace, which files them under the step.
class node_tracer final : public evo::gnp_program::node_observer {
 public:
  explicit node_tracer(sim::trace_writer& t) : m_trace(t) {}
  void on_node(std::uint32_t node, std::uint32_t) override { m_trace.add_node(node); }

 private:
  sim::trace_writer& m_trace;
};

/// A GNP program driven through its observed entry point; everything else is the program's.
class observed_program final : public sim::controller {
 public:
  observed_program(evo::gnp_program& p, node_tracer& t) : m_program(p), m_tracer(t) {}
  void reset(const sim::episode_context& ctx) override { m_program.reset(ctx); }
  sim::command act(const sim::observation& obs) override {
    return m_program.act_observed(obs, m_tracer);
  }
  bool learns() const override { return m_program.learns(); }
  void learn(const sim::observation& next, double reward) override {
    m_program.learn(next, reward);
  }
  void end_episode(const sim::observation& last) override { m_program.end_episode(last); }
  sim::controller_ptr clone() const override {
    throw std::logic_error("an observed program is not cloned");
  }
  std::string describe_last_action() const override { return m_program.describe_last_action(); }

 private:
  evo::gnp_program& m_program;
  node_tracer& m_tracer;
};

}  // namespace

sim::trace_document record_trace(const recording& r, std::string* text) {
  if (r.scenario == nullptr || r.controller == nullptr)
    throw std::logic_error("record_trace needs a scenario and a controller");
  sim::validate(r.world, "world");
  sim::trace_header header;
  header.world = sim::to_json(r.world);
  header.episode = sim::to_json(r.episode);
  header.scenario = r.scenario_spec;
  header.controller = {{"spec", r.controller_spec}};
  if (!r.graph.is_null()) header.controller["graph"] = r.graph;
  header.seed = r.seed;

  std::ostringstream out;
  {
    sim::trace_writer trace(out, sim::trace_format::json, header);
    node_tracer tracer(trace);
    sim::episode_runner runner(r.world, r.episode);
    sim::episode_hooks hooks;
    hooks.trace = &trace;
    for (std::uint64_t i = 0; i < r.episodes; ++i) {
      const sim::controller_ptr c = r.controller->clone();
      auto* program = dynamic_cast<evo::gnp_program*>(c.get());
      std::optional<observed_program> observed;
      if (program != nullptr && !r.graph.is_null()) observed.emplace(*program, tracer);
      sim::controller& driver = observed ? static_cast<sim::controller&>(*observed) : *c;
      trace.describe_actions_of(&driver);
      trace.end_episode(runner.run(*r.scenario, driver, r.seed, r.first_episode + i, hooks));
      trace.describe_actions_of(nullptr);
    }
    trace.finish();
  }
  std::string written = out.str();
  sim::trace_document doc = sim::parse_trace(nlohmann::json::parse(written));
  if (text != nullptr) *text = std::move(written);
  return doc;
}

}  // namespace gnp::replay
