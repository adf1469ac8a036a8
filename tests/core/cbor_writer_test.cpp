#include "core/cbor_writer.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gnp {
namespace {

std::string cbor(const nlohmann::json& j) {
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
  return {bytes.begin(), bytes.end()};
}

TEST(CborWriter, ScalarsAreEncodedAsToCborEncodesThem) {
  for (const double x :
       {0.0, -0.0, 1.0, -1.5, 0.1, 1e300, -1e-300, 65504.0, 3.4028234663852886e38,
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    std::string one;
    cbor_writer(one).number(x);
    EXPECT_EQ(one, cbor(nlohmann::json(x))) << x;
  }
  // Every head size, both signs.
  for (const std::int64_t x :
       {0LL, 23LL, 24LL, 255LL, 256LL, 65535LL, 65536LL, 4294967295LL, 4294967296LL, -1LL, -24LL,
        -25LL, -256LL, -257LL, -65537LL, -4294967297LL,
        static_cast<long long>(std::numeric_limits<std::int64_t>::min())}) {
    std::string one;
    cbor_writer(one).number(x);
    EXPECT_EQ(one, cbor(nlohmann::json(x))) << x;
  }
  std::string one;
  cbor_writer(one).number(std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(one, cbor(nlohmann::json(std::numeric_limits<std::uint64_t>::max())));
  for (const std::size_t n : {0, 23, 24, 300, 70000}) {
    std::string text;
    cbor_writer(text).string(std::string(n, 'k'));
    EXPECT_EQ(text, cbor(nlohmann::json(std::string(n, 'k')))) << n;
  }
  std::string flags;
  cbor_writer f(flags);
  f.boolean(true);
  f.boolean(false);
  f.null();
  EXPECT_EQ(flags, cbor(true) + cbor(false) + cbor(nullptr));
}

TEST(CborWriter, ContainersWithTheirCountsEqualTheDocument) {
  const nlohmann::json doc = {{"a", std::vector<int>(30, 7)}, {"b", {{"c", nullptr}}}, {"d", "x"}};
  std::string out;
  cbor_writer w(out);
  w.begin_object(3);
  w.key("a");
  w.begin_array(30);
  for (int i = 0; i < 30; ++i)
    w.number(7);
  w.end_array();
  w.key("b");
  w.document(doc.at("b"));
  w.key("d");
  w.raw(cbor(nlohmann::json("x")));
  w.end_object();
  EXPECT_EQ(out, cbor(doc));
  // The default write_value of a type without write_cbor is its document's encoding.
  std::string via_value;
  cbor_writer v(via_value);
  write_value(v, std::vector<double>{0.5, 0.25});
  EXPECT_EQ(via_value, cbor(nlohmann::json(std::vector<double>{0.5, 0.25})));
}

}  // namespace
}  // namespace gnp
