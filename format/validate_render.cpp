// validate_render.cpp — the 1.2 render sections against VERT and TRIS. open() has already seen
// all three or none, RMAP as long as RVTX, RTRI as long as TRIS and every index in range; this
// checks what they hold: RVTX finite with unit normals at the positions of their welded
// vertices bit for bit, RMAP non-decreasing and covering every welded vertex, no split without a
// normal of its own, and RTRI naming render vertices of TRIS's corners.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "validate_checks.h"

namespace emesh::detail {
namespace {

std::string rvtx(size_t i) { return "RVTX[" + num(i) + "]"; }

bool finite3(const float v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// Each render vertex on its own: finite, unit normal, and the position of its welded vertex.
void check_render_vertices(const View& view, Problems& problems) {
    Tally non_finite(ErrorCode::non_finite, "render vertices hold NaN or infinity");
    Tally not_unit(ErrorCode::bad_normal, "render vertex normals are not unit length (within 1e-3)");
    Tally moved(ErrorCode::render_position_mismatch, "render vertices are not at their welded vertex's position bit for bit");
    for (size_t i = 0; i < view.render_vertices.size; ++i) {
        const Vertex& r = view.render_vertices[i];
        const uint32_t w = view.render_map[i];
        // Compared as bits, so a NaN copied from VERT (reported there) still matches.
        if (std::memcmp(r.position, view.vertices[w].position, sizeof r.position) != 0)
            moved.add([&] { return rvtx(i) + " against VERT[" + num(w) + "] (RMAP[" + num(i) + "])"; });
        if (!finite3(r.position) || !finite3(r.normal)) {
            non_finite.add([&] { return rvtx(i); });
            continue;  // a NaN normal has no length to report
        }
        const double len = std::sqrt(double(r.normal[0]) * r.normal[0] + double(r.normal[1]) * r.normal[1] +
                                     double(r.normal[2]) * r.normal[2]);
        if (!(std::fabs(len - 1.0) <= 1e-3)) not_unit.add([&] { return rvtx(i) + ", length " + flt(len); });
    }
    for (const Tally* t : {&non_finite, &not_unit, &moved}) t->report(problems);
}

// Normals compared as bits: the rule is "no two bit-identical normals", so -0 and +0 differ.
using NormalBits = std::array<uint32_t, 3>;
NormalBits normal_bits(const Vertex& v) {
    NormalBits bits;
    std::memcpy(bits.data(), v.normal, sizeof v.normal);
    return bits;
}

// One welded vertex's render vertices [begin, end): sorted by normal bits, so any two equal ones
// are neighbours and a run costs n log n however long an adversarial file makes it.
void check_split(const View& view, size_t begin, size_t end, std::vector<std::pair<NormalBits, size_t>>& scratch,
                 Tally& redundant) {
    scratch.clear();
    for (size_t i = begin; i < end; ++i) scratch.push_back({normal_bits(view.render_vertices[i]), i});
    std::sort(scratch.begin(), scratch.end());
    for (size_t k = 1; k < scratch.size(); ++k)
        if (scratch[k].first == scratch[k - 1].first) {
            const size_t a = scratch[k - 1].second, b = scratch[k].second;
            redundant.add([&] { return rvtx(a) + " and " + rvtx(b) + " of VERT[" + num(view.render_map[begin]) + "]"; });
        }
}

// RMAP: non-decreasing, every welded vertex at least once, and within one welded vertex (a run
// of equal entries) no two render vertices with the same normal.
void check_render_map(const View& view, Problems& problems) {
    Tally unordered(ErrorCode::render_map_unordered, "RMAP entries are below the entry before them");
    Tally uncovered(ErrorCode::render_map_uncovered, "welded vertices have no render vertex");
    Tally redundant(ErrorCode::render_redundant_split, "render vertices repeat another's normal bit for bit within one welded vertex");
    const Span<uint32_t> map = view.render_map;
    std::vector<uint8_t> covered(view.vertices.size, 0);
    for (size_t i = 0; i < map.size; ++i) {
        covered[map[i]] = 1;
        if (i > 0 && map[i] < map[i - 1])
            unordered.add([&] { return "RMAP[" + num(i) + "] = " + num(map[i]) + " after " + num(map[i - 1]); });
    }
    for (size_t v = 0; v < covered.size(); ++v)
        if (!covered[v]) uncovered.add([&] { return "VERT[" + num(v) + "]"; });
    // Out of order, a welded vertex's render vertices are not one run; that is reported above,
    // and the split check waits for a map in order.
    if (unordered.count() == 0) {
        std::vector<std::pair<NormalBits, size_t>> scratch;
        for (size_t begin = 0, end; begin < map.size; begin = end) {
            for (end = begin + 1; end < map.size && map[end] == map[begin];) ++end;
            if (end - begin > 1) check_split(view, begin, end, scratch, redundant);
        }
    }
    for (const Tally* t : {&unordered, &uncovered, &redundant}) t->report(problems);
}

// RTRI is TRIS with each corner replaced by one of its welded vertex's render vertices.
void check_render_triangles(const View& view, Problems& problems) {
    Tally differ(ErrorCode::render_triangle_mismatch, "render triangle corners map to another welded vertex than TRIS's corner");
    const size_t n = std::min(view.render_triangles.size, view.triangles.size);
    for (size_t t = 0; t < n; ++t)
        for (int c = 0; c < 3; ++c) {
            const uint32_t r = view.render_triangles[t].v[c], w = view.render_map[r], expected = view.triangles[t].v[c];
            if (w != expected)
                differ.add([&] {
                    return "RTRI[" + num(t) + "].v[" + num(c) + "] = " + num(r) + ", RMAP gives VERT[" + num(w) + "], TRIS[" +
                           num(t) + "].v[" + num(c) + "] is " + num(expected);
                });
        }
    differ.report(problems);
}

}  // namespace

void check_render(const View& view, Problems& problems) {
    if (!view.render_vertices.data) return;  // none of the three (open() refuses one alone)
    check_render_vertices(view, problems);
    check_render_map(view, problems);
    check_render_triangles(view, problems);
}

}  // namespace emesh::detail
