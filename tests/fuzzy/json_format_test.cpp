#include "fuzzy/json_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "fuzzy/fll.hpp"
#include "tests/fuzzy/oracle.hpp"

namespace gnp::fuzzy {
namespace {

TEST(JsonFormat, FllToJsonToFllGivesTheSameSystem) {
  for (const auto& path : test::oracle_systems()) {
    SCOPED_TRACE(path.filename().string());
    const fuzzy::system s = read_fll_file(path.string());
    const nlohmann::json j = to_json(s);
    const fuzzy::system back = system_from_json(nlohmann::json::parse(j.dump()));
    EXPECT_EQ(back, s);
    EXPECT_EQ(write_fll(back), write_fll(s));
    EXPECT_EQ(to_json(back), j);
  }
}

TEST(JsonFormat, WritesTheDocumentedShape) {
  const fuzzy::system s = read_fll_file((test::data_dir() / "ballpursuit_res100.fll").string());
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j.at("format"), "gnp-fuzzy");
  EXPECT_EQ(j.at("inputs")[0].at("terms")[0].at("type"), "Triangle");
  EXPECT_EQ(j.at("inputs")[0].at("range"), nlohmann::json::array({-180.0, 180.0}));
  EXPECT_EQ(j.at("outputs")[0].at("defuzzifier").at("resolution"), 100);
  EXPECT_EQ(j.at("outputs")[0].at("default"), "nan");
  EXPECT_EQ(j.at("rule_blocks")[0].at("rules").size(), 35u);
}

TEST(JsonFormat, WritesAFunctionTermWithItsFormula) {
  const fuzzy::system s = read_fll_file((test::data_dir() / "function_terms.fll").string());
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(
      j.at("inputs")[0].at("terms")[0],
      (nlohmann::json{{"name", "low"}, {"type", "Function"}, {"formula", "max(0, 1 - x / 5)"}}));
}

TEST(JsonFormat, ErrorsNameTheField) {
  nlohmann::json j = to_json(read_fll_file((test::data_dir() / "ballpursuit_res100.fll").string()));
  auto message = [](const nlohmann::json& doc) {
    try {
      system_from_json(doc, "sys.json");
    } catch (const input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::json bad = j;
  bad["outputs"][0]["defuzzifier"]["type"] = "Centroidd";
  EXPECT_EQ(message(bad), "sys.json: outputs[0].defuzzifier.type: unknown defuzzifier 'Centroidd'");
  bad = j;
  bad["inputs"][1]["terms"][2]["parameters"] = {1, 2};
  EXPECT_EQ(message(bad),
            "sys.json: inputs[1].terms[2].parameters: Triangle needs 3 parameters (and an optional "
            "height), got 2");
  bad = j;
  bad["rule_blocks"][0]["rules"][3] = "if angle is NX then steering is NL";
  EXPECT_EQ(message(bad),
            "sys.json: rule_blocks[0].rules[3]: expected a hedge or a term of 'angle' after 'is', "
            "got 'NX'");
  bad = j;
  bad["inputs"][0]["terms"][1] = {{"name", "f"}, {"type", "Function"}, {"formula", "sin(x"}};
  EXPECT_EQ(message(bad),
            "sys.json: inputs[0].terms[1].formula: term 'f': bad Function formula 'sin(x': "
            "muParser: Missing parenthesis");
  bad["inputs"][0]["terms"][1].erase("formula");
  EXPECT_EQ(message(bad), "sys.json: inputs[0].terms[1].formula: missing");
  bad = j;
  bad.erase("inputs");
  EXPECT_EQ(message(bad), "sys.json: inputs: missing");
}

TEST(JsonFormat, LoadSystemChoosesTheFormatByExtension) {
  const auto dir = test::temp_dir("json");
  const fuzzy::system s = read_fll_file((test::data_dir() / "takagi_sugeno.fll").string());
  const auto path = (dir / "tsk.json").string();
  std::ofstream(path) << to_json(s).dump(2);
  EXPECT_EQ(load_system(path), s);
  EXPECT_EQ(load_system((test::data_dir() / "takagi_sugeno.fll").string()), s);
  EXPECT_THROW(load_system((dir / "tsk.txt").string()), input_error);
  std::ofstream(dir / "broken.json") << "{ not json";
  EXPECT_THROW(load_system((dir / "broken.json").string()), input_error);
}

}  // namespace
}  // namespace gnp::fuzzy
