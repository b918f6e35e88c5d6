// validate_vertices.cpp — VERT on its own: finite positions, unit normals, and the header's
// bounds and radius equal to what the positions give (all seven 0 without vertices).
#include <algorithm>
#include <cmath>

#include "validate_checks.h"

namespace emesh::detail {

void check_vertices(const View& view, Problems& problems) {
    Tally non_finite(ErrorCode::non_finite, "vertex positions are NaN or infinite");
    Tally not_unit(ErrorCode::bad_normal, "vertex normals are not unit length (within 1e-3)");
    for (size_t i = 0; i < view.vertices.size; ++i) {
        const Vertex& v = view.vertices[i];
        if (!std::isfinite(v.position[0]) || !std::isfinite(v.position[1]) || !std::isfinite(v.position[2]))
            non_finite.add([&] { return "VERT[" + num(i) + "]"; });
        const double len = std::sqrt(double(v.normal[0]) * v.normal[0] + double(v.normal[1]) * v.normal[1] +
                                     double(v.normal[2]) * v.normal[2]);
        if (!(std::fabs(len - 1.0) <= 1e-3)) not_unit.add([&] { return "VERT[" + num(i) + "], length " + flt(len); });
    }
    non_finite.report(problems);
    not_unit.report(problems);
    if (non_finite.count()) return;  // bounds of NaN mean nothing

    float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, radius = 0;
    if (!view.vertices.empty()) compute_bounds(view.vertices, lo, hi, radius);
    const Header& h = *view.header;
    for (int a = 0; a < 3; ++a)
        if (!(lo[a] == h.bbox_min[a] && hi[a] == h.bbox_max[a])) {
            problems.add(ErrorCode::bad_bounds, "header bounds [" + flt(h.bbox_min[a]) + ", " + flt(h.bbox_max[a]) +
                                                    "] on axis " + num(a) + ", vertices span [" + flt(lo[a]) + ", " +
                                                    flt(hi[a]) + "]");
            break;
        }
    if (!(std::fabs(h.radius - radius) <= 1e-5f * std::max(1.0f, radius)))
        problems.add(ErrorCode::bad_bounds, "header radius " + flt(h.radius) + ", vertices give " + flt(radius));
}

}  // namespace emesh::detail
