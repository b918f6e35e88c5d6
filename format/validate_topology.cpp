// validate_topology.cpp — TRIS, EDGE and EVOS against each other.
//
// EDGE is a function of TRIS (SPEC.md): one record per unordered pair of vertices that is a
// triangle side, sorted by (smaller, larger endpoint), with f0 and f1 the two lowest triangles
// using it, face_count how many do, v0 -> v1 f0's direction, v2 and v3 the third vertices of f0
// and f1, and flags that follow from these. This file recomputes all of it from TRIS, in one
// pass over the edges and one over the triangles: with the edges sorted, the records of the
// pairs whose smaller endpoint is a lie in one run, found through a per-vertex start index, and
// a side's record is a binary search in that run. So a 9M-triangle file costs about two
// seconds and an extra 4 bytes per edge and 9 per vertex.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "validate_checks.h"
#include "validate_parallel.h"

namespace emesh::detail {
namespace {

std::string edge_name(size_t i) { return "EDGE[" + num(i) + "]"; }
std::string pair_text(uint32_t a, uint32_t b) { return "(" + num(a) + ", " + num(b) + ")"; }

struct EdgeRecordResult {
    bool ordered;  // sorted, unique and without a degenerate record: the lookup below is sound
};

// Each record on its own, and its order against the previous one.
EdgeRecordResult check_edge_records(const View& view, Problems& problems) {
    Tally unsorted(ErrorCode::edges_unsorted, "edges out of order");
    Tally duplicate(ErrorCode::duplicate_edge, "edges repeat the previous record's pair");
    Tally degenerate(ErrorCode::degenerate_edge, "edges have v0 == v1");
    Tally flags(ErrorCode::bad_edge_flags, "edges have flags that disagree with the edge");
    uint32_t prev_lo = 0, prev_hi = 0;
    for (size_t i = 0; i < view.edges.size; ++i) {
        const Edge& e = view.edges[i];
        const uint32_t lo = std::min(e.v0, e.v1), hi = std::max(e.v0, e.v1);
        if (e.v0 == e.v1) degenerate.add([&] { return edge_name(i) + ": v0 = v1 = " + num(e.v0); });
        if (i > 0 && (lo < prev_lo || (lo == prev_lo && hi < prev_hi)))
            unsorted.add([&] { return edge_name(i) + ": " + pair_text(lo, hi) + " after " + pair_text(prev_lo, prev_hi); });
        else if (i > 0 && lo == prev_lo && hi == prev_hi)
            duplicate.add([&] { return edge_name(i) + ": " + pair_text(lo, hi); });
        prev_lo = lo, prev_hi = hi;

        // Flags against the record's own face_count and f1; whether those are right is checked
        // against TRIS below. BOUNDARY: one face; NONMANIFOLD: more than two; ALWAYS_DRAW: either;
        // CREASE and INCONSISTENT compare f0 with f1, so need one.
        const uint32_t fc = e.face_count;
        const bool boundary = e.flags & kEdgeBoundary, nonmanifold = e.flags & kEdgeNonManifold;
        const bool always = e.flags & kEdgeAlwaysDraw;
        const char* why = nullptr;
        if (e.flags & ~uint32_t(kEdgeKnownFlags)) why = "unknown flag bits";
        else if (boundary != (fc == 1)) why = "BOUNDARY is set exactly when face_count is 1";
        else if (nonmanifold != (fc > 2)) why = "NONMANIFOLD is set exactly when face_count is above 2";
        else if (always != (boundary || nonmanifold)) why = "ALWAYS_DRAW is set exactly on BOUNDARY and NONMANIFOLD edges";
        else if (e.f1 == kNoIndex && (e.flags & (kEdgeCrease | kEdgeInconsistent))) why = "CREASE or INCONSISTENT without f1";
        if (why) flags.add([&] { return edge_name(i) + ": flags " + num(e.flags) + ", face_count " + num(fc) + ": " + why; });
    }
    for (const Tally* t : {&unsorted, &duplicate, &degenerate, &flags}) t->report(problems);
    return {unsorted.count() == 0 && duplicate.count() == 0 && degenerate.count() == 0};
}

// The EVO is the edge's vertices as stored, so a runtime may use either: v3 is v2 on an
// ALWAYS_DRAW edge. A v3 that is none without ALWAYS_DRAW (flags already reported) has no
// position to compare with, and is skipped rather than read.
void check_evos(const View& view, Problems& problems) {
    struct Part {
        Tally differ{ErrorCode::evo_mismatch, "EVOs differ from the vertices their edges name"};
        Tally non_finite{ErrorCode::non_finite, "EVOs hold NaN or infinity"};
    };
    const Vertex* vs = view.vertices.data;
    const size_t nv = view.vertices.size, n = std::min(view.edges.size, view.evos.size);
    constexpr size_t kPart = size_t(1) << 20;  // edges per task
    std::vector<Part> parts((n + kPart - 1) / kPart);
    run_tasks(parts.size(), uint64_t(n) * (sizeof(Edge) + sizeof(Evo)), [&](size_t p) {
        Part& part = parts[p];
        for (size_t i = p * kPart; i < std::min(n, (p + 1) * kPart); ++i) {
            const Edge& e = view.edges[i];
            const Evo& evo = view.evos[i];
            const uint32_t v3 = (e.flags & kEdgeAlwaysDraw) ? e.v2 : e.v3;
            bool same = std::memcmp(evo.v0, vs[e.v0].position, 12) == 0 && std::memcmp(evo.v1, vs[e.v1].position, 12) == 0 &&
                        std::memcmp(evo.v2, vs[e.v2].position, 12) == 0 && std::memcmp(evo.n0, vs[e.v0].normal, 12) == 0 &&
                        std::memcmp(evo.n1, vs[e.v1].normal, 12) == 0;
            if (v3 < nv) same = same && std::memcmp(evo.v3, vs[v3].position, 12) == 0;
            if (!same) part.differ.add([&] { return "EVOS[" + num(i) + "], against " + edge_name(i); });
            const float* f = reinterpret_cast<const float*>(&evo);  // 18 packed floats
            bool finite = true;
            for (int k = 0; k < 18; ++k) finite = finite && std::isfinite(f[k]);
            if (!finite) part.non_finite.add([&] { return "EVOS[" + num(i) + "]"; });
        }
    });
    Part all;
    for (const Part& part : parts) {
        all.differ.merge(part.differ);
        all.non_finite.merge(part.non_finite);
    }
    all.differ.report(problems);
    all.non_finite.report(problems);
}

// Every triangle side against its record, in triangle order, so the first triangle to use an
// edge must be its f0 and the second its f1.
void check_against_triangles(const View& view, Problems& problems) {
    const size_t nv = view.vertices.size, ne = view.edges.size;
    const Edge* edges = view.edges.data;
    // start[a] .. start[a + 1]: the records whose smaller endpoint is a.
    std::vector<size_t> start(nv + 1, 0);
    for (size_t i = 0; i < ne; ++i) ++start[std::min(edges[i].v0, edges[i].v1) + 1];
    for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<uint32_t> uses(ne, 0);
    std::vector<uint8_t> vertex_used(nv, 0);

    Tally degenerate(ErrorCode::degenerate_triangle, "triangles name one vertex twice");
    Tally missing(ErrorCode::missing_edge, "triangle sides have no edge record");
    Tally faces(ErrorCode::edge_faces_mismatch, "edges name other faces than the triangles that use them");
    Tally verts(ErrorCode::edge_vertices_mismatch, "edges disagree with the corners of their faces");
    Tally flags(ErrorCode::bad_edge_flags, "edges have an INCONSISTENT flag that disagrees with their faces' windings");
    Tally unused(ErrorCode::unused_edge, "edge records are no triangle's side");
    Tally unused_vertex(ErrorCode::unused_vertex, "vertices are used by no triangle");

    for (size_t t = 0; t < view.triangles.size; ++t) {
        const uint32_t* v = view.triangles[t].v;
        vertex_used[v[0]] = vertex_used[v[1]] = vertex_used[v[2]] = 1;
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) {
            degenerate.add([&] { return "TRIS[" + num(t) + "] = (" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + ")"; });
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const uint32_t p = v[k], q = v[(k + 1) % 3], o = v[(k + 2) % 3];
            const uint32_t lo = std::min(p, q), hi = std::max(p, q);
            const Edge* first = edges + start[lo];
            const Edge* last = edges + start[lo + 1];
            const Edge* found = std::lower_bound(first, last, hi, [](const Edge& e, uint32_t h) { return std::max(e.v0, e.v1) < h; });
            if (found == last || std::max(found->v0, found->v1) != hi) {
                missing.add([&] { return "TRIS[" + num(t) + "] side " + pair_text(p, q); });
                continue;
            }
            const size_t i = size_t(found - edges);
            const Edge& e = *found;
            const uint32_t seen = uses[i]++;
            if (seen == 0) {
                if (e.f0 != t) faces.add([&] { return edge_name(i) + ": f0 = " + num(e.f0) + ", the first triangle using it is " + num(t); });
                else if (e.v0 != p || e.v2 != o)
                    verts.add([&] { return edge_name(i) + ": v0, v1, v2 = " + num(e.v0) + ", " + num(e.v1) + ", " + num(e.v2) +
                                           "; f0 = TRIS[" + num(t) + "] gives " + num(p) + ", " + num(q) + ", " + num(o); });
            } else if (seen == 1) {
                if (e.f1 != t) faces.add([&] { return edge_name(i) + ": f1 = " + num(e.f1) + ", the second triangle using it is " + num(t); });
                else if (e.v3 != o) verts.add([&] { return edge_name(i) + ": v3 = " + num(e.v3) + ", f1 = TRIS[" + num(t) + "] gives " + num(o); });
                else if (bool(e.flags & kEdgeInconsistent) != (p == e.v0))
                    flags.add([&] { return edge_name(i) + ": INCONSISTENT is " + (p == e.v0 ? "clear" : "set") + " but f1 runs " +
                                           (p == e.v0 ? "v0 -> v1 like f0" : "v1 -> v0"); });
            }
        }
    }
    for (size_t i = 0; i < ne; ++i) {
        const Edge& e = edges[i];
        const uint32_t n = uses[i];
        if (n == 0) {
            unused.add([&] { return edge_name(i) + " " + pair_text(e.v0, e.v1); });
        } else if (e.face_count != n) {
            faces.add([&] { return edge_name(i) + ": face_count " + num(e.face_count) + ", " + num(n) + " triangles use it"; });
        } else if (n == 1 && e.f1 != kNoIndex) {
            faces.add([&] { return edge_name(i) + ": f1 = " + num(e.f1) + " on an edge only one triangle uses"; });
        } else if (n == 1 && e.v3 != kNoIndex) {
            verts.add([&] { return edge_name(i) + ": v3 = " + num(e.v3) + " on an edge only one triangle uses"; });
        }
    }
    for (size_t v = 0; v < nv; ++v)
        if (!vertex_used[v]) unused_vertex.add([&] { return "VERT[" + num(v) + "]"; });
    for (const Tally* t : {&degenerate, &missing, &faces, &verts, &flags, &unused, &unused_vertex}) t->report(problems);
}

}  // namespace

void check_topology(const View& view, Problems& problems) {
    const EdgeRecordResult records = check_edge_records(view, problems);
    check_evos(view, problems);
    // Unsorted or repeated records make "the record of a side" ambiguous; they are reported
    // above, and the comparison with TRIS waits for a file that has them in order.
    if (records.ordered) check_against_triangles(view, problems);
}

}  // namespace emesh::detail
