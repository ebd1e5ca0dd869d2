// SHA-256 against the examples of FIPS 180-2 (Appendix B, unchanged in FIPS 180-4) and the padding
// boundaries.
#include "geom/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace crashfit::geom {
namespace geom_sha256_test {

TEST(Sha256, Fips180_2_B1_OneBlock) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, Fips180_2_B2_TwoBlocks) {
  // 56 bytes: the length no longer fits behind the 0x80 byte, so padding takes a second block.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, Fips180_2_B3_OneMillionA) {
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, EmptyMessage) {
  // FIPS 180-2's padding of the empty message: one block, 0x80, zeros, length 0.
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

// Lengths on either side of each padding boundary (55/56 bytes: one or two final blocks; 63/64:
// a message ending inside or exactly at a block; 119/120 the same one block later). The digests are
// those of coreutils' sha256sum of n letters 'a'.
TEST(Sha256, PaddingBoundaries) {
  const std::pair<std::size_t, const char*> cases[] = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
  };
  for (const auto& [n, digest] : cases) EXPECT_EQ(sha256_hex(std::string(n, 'a')), digest) << n << " bytes";
}

TEST(Sha256, BytesAboveSevenBitsAndNul) {
  // Every byte value once: checks that bytes are read unsigned and that a NUL does not end the
  // message (the digest Python's hashlib.sha256(bytes(range(256))) gives).
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  EXPECT_EQ(sha256_hex(all), "40aff2e9d2d8922e47afd4648e6967497158785fbd1da870e7110266bf944880");
}

}  // namespace geom_sha256_test
}  // namespace crashfit::geom
