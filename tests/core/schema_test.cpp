#include "core/schema.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace gnp {
namespace {

schema example() {
  schema s;
  s.integer("population_size", 100, 2, std::nullopt, "individuals per generation")
      .number("rate", 0.1, 0.0, 1.0, "probability")
      .string("format", "json", {"json", "cbor"}, "checkpoint encoding")
      .boolean("quiet", false, "no progress line");
  return s;
}

std::string error_of(const schema& s, const nlohmann::json& j) {
  try {
    s.resolve(j, "evolution");
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}

TEST(Schema, FillsDefaults) {
  const auto r = example().resolve(nlohmann::json::object(), "evolution");
  EXPECT_EQ(r.at("population_size"), 100);
  EXPECT_EQ(r.at("rate"), 0.1);
  EXPECT_EQ(r.at("format"), "json");
  EXPECT_EQ(r.at("quiet"), false);
  EXPECT_EQ(example().resolve(nullptr, "x"), r);
}

TEST(Schema, NumbersResolveToDoubles) {
  const auto a = example().resolve({{"rate", 1}}, "e");
  const auto b = example().resolve({{"rate", 1.0}}, "e");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(Schema, ErrorsNameTheFieldAndValue) {
  const schema s = example();
  EXPECT_EQ(error_of(s, {{"population_size", 0}}),
            "evolution.population_size: must be >= 2, got 0");
  EXPECT_EQ(error_of(s, {{"rate", -0.5}}), "evolution.rate: must be >= 0, got -0.5");
  EXPECT_EQ(error_of(s, {{"population_size", "ten"}}),
            "evolution.population_size: must be an integer, got string \"ten\"");
  EXPECT_EQ(error_of(s, {{"population_size", 2.5}}),
            "evolution.population_size: must be an integer, got number 2.5");
  EXPECT_EQ(error_of(s, {{"format", "xml"}}),
            "evolution.format: must be one of json, cbor, got \"xml\"");
  EXPECT_NE(error_of(s, {{"rat", 0.2}}).find("evolution.rat: unknown key"), std::string::npos);
  EXPECT_EQ(error_of(s, 3), "evolution: must be an object, got integer 3");
}

TEST(Schema, IntegersAreExactAndMustFitSixtyFourBits) {
  schema s;
  s.integer("seed", 1, 0, std::nullopt, "seed");
  const auto seed = [&](const nlohmann::json& v) {
    return s.resolve({{"seed", v}}, "c").at("seed");
  };
  // Above 2^53 a double would round: 2^53 + 1 stays itself.
  EXPECT_EQ(seed(9007199254740993LL).get<long long>(), 9007199254740993LL);
  EXPECT_EQ(seed(9223372036854775807ULL).get<long long>(), 9223372036854775807LL);
  EXPECT_EQ(seed(3.0).get<long long>(), 3);
  EXPECT_EQ(error_of(s, {{"seed", 9223372036854775808ULL}}),
            "evolution.seed: must be at most 9223372036854775807, got 9223372036854775808");
  EXPECT_EQ(error_of(s, {{"seed", 1e30}}),
            "evolution.seed: must be an integer of at most 9223372036854775807, got 1e+30");
  EXPECT_EQ(error_of(s, {{"seed", 1e17}}),
            "evolution.seed: must be an integer of at most 2^53 when written with a fraction or "
            "an exponent (write the digits), got 1e+17");
  EXPECT_EQ(error_of(s, {{"seed", 3.5}}), "evolution.seed: must be an integer, got number 3.5");
}

TEST(Schema, RequiredParameter) {
  schema s;
  param_spec p{"file", param_type::string, nullptr, {}, {}, {}, "model file"};
  p.required = true;
  s.add(p);
  EXPECT_EQ(error_of(s, nlohmann::json::object()), "evolution.file: is required");
}

TEST(Schema, DescribeListsEveryParameter) {
  const auto d = example().describe();
  ASSERT_EQ(d.size(), 4U);
  EXPECT_EQ(d[0].at("name"), "population_size");
  EXPECT_EQ(d[0].at("type"), "integer");
  EXPECT_EQ(d[0].at("min"), 2.0);
  EXPECT_EQ(d[2].at("choices").size(), 2U);
}

}  // namespace
}  // namespace gnp
