// weld.cpp — exact welding with an open-addressing hash table, tolerant welding with a grid.
#include "weld.h"

#include <cmath>
#include <cstring>

namespace inkbake {
namespace {

inline uint32_t bits(float f) {
    if (f == 0.0f) f = 0.0f;  // -0 and +0 are the same point
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

inline uint64_t mix(uint64_t h) {  // a 64-bit finalizer (murmur3's constants)
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return h;
}

inline bool finite(const Vec3f& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

size_t table_size_for(size_t n) {
    size_t size = 16;
    while (size < n * 2) size *= 2;  // load factor <= 0.5 keeps probes short
    return size;
}

WeldResult weld_exact(const std::vector<Vec3f>& in) {
    WeldResult out;
    out.remap.resize(in.size());
    const size_t mask = table_size_for(in.size()) - 1;
    std::vector<uint32_t> slots(mask + 1, UINT32_MAX);  // welded id, or empty
    for (size_t i = 0; i < in.size(); ++i) {
        const Vec3f& p = in[i];
        if (!finite(p)) {
            out.remap[i] = uint32_t(out.positions.size());
            out.positions.push_back(p);
            continue;
        }
        const uint32_t x = bits(p.x), y = bits(p.y), z = bits(p.z);
        size_t s = mix(uint64_t(x) * 0x9E3779B97F4A7C15ull ^ (uint64_t(y) << 32 | z)) & mask;
        for (;; s = (s + 1) & mask) {
            uint32_t id = slots[s];
            if (id == UINT32_MAX) {
                id = uint32_t(out.positions.size());
                slots[s] = id;
                out.positions.push_back(p);
                out.remap[i] = id;
                break;
            }
            const Vec3f& q = out.positions[id];
            if (bits(q.x) == x && bits(q.y) == y && bits(q.z) == z) {
                out.remap[i] = id;
                break;
            }
        }
    }
    return out;
}

WeldResult weld_tolerant(const std::vector<Vec3f>& in, float eps) {
    WeldResult out;
    out.remap.resize(in.size());
    // Cells of size eps: a representative within eps lies in one of the 27 cells around a point.
    const double inv = 1.0 / double(eps);
    const size_t mask = table_size_for(in.size()) - 1;
    struct Slot {
        int64_t cx, cy, cz;
        uint32_t first;  // head of this cell's chain of representatives, UINT32_MAX: empty slot
    };
    std::vector<Slot> slots(mask + 1, Slot{0, 0, 0, UINT32_MAX});
    std::vector<uint32_t> next;  // per representative: next representative in the same cell
    auto cell_hash = [](int64_t x, int64_t y, int64_t z) {
        return mix(uint64_t(x) * 73856093ull ^ uint64_t(y) * 19349663ull ^ uint64_t(z) * 83492791ull);
    };
    auto find_slot = [&](int64_t x, int64_t y, int64_t z) -> Slot& {
        for (size_t s = cell_hash(x, y, z) & mask;; s = (s + 1) & mask) {
            Slot& slot = slots[s];
            if (slot.first == UINT32_MAX || (slot.cx == x && slot.cy == y && slot.cz == z)) return slot;
        }
    };
    const double eps2 = double(eps) * double(eps);
    for (size_t i = 0; i < in.size(); ++i) {
        const Vec3f& p = in[i];
        const double fx = std::floor(p.x * inv), fy = std::floor(p.y * inv), fz = std::floor(p.z * inv);
        // Coordinates so large that cell numbers overflow int64 are left unwelded.
        if (!finite(p) || std::fabs(fx) > 4e18 || std::fabs(fy) > 4e18 || std::fabs(fz) > 4e18) {
            out.remap[i] = uint32_t(out.positions.size());
            out.positions.push_back(p);
            next.push_back(UINT32_MAX);
            continue;
        }
        const int64_t cx = int64_t(fx), cy = int64_t(fy), cz = int64_t(fz);
        uint32_t found = UINT32_MAX;
        for (int dx = -1; dx <= 1 && found == UINT32_MAX; ++dx)
            for (int dy = -1; dy <= 1 && found == UINT32_MAX; ++dy)
                for (int dz = -1; dz <= 1 && found == UINT32_MAX; ++dz) {
                    const Slot& slot = find_slot(cx + dx, cy + dy, cz + dz);
                    for (uint32_t r = slot.first; r != UINT32_MAX; r = next[r]) {
                        const Vec3f& q = out.positions[r];
                        const double ddx = q.x - p.x, ddy = q.y - p.y, ddz = q.z - p.z;
                        if (ddx * ddx + ddy * ddy + ddz * ddz <= eps2) {
                            found = r;
                            break;
                        }
                    }
                }
        if (found != UINT32_MAX) {
            out.remap[i] = found;
            continue;
        }
        const uint32_t id = uint32_t(out.positions.size());
        out.positions.push_back(p);
        Slot& slot = find_slot(cx, cy, cz);
        if (slot.first == UINT32_MAX) slot = Slot{cx, cy, cz, UINT32_MAX};
        next.push_back(slot.first);
        slot.first = id;
        out.remap[i] = id;
    }
    return out;
}

}  // namespace

WeldResult weld_positions(const std::vector<Vec3f>& positions, float epsilon) {
    return epsilon > 0.0f ? weld_tolerant(positions, epsilon) : weld_exact(positions);
}

}  // namespace inkbake
