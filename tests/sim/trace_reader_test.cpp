#include "sim/trace_reader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "sim/trace.hpp"

namespace gnp::sim {
namespace {

using nlohmann::json;

observation sample(std::uint64_t step) {
  observation o;
  o.step = step;
  o.time_s = static_cast<double>(step) / 60.0;
  o.robot_x_m = 0.1 + 0.01 * static_cast<double>(step);
  o.robot_y_m = 0.2;
  o.heading_deg = -33.25;
  o.left_wheel_mps = 0.3;
  o.right_wheel_mps = 0.31;
  o.ball_x_m = 0.7;
  o.ball_y_m = 0.65;
  o.ball_vx_mps = -0.01;
  o.ball_angle_deg = 12.5;
  o.ball_distance_m = 0.6;
  o.wall_angle_deg = -90.0;
  o.wall_distance_m = 0.2;
  o.wall_clearance_m = 0.15;
  o.nearest_wall = 1;
  o.speed_mps = 0.305;
  o.events.ball_reached = step == 2;
  o.events.wall_contact = step == 2;
  o.events.episode_end = step == 2;
  return o;
}

/// Describes its action with a fixed text, to show where the trace puts it.
class describing final : public controller {
 public:
  void reset(const episode_context&) override {}
  command act(const observation&) override { return command::stop(); }
  controller_ptr clone() const override { return std::make_unique<describing>(*this); }
  std::string describe_last_action() const override { return "rule 7 fired"; }
};

/// Two episodes (2 steps each) as trace_writer writes them, with nodes, actions and metrics.
std::string two_episodes() {
  std::ostringstream out;
  trace_header h;
  h.world = to_json(world_def{});
  h.episode = to_json(episode_options{});
  h.scenario = "centre";
  h.controller = {{"spec", "pursue"}};
  h.seed = 5;
  trace_writer t(out, trace_format::json, h);
  describing d;
  t.describe_actions_of(&d);
  for (std::uint64_t e : {4u, 6u}) {
    t.add_node(99);  // before the episode: belongs to no step
    t.start(e, sample(0));
    t.add_node(1);
    t.add_node(3);
    t.record(e, command::steer(0.4, 2.0), wheel_speeds{0.39, 0.41}, sample(1));
    t.record(e, command::wheels(0.1, 0.2), wheel_speeds{0.1, 0.2}, sample(2));
    episode_metrics m;
    m.episode_index = e;
    m.steps = 2;
    m.balls_reached = 1;
    t.end_episode(m);
  }
  t.finish();
  return out.str();
}

std::string error_of(const json& doc) {
  try {
    parse_trace(doc);
  } catch (const input_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(TraceReader, ReadsBackWhatTheWriterWrote) {
  const json doc = json::parse(two_episodes());
  EXPECT_EQ(doc.at("version"), trace_format_version);
  const trace_document t = parse_trace(doc);
  EXPECT_EQ(t.version, 2);
  EXPECT_EQ(t.world, world_def{});
  EXPECT_EQ(t.scenario, "centre");
  EXPECT_EQ(t.controller.at("spec"), "pursue");
  EXPECT_EQ(t.seed, 5);
  ASSERT_EQ(t.episodes.size(), 2u);
  EXPECT_EQ(t.episodes[0].index, 4u);
  EXPECT_EQ(t.episodes[1].index, 6u);
  for (const auto& e : t.episodes) {
    ASSERT_EQ(e.steps.size(), 3u);
    EXPECT_EQ(e.metrics.at("balls_reached"), 1);
    EXPECT_EQ(e.metrics.at("episode"), e.index);
    EXPECT_FALSE(e.steps[0].cmd.has_value());
    EXPECT_TRUE(e.steps[0].nodes.empty());  // node 99 came before the start
    EXPECT_EQ(e.steps[0].action, "");
    EXPECT_EQ(e.steps[1].nodes, (std::vector<std::uint32_t>{1, 3}));
    EXPECT_TRUE(e.steps[2].nodes.empty());
    EXPECT_EQ(e.steps[1].action, "rule 7 fired");
    EXPECT_EQ(*e.steps[1].cmd, command::steer(0.4, 2.0));
    EXPECT_EQ(*e.steps[2].cmd, command::wheels(0.1, 0.2));
    EXPECT_EQ(e.steps[1].target.right_mps, 0.41);
    for (std::uint64_t i = 0; i < 3; ++i) {
      const observation want = sample(i);
      const observation& got = e.steps[i].obs;
      EXPECT_EQ(got.step, i);
      // JSON numbers round-trip exactly.
      EXPECT_EQ(got.robot_x_m, want.robot_x_m);
      EXPECT_EQ(got.heading_deg, want.heading_deg);
      EXPECT_EQ(got.ball_vx_mps, want.ball_vx_mps);
      EXPECT_EQ(got.wall_clearance_m, want.wall_clearance_m);
      EXPECT_EQ(got.speed_mps, want.speed_mps);
      EXPECT_EQ(got.time_s, want.time_s);
      EXPECT_EQ(got.events.ball_reached, want.events.ball_reached);
      EXPECT_EQ(got.events.wall_contact, want.events.wall_contact);
      EXPECT_EQ(got.events.episode_end, want.events.episode_end);
    }
  }
}

TEST(TraceReader, ReadsVersionOneWithDefaults) {
  std::ostringstream out;
  {
    trace_writer t(out, trace_format::json);
    t.start(0, sample(0));
    t.record(0, command::stop(), wheel_speeds{}, sample(1));
  }
  json doc = json::parse(out.str());
  doc["version"] = 1;
  const trace_document t = parse_trace(doc);
  EXPECT_EQ(t.version, 1);
  EXPECT_EQ(t.world, world_def{});
  EXPECT_EQ(t.episode.steps, episode_options{}.steps);
  ASSERT_EQ(t.episodes.size(), 1u);
  EXPECT_TRUE(t.episodes[0].metrics.is_null());
  // Version 1 had no header: its members are unknown there.
  doc["seed"] = 1;
  EXPECT_EQ(error_of(doc), "seed: unknown key");
}

TEST(TraceReader, RefusesBadTracesNamingTheField) {
  const json good = json::parse(two_episodes());
  auto with = [&](auto change) {
    json d = good;
    change(d);
    return error_of(d);
  };
  EXPECT_EQ(with([](json& d) { d["format"] = "gnp-checkpoint"; }),
            "format: must be \"gnp-sim-trace\", got \"gnp-checkpoint\"");
  EXPECT_EQ(with([](json& d) { d["version"] = 3; }), "version: must be 1 to 2, got 3");
  EXPECT_EQ(with([](json& d) { d.erase("version"); }), "missing \"version\"");
  EXPECT_EQ(with([](json& d) { d["records"] = json::array(); }), "records: has no record");
  EXPECT_EQ(with([](json& d) { d["records"][4]["robot"]["x_m"] = "a"; }),
            "records[4].robot.x_m: must be a number, got \"a\"");
  EXPECT_EQ(with([](json& d) { d["records"][1]["sensors"].erase("wall_clearance_m"); }),
            "records[1].sensors: missing \"wall_clearance_m\"");
  EXPECT_EQ(with([](json& d) { d["records"][1]["sensors"]["nearest_wall"] = 9; }),
            "records[1].sensors.nearest_wall: must be a wall 1..8, got 9");
  EXPECT_EQ(with([](json& d) { d["records"][2]["colour"] = "red"; }),
            "records[2].colour: unknown key");
  EXPECT_EQ(with([](json& d) { d["records"][2]["events"] = "ball_reached;teleport"; }),
            "records[2].events: unknown event \"teleport\" in \"ball_reached;teleport\"");
  EXPECT_EQ(with([](json& d) { d["records"][2]["step"] = 3; }),
            "records[2].step: expected step 2, got 3");
  EXPECT_EQ(with([](json& d) {
              d["records"][3] = d["records"][4];
              d["records"][3]["episode"] = 5;
            }),
            "records[3].step: an episode starts at step 0, got 1");
  EXPECT_EQ(with([](json& d) { d["records"][3]["episode"] = -1; }),
            "records[3].episode: must be an integer >= 0, got -1");
  EXPECT_EQ(with([](json& d) { d["records"].push_back(d["records"][0]); }),
            "records[6].episode: episode 4 comes back after another one");
  EXPECT_EQ(with([](json& d) { d["records"][0]["command"] = d["records"][1]["command"]; }),
            "records[0].command: the step-0 record of an episode has no command");
  EXPECT_EQ(with([](json& d) { d["records"][1].erase("command"); }),
            "records[1]: missing \"command\" (every step after 0 has one)");
  EXPECT_EQ(with([](json& d) { d["records"][1].erase("target"); }),
            "records[1]: missing \"target\"");
  EXPECT_EQ(with([](json& d) { d["records"][1]["command"]["mode"] = "fly"; }),
            "records[1].command.mode: must be \"steer\" or \"wheels\", got \"fly\"");
  EXPECT_EQ(with([](json& d) {
              d["records"][1]["nodes"] = {1, "x"};
            }),
            "records[1].nodes[1]: must be an integer >= 0, got \"x\"");
  EXPECT_EQ(with([](json& d) { d["records"][1]["action"] = 3; }),
            "records[1].action: must be a string, got 3");
  EXPECT_EQ(with([](json& d) { d["world"]["field_width_m"] = 0; }),
            "world.field_width_m: must be > 0, got 0");
  EXPECT_EQ(with([](json& d) { d["episodes"][1]["episode"] = 5; }),
            "episodes[1].episode: no records of episode 5");
  EXPECT_EQ(with([](json& d) { d["episodes"][1]["episode"] = 4; }),
            "episodes[1].episode: episode 4 has metrics twice");
  EXPECT_EQ(with([](json& d) { d["episodes"][0]["balls_reached"] = 1.5; }),
            "episodes[0].balls_reached: must be an integer >= 0, got 1.5");
  EXPECT_EQ(with([](json& d) { d["extra"] = true; }), "extra: unknown key");
  EXPECT_EQ(error_of(json::array()), "must be an object, got []");
}

TEST(TraceReader, FileErrorsNameTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "gnp-trace-reader-test";
  std::filesystem::create_directories(dir);
  const auto file = (dir / "t.json").string();
  json d = json::parse(two_episodes());
  d["records"][2]["time_s"] = nullptr;
  std::ofstream(file) << d.dump();
  try {
    read_trace_file(file);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), file + ": records[2].time_s: must be a number, got null");
  }
  std::ofstream(file) << "{\"format\": ";
  EXPECT_THROW(read_trace_file(file), input_error);
  std::filesystem::remove_all(dir);
}

TEST(TraceReader, EventNames) {
  const step_events e = parse_event_names("ball_respawned;ball_contact;goal", "events");
  EXPECT_TRUE(e.ball_respawned && e.ball_contact && e.goal != 0);
  EXPECT_FALSE(e.ball_reached || e.wall_contact || e.episode_end || e.ball_wall_bounce);
  EXPECT_EQ(event_names(parse_event_names("", "events")), "");
  EXPECT_THROW(parse_event_names("ball_reached;", "events"), input_error);
}

}  // namespace
}  // namespace gnp::sim
