// triangulate.cpp — ear clipping in the plane of the polygon.
#include "triangulate.h"

#include <cmath>

namespace inkbake {
namespace {

void emit(std::vector<SoupTriangle>& out, uint32_t polygon, const uint32_t* v, const uint32_t* n, const std::vector<uint32_t>& corners,
          size_t a, size_t b, size_t c, size_t count) {
    auto adjacent = [count](size_t i, size_t j) { return (i + 1) % count == j; };
    SoupTriangle t;
    t.polygon = polygon;
    const size_t idx[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) {
        t.v[k] = v[corners[idx[k]]];
        t.n[k] = n ? n[corners[idx[k]]] : kNoNormal;
    }
    t.input_edge_mask = uint8_t((adjacent(a, b) ? 1 : 0) | (adjacent(b, c) ? 2 : 0) | (adjacent(c, a) ? 4 : 0));
    out.push_back(t);
}

// Twice the signed area of the 2D triangle (a, b, c).
inline double cross2(double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

}  // namespace

void triangulate_polygon(uint32_t polygon, const uint32_t* v, const uint32_t* n, size_t count, const std::vector<Vec3f>& positions,
                         std::vector<SoupTriangle>& out, TriangulateScratch& s) {
    // Corners, minus consecutive repeats of a welded vertex (cyclically).
    std::vector<uint32_t>& corners = s.corners;
    corners.clear();
    for (size_t i = 0; i < count; ++i)
        if (corners.empty() || v[corners.back()] != v[i]) corners.push_back(uint32_t(i));
    while (corners.size() > 1 && v[corners.back()] == v[corners.front()]) corners.pop_back();
    const size_t m = corners.size();
    if (m < 3) {
        // Nothing but a repeated vertex: still report it as a degenerate triangle for the stats.
        if (count >= 3) emit(out, polygon, v, n, {0, 1, 2}, 0, 1, 2, 3);
        return;
    }
    if (m == 3) {
        emit(out, polygon, v, n, corners, 0, 1, 2, m);
        return;
    }

    // Newell's normal: robust for non-planar and concave polygons.
    double nx = 0, ny = 0, nz = 0;
    for (size_t i = 0; i < m; ++i) {
        const Vec3f& p = positions[v[corners[i]]];
        const Vec3f& q = positions[v[corners[(i + 1) % m]]];
        nx += (double(p.y) - q.y) * (double(p.z) + q.z);
        ny += (double(p.z) - q.z) * (double(p.x) + q.x);
        nz += (double(p.x) - q.x) * (double(p.y) + q.y);
    }
    const double ax = std::fabs(nx), ay = std::fabs(ny), az = std::fabs(nz);
    if (!(ax + ay + az > 0)) {  // zero area or NaN: no plane to work in
        for (size_t i = 1; i + 1 < m; ++i) emit(out, polygon, v, n, corners, 0, i, i + 1, m);
        return;
    }
    // Project by dropping the dominant axis, keeping the orientation counter-clockwise.
    // (The quad path below and ear clipping both work on this projection.)
    s.u.resize(m);
    s.w.resize(m);
    for (size_t i = 0; i < m; ++i) {
        const Vec3f& p = positions[v[corners[i]]];
        if (az >= ax && az >= ay) {
            s.u[i] = p.x;
            s.w[i] = nz > 0 ? p.y : -double(p.y);
        } else if (ax >= ay) {
            s.u[i] = p.y;
            s.w[i] = nx > 0 ? p.z : -double(p.z);
        } else {
            s.u[i] = p.z;
            s.w[i] = ny > 0 ? p.x : -double(p.x);
        }
    }
    if (m == 4) {
        // A quad splits along the shorter of its valid diagonals: a choice made by the geometry,
        // not by which corner the file listed first, so the same surface triangulates the same
        // way from any file (and the split is the better-shaped one).
        auto positive = [&](size_t a, size_t b, size_t c) {
            return cross2(s.u[a], s.w[a], s.u[b], s.w[b], s.u[c], s.w[c]) > 0;
        };
        auto length2 = [&](size_t a, size_t b) {
            const Vec3f& p = positions[v[corners[a]]];
            const Vec3f& q = positions[v[corners[b]]];
            const double dx = double(p.x) - q.x, dy = double(p.y) - q.y, dz = double(p.z) - q.z;
            return dx * dx + dy * dy + dz * dz;
        };
        const bool split02 = positive(0, 1, 2) && positive(0, 2, 3);
        const bool split13 = positive(1, 2, 3) && positive(1, 3, 0);
        if (split02 || split13) {
            if (split02 && (!split13 || length2(0, 2) <= length2(1, 3))) {
                emit(out, polygon, v, n, corners, 0, 1, 2, m);
                emit(out, polygon, v, n, corners, 0, 2, 3, m);
            } else {
                emit(out, polygon, v, n, corners, 1, 2, 3, m);
                emit(out, polygon, v, n, corners, 1, 3, 0, m);
            }
            return;
        }
    }
    s.prev.resize(m);
    s.next.resize(m);
    for (size_t i = 0; i < m; ++i) {
        s.prev[i] = uint32_t((i + m - 1) % m);
        s.next[i] = uint32_t((i + 1) % m);
    }
    auto is_ear = [&](uint32_t b) {
        const uint32_t a = s.prev[b], c = s.next[b];
        const double area = cross2(s.u[a], s.w[a], s.u[b], s.w[b], s.u[c], s.w[c]);
        if (!(area > 0)) return false;  // reflex or collinear corner
        for (uint32_t p = s.next[c]; p != a; p = s.next[p]) {
            // A vertex inside (or on) the candidate ear blocks it, unless it is at an ear corner.
            if (v[corners[p]] == v[corners[a]] || v[corners[p]] == v[corners[b]] || v[corners[p]] == v[corners[c]])
                continue;
            const double d0 = cross2(s.u[a], s.w[a], s.u[b], s.w[b], s.u[p], s.w[p]);
            const double d1 = cross2(s.u[b], s.w[b], s.u[c], s.w[c], s.u[p], s.w[p]);
            const double d2 = cross2(s.u[c], s.w[c], s.u[a], s.w[a], s.u[p], s.w[p]);
            if (d0 >= 0 && d1 >= 0 && d2 >= 0) return false;
        }
        return true;
    };
    size_t remaining = m;
    uint32_t cur = 0;
    size_t since_last_ear = 0;
    while (remaining > 3) {
        if (is_ear(cur)) {
            emit(out, polygon, v, n, corners, s.prev[cur], cur, s.next[cur], m);
            const uint32_t a = s.prev[cur], c = s.next[cur];
            s.next[a] = c;
            s.prev[c] = a;
            --remaining;
            cur = c;
            since_last_ear = 0;
            continue;
        }
        cur = s.next[cur];
        if (++since_last_ear > remaining) {
            // No ear anywhere: the rest is not a simple polygon. Finish it as a fan.
            const uint32_t start = cur;
            for (uint32_t b = s.next[start]; s.next[b] != start; b = s.next[b])
                emit(out, polygon, v, n, corners, start, b, s.next[b], m);
            return;
        }
    }
    emit(out, polygon, v, n, corners, s.prev[cur], cur, s.next[cur], m);
}

}  // namespace inkbake
