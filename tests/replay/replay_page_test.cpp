#include "replay/replay_page.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "tests/replay/test_util.hpp"

namespace gnp::replay {
namespace {

using nlohmann::json;

constexpr const char* data_open = "<script type=\"application/json\" id=\"gnp-replay-data\">";

/// The page's data block.
json page_data(const std::string& page) {
  const std::size_t a = page.find(data_open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t from = a + std::string(data_open).size();
  const std::size_t to = page.find("</script>", from);
  return json::parse(page.substr(from, to - from));
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1))
    ++n;
  return n;
}

TEST(ReplayPage, IsSelfContained) {
  const auto r = test::record(sim::controller_registry().create("flc-pursuit", "c"), "flc-pursuit",
                              nullptr, "centre", 120);
  const std::string page = replay_html(r.trace);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("Content-Security-Policy\" content=\"default-src 'none'"), std::string::npos);
  // Nothing to load: no external element, and the only URL is the SVG namespace.
  for (const char* loader : {"<link", " src=", "href=", "@import", "<iframe", "<img"})
    EXPECT_EQ(page.find(loader), std::string::npos) << loader;
  EXPECT_EQ(count(page, "://"), count(page, "http://www.w3.org/2000/svg"));
  EXPECT_EQ(page.find("@@"), std::string::npos);  // every template marker was filled
  // The script and style are inline, once each.
  EXPECT_EQ(count(page, "<script>"), 1u);
  EXPECT_EQ(count(page, "<style>"), 1u);
}

TEST(ReplayPage, CarriesTheTraceStepByStep) {
  const auto r = test::record(sim::controller_registry().create("flc-pursuit", "c"), "flc-pursuit",
                              nullptr, "centre", 300, 2);
  const json d = page_data(replay_html(r.trace));
  EXPECT_EQ(d.at("title"), "gnp replay: flc-pursuit on centre");
  EXPECT_TRUE(d.at("graph").is_null());
  EXPECT_DOUBLE_EQ(d.at("world").at("field_width_m").get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(d.at("world").at("close_wall_m").get<double>(), 0.05);
  ASSERT_EQ(d.at("episodes").size(), 2u);
  for (std::size_t e = 0; e < 2; ++e) {
    const json& p = d.at("episodes")[e];
    const auto& steps = r.trace.episodes[e].steps;
    ASSERT_EQ(p.at("x").size(), steps.size());
    EXPECT_EQ(p.at("index"), r.trace.episodes[e].index);
    EXPECT_EQ(p.at("metrics"), r.trace.episodes[e].metrics);
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const sim::observation& o = steps[i].obs;
      EXPECT_NEAR(p.at("x")[i].get<double>(), o.robot_x_m, 5e-6);
      EXPECT_NEAR(p.at("y")[i].get<double>(), o.robot_y_m, 5e-6);
      EXPECT_NEAR(p.at("h")[i].get<double>(), o.heading_deg, 5e-4);
      EXPECT_NEAR(p.at("bx")[i].get<double>(), o.ball_x_m, 5e-6);
      EXPECT_NEAR(p.at("wc")[i].get<double>(), o.wall_clearance_m, 5e-6);
      EXPECT_EQ(p.at("cm")[i], i == 0 ? 0 : 1);  // FLCs steer
      EXPECT_EQ((p.at("ev")[i].get<int>() & 1) != 0, o.events.ball_reached);
      // Every step after the start names its rule; texts are stored once.
      if (i == 0) {
        EXPECT_EQ(p.at("act")[i], -1);
      } else {
        EXPECT_EQ(p.at("acts")[p.at("act")[i].get<std::size_t>()], steps[i].action);
      }
    }
    EXPECT_TRUE(p.at("nodes").is_null());
  }
}

TEST(ReplayPage, ShowsTheGnpGraphAndTheNodesOfEachStep) {
  const auto r = test::record_steering(200);
  const json d = page_data(replay_html(r.trace));
  ASSERT_FALSE(d.at("graph").is_null());
  EXPECT_EQ(d.at("graph").at("nodes").size(), 6u);
  EXPECT_EQ(d.at("graph").at("edges").size(), 10u);
  const json& nodes = d.at("episodes")[0].at("nodes");
  ASSERT_EQ(nodes.size(), 201u);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    EXPECT_EQ(nodes[i].get<std::vector<std::uint32_t>>(), r.trace.episodes[0].steps[i].nodes);
}

TEST(ReplayPage, ScriptEndTagsInTheDataAreEscaped) {
  auto r = test::record(sim::controller_registry().create("flc-pursuit", "c"), "</script><b>x</b>",
                        nullptr, "centre", 10);
  const std::string page = replay_html(r.trace);
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_NE(page.find("<title>gnp replay: &lt;/script&gt;&lt;b&gt;x&lt;/b&gt; on centre</title>"),
            std::string::npos);
  EXPECT_EQ(page_data(page).at("title"), "gnp replay: </script><b>x</b> on centre");
}

TEST(ReplayPage, RefusesNodesTheGraphDoesNotHave) {
  auto r = test::record_steering(5);
  r.trace.episodes[0].steps[2].nodes.push_back(9);
  try {
    replay_html(r.trace);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "records[2].nodes[2]: the graph has no node 9 (it has 6)");
  }
  r.trace.controller.erase("graph");
  try {
    replay_html(r.trace);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "records[1].nodes: the trace has node indices but no controller.graph");
  }
  r.trace.controller["graph"] = {{"nodes", json::array()}};
  EXPECT_THROW(replay_html(r.trace), input_error);
}

TEST(ReplayPage, AMinuteOfGnpStaysWellUnderThreeMegabytes) {
  const auto r = test::record_steering(3600);
  const std::string page = replay_html(r.trace);
  EXPECT_LT(page.size(), 3u * 1000 * 1000);
  // A trace file of the same episode is larger than its page: the page keeps what it draws.
  EXPECT_LT(page.size(), r.text.size());
}

TEST(ReplayPage, WritesTheFileOrNamesIt) {
  const auto r = test::record_steering(5);
  const auto dir = std::filesystem::temp_directory_path() / "gnp-replay-page-test";
  std::filesystem::create_directories(dir);
  write_replay_html(r.trace, dir / "r.html");
  EXPECT_EQ(read_text_file(dir / "r.html"), replay_html(r.trace));
  try {
    write_replay_html(r.trace, dir / "missing" / "r.html");
    FAIL();
  } catch (const input_error& e) {
    EXPECT_EQ(e.where(), (dir / "missing" / "r.html").string());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gnp::replay
