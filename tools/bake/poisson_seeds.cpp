// poisson_seeds.cpp — uniform candidates by area, neighbour lists through a sorted uniform grid,
// and weighted sample elimination with an indexed max-heap.
#include "poisson_seeds.h"

#include <algorithm>
#include <cmath>

#include "vec3d.h"

namespace inkbake {
namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a tiny PRNG whose output is fixed by its seed on every
// platform, which std:: distributions do not promise.
struct SplitMix64 {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};
constexpr uint64_t kCandidateSeed = 0x696E6B66696E2121ull;  // "inkfin!!": fixed, so bakes repeat
constexpr uint64_t kPhaseSeed = 0x7068617365736565ull;
constexpr uint32_t kOversampling = 5;  // Yuksel's recommended candidates per kept sample
constexpr double kAlpha = 8;           // his weight exponent

struct Candidate {
    uint32_t face;
    double b[3];
    Vec3d p;
};

std::vector<Candidate> uniform_candidates(const std::vector<emesh::Vertex>& vs, const std::vector<emesh::Triangle>& ts,
                                          size_t count, double& total_area) {
    std::vector<double> cumulative(ts.size());
    double area = 0;
    for (size_t t = 0; t < ts.size(); ++t) {
        const Vec3d a = position_of(vs, ts[t].v[0]), b = position_of(vs, ts[t].v[1]), c = position_of(vs, ts[t].v[2]);
        area += 0.5 * length(cross(b - a, c - a));
        cumulative[t] = area;
    }
    total_area = area;
    std::vector<Candidate> out;
    if (!(area > 0)) return out;
    out.reserve(count);
    SplitMix64 rng{kCandidateSeed};
    for (size_t i = 0; i < count; ++i) {
        // upper_bound never lands on a zero-area triangle: its cumulative value equals the one before.
        const double target = rng.uniform() * area;
        size_t t = size_t(std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
        if (t >= ts.size()) t = ts.size() - 1;
        // Uniform point in a triangle (Osada et al. 2002): b = (1 - sqrt(r1), sqrt(r1)(1 - r2), sqrt(r1) r2).
        const double s = std::sqrt(rng.uniform()), r2 = rng.uniform();
        Candidate c{uint32_t(t), {1 - s, s * (1 - r2), s * r2}, {}};
        c.p = c.b[0] * position_of(vs, ts[t].v[0]) + c.b[1] * position_of(vs, ts[t].v[1]) +
              c.b[2] * position_of(vs, ts[t].v[2]);
        out.push_back(c);
    }
    return out;
}

// For every candidate, the others within `radius` (3D), as CSR lists, found through a uniform
// grid of that cell size whose cells are runs of a key-sorted index.
struct Neighbours {
    std::vector<uint32_t> offsets, list;
};
Neighbours neighbours_within(const std::vector<Candidate>& cs, double radius) {
    Vec3d lo = cs[0].p;
    for (const Candidate& c : cs) lo = {std::fmin(lo.x, c.p.x), std::fmin(lo.y, c.p.y), std::fmin(lo.z, c.p.z)};
    auto cell = [&](const Vec3d& p, int axis) {
        const double v = axis == 0 ? p.x - lo.x : axis == 1 ? p.y - lo.y : p.z - lo.z;
        return int64_t(std::floor(v / radius));
    };
    // 21 bits per axis: a model spans far fewer cells than 2^21 at any sensible seed count.
    auto key = [](int64_t x, int64_t y, int64_t z) { return uint64_t(x) << 42 | uint64_t(y) << 21 | uint64_t(z); };
    std::vector<std::pair<uint64_t, uint32_t>> sorted(cs.size());
    for (size_t i = 0; i < cs.size(); ++i) sorted[i] = {key(cell(cs[i].p, 0), cell(cs[i].p, 1), cell(cs[i].p, 2)), uint32_t(i)};
    std::sort(sorted.begin(), sorted.end());
    Neighbours nb;
    nb.offsets.reserve(cs.size() + 1);
    nb.offsets.push_back(0);
    const double r2 = radius * radius;
    for (size_t i = 0; i < cs.size(); ++i) {
        const int64_t cx = cell(cs[i].p, 0), cy = cell(cs[i].p, 1), cz = cell(cs[i].p, 2);
        for (int64_t dx = -1; dx <= 1; ++dx)
            for (int64_t dy = -1; dy <= 1; ++dy)
                for (int64_t dz = -1; dz <= 1; ++dz) {
                    if (cx + dx < 0 || cy + dy < 0 || cz + dz < 0) continue;
                    const uint64_t k = key(cx + dx, cy + dy, cz + dz);
                    auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(k, uint32_t(0)));
                    for (; it != sorted.end() && it->first == k; ++it) {
                        const uint32_t j = it->second;
                        const Vec3d d = cs[j].p - cs[i].p;
                        if (j != i && dot(d, d) < r2) nb.list.push_back(j);
                    }
                }
        nb.offsets.push_back(uint32_t(nb.list.size()));
    }
    return nb;
}

// A binary max-heap of candidate indices by weight, with each candidate's heap slot tracked so
// its weight can drop in place. Ties go to the higher index, so the order is fully determined.
class EliminationHeap {
public:
    explicit EliminationHeap(const std::vector<double>& weights) : w_(weights), heap_(w_.size()), slot_(w_.size()) {
        for (size_t i = 0; i < heap_.size(); ++i) heap_[i] = uint32_t(i), slot_[i] = i;
        for (size_t i = heap_.size() / 2; i-- > 0;) sift_down(i);
    }
    size_t size() const { return heap_.size(); }
    uint32_t pop() {
        const uint32_t top = heap_[0];
        move(heap_.size() - 1, 0);
        heap_.pop_back();
        if (!heap_.empty()) sift_down(0);
        slot_[top] = kGone;
        return top;
    }
    bool contains(uint32_t i) const { return slot_[i] != kGone; }
    void decrease(uint32_t i, double by) {
        w_[i] -= by;
        sift_down(slot_[i]);
    }

private:
    static constexpr size_t kGone = SIZE_MAX;
    bool above(uint32_t a, uint32_t b) const { return w_[a] != w_[b] ? w_[a] > w_[b] : a > b; }
    void move(size_t from, size_t to) {
        heap_[to] = heap_[from];
        slot_[heap_[to]] = to;
    }
    void sift_down(size_t i) {
        const uint32_t item = heap_[i];
        for (;;) {
            size_t child = 2 * i + 1;
            if (child >= heap_.size()) break;
            if (child + 1 < heap_.size() && above(heap_[child + 1], heap_[child])) ++child;
            if (!above(heap_[child], item)) break;
            move(child, i);
            i = child;
        }
        heap_[i] = item;
        slot_[item] = i;
    }
    std::vector<double> w_;
    std::vector<uint32_t> heap_;
    std::vector<size_t> slot_;
};

float phase_of(uint32_t id) {
    SplitMix64 h{kPhaseSeed ^ (uint64_t(id) * 0x9E3779B97F4A7C15ull)};
    return float(h.next() >> 40) * 0x1.0p-24f;  // 24 bits: exact in a float, always < 1
}

}  // namespace

SeedPlacement place_seeds(const std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Triangle>& triangles,
                          uint32_t count) {
    SeedPlacement out;
    if (count == 0 || triangles.empty()) return out;
    double area = 0;
    std::vector<Candidate> cs = uniform_candidates(vertices, triangles, size_t(count) * kOversampling, area);
    if (cs.empty()) return out;
    out.max_radius = std::sqrt(area / (2 * std::sqrt(3.0) * count));
    const double reach = 2 * out.max_radius;
    const Neighbours nb = neighbours_within(cs, reach);
    // Yuksel's weight limit: distances below r_min count as r_min, so the candidates that are
    // merely close do not outweigh the truly crowded ones (gamma 1.5, beta 0.65).
    const double r_min = out.max_radius * (1 - std::pow(1.0 / kOversampling, 1.5)) * 0.65;
    auto weight = [&](uint32_t i, uint32_t j) {
        const double d = std::fmax(length(cs[j].p - cs[i].p), r_min);
        return std::pow(1 - d / reach, kAlpha);
    };
    std::vector<double> w(cs.size(), 0.0);
    for (uint32_t i = 0; i < cs.size(); ++i)
        for (uint32_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k) w[i] += weight(i, nb.list[k]);
    EliminationHeap heap(w);
    while (heap.size() > count) {
        const uint32_t gone = heap.pop();
        for (uint32_t k = nb.offsets[gone]; k < nb.offsets[gone + 1]; ++k) {
            const uint32_t j = nb.list[k];
            if (heap.contains(j)) heap.decrease(j, weight(j, gone));
        }
    }
    out.min_distance = reach;
    for (uint32_t i = 0; i < cs.size(); ++i) {
        if (!heap.contains(i)) continue;
        for (uint32_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k)
            if (heap.contains(nb.list[k])) out.min_distance = std::fmin(out.min_distance, length(cs[nb.list[k]].p - cs[i].p));
        emesh::Seed s;
        s.face = cs[i].face;
        s.id = uint32_t(out.seeds.size());
        s.barycentric[0] = float(cs[i].b[0]);
        s.barycentric[1] = float(cs[i].b[1]);
        // The third is the remainder, so the three sum to 1 to float rounding.
        s.barycentric[2] = std::fmax(0.0f, 1.0f - s.barycentric[0] - s.barycentric[1]);
        s.phase = phase_of(s.id);
        out.seeds.push_back(s);
    }
    return out;
}

}  // namespace inkbake
