// xxh64.cpp — XXH64, written from the published algorithm description (xxHash spec, v0.1.1).
//
// The format library depends on nothing but the standard library, so it carries its own hash;
// tests check it against Debian's libxxhash. Bytes are read little-endian, as the file is.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

#include "emesh.h"

namespace emesh {
namespace {

constexpr uint64_t kPrime1 = 0x9E3779B185EBCA87ull;
constexpr uint64_t kPrime2 = 0xC2B2AE3D27D4EB4Full;
constexpr uint64_t kPrime3 = 0x165667B19E3779F9ull;
constexpr uint64_t kPrime4 = 0x85EBCA77C2B2AE63ull;
constexpr uint64_t kPrime5 = 0x27D4EB2F165667C5ull;

inline uint64_t rotl(uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
inline uint64_t read64(const uint8_t* p) {
    uint64_t v;
    std::memcpy(&v, p, 8);
    return v;
}
inline uint32_t read32(const uint8_t* p) {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}
inline uint64_t round(uint64_t acc, uint64_t lane) {
    acc += lane * kPrime2;
    acc = rotl(acc, 31);
    return acc * kPrime1;
}
inline uint64_t merge(uint64_t acc, uint64_t lane) {
    acc ^= round(0, lane);
    return acc * kPrime1 + kPrime4;
}

}  // namespace

Xxh64::Xxh64(uint64_t seed)
    : lanes_{seed + kPrime1 + kPrime2, seed + kPrime2, seed, seed - kPrime1}, seed_(seed) {}

void Xxh64::update(const void* data, size_t size) {
    const uint8_t* p = static_cast<const uint8_t*>(data);
    total_ += size;
    if (buffered_ + size < 32) {  // not a whole stripe yet: keep the bytes for later
        if (size) std::memcpy(stripe_ + buffered_, p, size);
        buffered_ += size;
        return;
    }
    if (buffered_) {  // complete the stripe left over from the last call
        const size_t fill = 32 - buffered_;
        std::memcpy(stripe_ + buffered_, p, fill);
        consume_stripe(stripe_);
        p += fill, size -= fill, buffered_ = 0;
    }
    uint64_t v1 = lanes_[0], v2 = lanes_[1], v3 = lanes_[2], v4 = lanes_[3];
    for (; size >= 32; p += 32, size -= 32) {
        v1 = round(v1, read64(p));
        v2 = round(v2, read64(p + 8));
        v3 = round(v3, read64(p + 16));
        v4 = round(v4, read64(p + 24));
    }
    lanes_[0] = v1, lanes_[1] = v2, lanes_[2] = v3, lanes_[3] = v4;
    if (size) std::memcpy(stripe_, p, size);
    buffered_ = size;
}

void Xxh64::consume_stripe(const uint8_t* p) {
    for (int i = 0; i < 4; ++i) lanes_[i] = round(lanes_[i], read64(p + 8 * i));
}

uint64_t Xxh64::digest() const {
    uint64_t h;
    if (total_ >= 32) {
        const uint64_t v1 = lanes_[0], v2 = lanes_[1], v3 = lanes_[2], v4 = lanes_[3];
        h = rotl(v1, 1) + rotl(v2, 7) + rotl(v3, 12) + rotl(v4, 18);
        h = merge(h, v1);
        h = merge(h, v2);
        h = merge(h, v3);
        h = merge(h, v4);
    } else {
        h = seed_ + kPrime5;
    }
    h += total_;
    // The tail: the bytes after the last whole stripe.
    const uint8_t* p = stripe_;
    const uint8_t* end = stripe_ + buffered_;
    while (end - p >= 8) {
        h ^= round(0, read64(p));
        h = rotl(h, 27) * kPrime1 + kPrime4;
        p += 8;
    }
    if (end - p >= 4) {
        h ^= uint64_t(read32(p)) * kPrime1;
        h = rotl(h, 23) * kPrime2 + kPrime3;
        p += 4;
    }
    while (p < end) {
        h ^= uint64_t(*p) * kPrime5;
        h = rotl(h, 11) * kPrime1;
        ++p;
    }
    h ^= h >> 33;
    h *= kPrime2;
    h ^= h >> 29;
    h *= kPrime3;
    h ^= h >> 32;
    return h;
}

uint64_t xxh64(const void* data, size_t size, uint64_t seed) {
    Xxh64 hash(seed);
    hash.update(data, size);
    return hash.digest();
}

uint64_t header_table_hash(const uint8_t* file) {
    Header h;
    std::memcpy(&h, file, sizeof h);
    // header_size >= sizeof(Header) is the caller's to check; stay in bounds regardless.
    std::vector<uint8_t> header_bytes(file, file + std::max<size_t>(h.header_size, sizeof(Header)));
    std::memset(header_bytes.data() + offsetof(Header, table_hash), 0, sizeof h.table_hash);
    const uint64_t seed = xxh64(header_bytes.data(), header_bytes.size());
    return xxh64(file + h.table_offset, size_t(uint64_t(h.section_count) * h.entry_size), seed);
}

}  // namespace emesh
