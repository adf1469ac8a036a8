#include "sim/trace.hpp"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace gnp::sim {
namespace {

observation trace_sample(std::uint64_t step) {
  observation o;
  o.step = step;
  o.time_s = static_cast<double>(step) / 60.0;
  o.robot_x_m = 0.5;
  o.ball_angle_deg = -12.5;
  o.events.ball_reached = step == 2;
  o.events.wall_contact = step == 2;
  return o;
}

TEST(Trace, CsvHasAHeaderAndOneRowPerRecord) {
  std::ostringstream out;
  trace_writer t(out, trace_format::csv);
  t.start(3, trace_sample(0));
  t.record(3, command::steer(0.4, 2.0), wheel_speeds{0.39, 0.41}, trace_sample(1));
  t.record(3, command::wheels(0.1, 0.2), wheel_speeds{0.1, 0.2}, trace_sample(2));
  t.finish();
  std::istringstream in(out.str());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0].rfind("episode,step,time_s,robot_x_m", 0), 0u);
  const auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  for (const auto& l : lines)
    EXPECT_EQ(columns(l), columns(lines[0])) << l;
  EXPECT_NE(lines[2].find(",steer,"), std::string::npos);
  EXPECT_NE(lines[3].find("ball_reached;wall_contact"), std::string::npos);
  EXPECT_EQ(lines[1].rfind("3,0,", 0), 0u);
}

TEST(Trace, JsonIsOneDocument) {
  std::ostringstream out;
  {
    trace_writer t(out, trace_format::json);
    t.start(0, trace_sample(0));
    t.record(0, command::steer(0.4, 2.0), wheel_speeds{0.39, 0.41}, trace_sample(1));
    t.record(0, command::wheels(0.1, 0.2), wheel_speeds{0.1, 0.2}, trace_sample(2));
  }
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j.at("format"), "gnp-sim-trace");
  ASSERT_EQ(j.at("records").size(), 3u);
  EXPECT_FALSE(j["records"][0].contains("command"));
  EXPECT_EQ(j["records"][1]["command"]["mode"], "steer");
  EXPECT_EQ(j["records"][2]["command"]["right_mps"], 0.2);
  EXPECT_EQ(j["records"][2]["events"], "ball_reached;wall_contact");
  EXPECT_EQ(j["records"][1]["sensors"]["ball_angle_deg"], -12.5);
}

TEST(Trace, FormatFromTheFileName) {
  EXPECT_EQ(trace_writer::format_for("a/b.csv"), trace_format::csv);
  EXPECT_EQ(trace_writer::format_for("t.json"), trace_format::json);
  try {
    trace_writer::format_for("t.txt");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), "--trace");
  }
}

}  // namespace
}  // namespace gnp::sim
