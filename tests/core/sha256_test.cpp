#include "core/sha256.hpp"

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

namespace gnp {
namespace {

// FIPS 180-4 example vectors.
TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // 55, 56 and 64 bytes straddle the one-block / two-block padding boundary.
  EXPECT_NE(sha256_hex(std::string(55, 'x')), sha256_hex(std::string(56, 'x')));
  EXPECT_EQ(sha256_hex(std::string(64, 'a')),
            "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(Sha256, CpuExtensionsAndPortableCodeAgreeAndSoDoesTheIncrementalHasher) {
  std::cout << "SHA extensions " << (detail::sha256_uses_cpu_extensions() ? "used" : "absent")
            << "\n";
  std::string data;
  std::uint64_t x = 88172645463325252ULL;
  for (std::size_t i = 0; i < 5000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    data.push_back(static_cast<char>(x));
  }
  for (const std::size_t n : {0, 1, 55, 56, 63, 64, 65, 119, 120, 128, 1000, 4999, 5000}) {
    const std::string_view part(data.data(), n);
    const std::string expected = detail::sha256_hex_portable(part);
    EXPECT_EQ(sha256_hex(part), expected) << n;
    // In uneven pieces, so that pieces straddle the 64-byte blocks.
    sha256_hasher h;
    for (std::size_t at = 0, step = 1; at < n; at += step, step = step * 3 % 97 + 1)
      h.update(part.substr(at, std::min(step, n - at)));
    EXPECT_EQ(h.hex_digest(), expected) << n;
  }
}

}  // namespace
}  // namespace gnp
