// crease_runs.cpp — candidates paired into straight runs at each vertex, runs measured, short
// bridges between kept runs added.
#include "crease_runs.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace inkbake {
namespace {

// A point on crease lines has two candidates (a line passing), three (a box's corner) or four (two
// lines crossing). More is a spike or a cone's tip: a scan's noisy vertex pushed out makes all of
// its fan's edges candidates, and in a regular triangulation opposite ones continue straight. Such
// a vertex links none of them (on the bunny.ply scan this halves the noise runs kept).
constexpr size_t kMaxPairedAtVertex = 4;

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

std::vector<uint8_t> select_crease_runs(const std::vector<CreaseCandidate>& candidates, double min_length) {
    const size_t n = candidates.size();
    std::vector<uint8_t> kept(n);
    for (size_t i = 0; i < n; ++i) kept[i] = !candidates[i].noise;
    if (!(min_length > 0) || n == 0) return kept;

    // Each candidate at both of its ends, grouped by vertex (ties in candidate order).
    std::vector<std::pair<uint32_t, uint32_t>> ends;  // (vertex, candidate)
    ends.reserve(2 * n);
    for (uint32_t i = 0; i < n; ++i) {
        ends.emplace_back(candidates[i].v0, i);
        ends.emplace_back(candidates[i].v1, i);
    }
    std::sort(ends.begin(), ends.end());

    std::vector<uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    const double min_cos = std::cos(kMaxRunTurnDeg * M_PI / 180.0);
    // Per vertex: every pair that continues straight enough and bends the same way, best (least
    // turning) first; each candidate then joins at most one other here, so runs are paths.
    std::vector<std::tuple<double, uint32_t, uint32_t>> pairs;
    std::vector<uint32_t> linked;
    for (size_t first = 0; first < ends.size();) {
        const uint32_t v = ends[first].first;
        size_t last = first;
        while (last < ends.size() && ends[last].first == v) ++last;
        const size_t k = last - first;
        if (k >= 2 && k <= kMaxPairedAtVertex) {
            pairs.clear();
            for (size_t a = first; a < last; ++a)
                for (size_t b = a + 1; b < last; ++b) {
                    const CreaseCandidate& ca = candidates[ends[a].second];
                    const CreaseCandidate& cb = candidates[ends[b].second];
                    if (ca.noise || cb.noise || ca.ridge != cb.ridge) continue;
                    // Arriving at v along a, leaving along b.
                    const Vec3d in = ca.v0 == v ? ca.p0 - ca.p1 : ca.p1 - ca.p0;
                    const Vec3d out = cb.v0 == v ? cb.p1 - cb.p0 : cb.p0 - cb.p1;
                    const double l = length(in) * length(out);
                    if (!(l > 0)) continue;
                    const double c = dot(in, out) / l;
                    if (c >= min_cos) pairs.emplace_back(-c, ends[a].second, ends[b].second);
                }
            std::sort(pairs.begin(), pairs.end());
            linked.clear();
            for (const auto& [score, a, b] : pairs) {
                if (std::find(linked.begin(), linked.end(), a) != linked.end() ||
                    std::find(linked.begin(), linked.end(), b) != linked.end())
                    continue;
                linked.push_back(a);
                linked.push_back(b);
                const uint32_t ra = find_root(parent, a), rb = find_root(parent, b);
                if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
            }
        }
        first = last;
    }

    // Run lengths, summed in candidate order.
    std::vector<double> run_length(n, 0.0);
    for (uint32_t i = 0; i < n; ++i)
        run_length[find_root(parent, i)] += length(candidates[i].p1 - candidates[i].p0);
    for (uint32_t i = 0; i < n; ++i) kept[i] = !candidates[i].noise && run_length[find_root(parent, i)] >= min_length;

    // Bridges: judged against the kept runs alone, so the order of candidates does not matter.
    std::vector<uint32_t> on_kept;  // vertices with a kept candidate, sorted
    for (const auto& [v, i] : ends)
        if (kept[i] && (on_kept.empty() || on_kept.back() != v)) on_kept.push_back(v);
    auto touches_kept = [&](uint32_t v) { return std::binary_search(on_kept.begin(), on_kept.end(), v); };
    std::vector<uint8_t> result = kept;
    for (uint32_t i = 0; i < n; ++i)
        if (!kept[i] && !candidates[i].noise && touches_kept(candidates[i].v0) && touches_kept(candidates[i].v1))
            result[i] = 1;
    return result;
}

}  // namespace inkbake
