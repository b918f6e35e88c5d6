// The format's own XXH64 must agree with Debian's libxxhash on every length and alignment.
#include <gtest/gtest.h>
#include <xxhash.h>

#include <random>
#include <vector>

#include "emesh.h"

TEST(Xxh64, MatchesLibxxhashForEveryLengthUpTo300AndSeveralSeeds) {
    std::mt19937 rng(7);
    std::vector<uint8_t> bytes(301);
    for (auto& b : bytes) b = uint8_t(rng());
    for (uint64_t seed : {0ull, 1ull, 0x9E3779B185EBCA87ull})
        for (size_t len = 0; len <= 300; ++len)
            for (size_t start : {size_t(0), size_t(1)}) {
                if (start + len > bytes.size()) continue;
                ASSERT_EQ(emesh::xxh64(bytes.data() + start, len, seed), XXH64(bytes.data() + start, len, seed))
                    << "len " << len << " seed " << seed << " start " << start;
            }
}

TEST(Xxh64, EmptyInputHasTheSpecifiedValue) {
    // The published XXH64 of zero bytes with seed 0.
    EXPECT_EQ(emesh::xxh64(nullptr, 0), 0xEF46DB3751D8E999ull);
}
