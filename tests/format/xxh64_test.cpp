// The format's own XXH64 must agree with Debian's libxxhash on every length and alignment.
#include <gtest/gtest.h>
#include <xxhash.h>

#include <algorithm>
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

TEST(Xxh64, PiecewiseUpdatesGiveTheOneShotValueForAnySplit) {
    std::mt19937 rng(11);
    std::vector<uint8_t> bytes(5000);
    for (auto& b : bytes) b = uint8_t(rng());
    for (int trial = 0; trial < 200; ++trial) {
        const size_t len = rng() % bytes.size();
        const uint64_t seed = trial % 3 == 0 ? 0 : rng();
        emesh::Xxh64 hash(seed);
        // Pieces of 0 to 70 bytes: across, inside and exactly on 32-byte stripes.
        for (size_t done = 0; done < len;) {
            const size_t piece = std::min<size_t>(len - done, rng() % 71);
            hash.update(bytes.data() + done, piece);
            done += piece;
        }
        ASSERT_EQ(hash.digest(), XXH64(bytes.data(), len, seed)) << "len " << len << " trial " << trial;
    }
}
