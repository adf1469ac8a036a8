#include "core/error.hpp"

#include <string>

#include <gtest/gtest.h>

namespace gnp {
namespace {

TEST(Error, ExcerptShowsPrintableTextWholeAndCutsTheRest) {
  EXPECT_EQ(excerpt("population_size", 100), "population_size");
  EXPECT_EQ(excerpt("température", 100), "température");  // valid UTF-8 stays
  EXPECT_EQ(excerpt(std::string("a\0b\nc\x7f", 6), 100), "a?b?c?");
  EXPECT_EQ(excerpt("\xff\xfe"
                    "ab\xc3",
                    100),
            "??ab?");  // broken UTF-8
  const std::string key(3'000'000, 'k');
  EXPECT_EQ(excerpt(key, 10), "kkkkkkkkkk... (3000000 bytes in all)");
  // Never cut inside a character.
  EXPECT_EQ(excerpt("ééé", 5), "éé... (6 bytes in all)");
}

TEST(Error, InputErrorsShowAtMostAnExcerptOfWhatTheyAreGiven) {
  const input_error e(std::string(1'000'000, 'k'), "unknown key; known keys: a, b");
  EXPECT_LT(std::string(e.what()).size(), input_error::max_where + 80);
  EXPECT_NE(std::string(e.what()).find("... (1000000 bytes in all): unknown key"),
            std::string::npos);
  const input_error binary("f.fll", std::string("bad byte \x01\x02 here"));
  EXPECT_EQ(std::string(binary.what()), "f.fll: bad byte ?? here");
  // Nesting keeps the cut parts as they are.
  EXPECT_EQ(std::string(binary.nested("problem").what()), "problem.f.fll: bad byte ?? here");
}

}  // namespace
}  // namespace gnp
