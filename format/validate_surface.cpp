// validate_surface.cpp — the 1.1 sections' values: FELD (unit tangent directions, ordered
// curvatures) and SEED (barycentrics, phases, ids). Counted per rule, the first offender named.
#include <cmath>

#include "validate_checks.h"

namespace emesh::detail {
namespace {

bool finite3(const float v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
double length3(const float v[3]) { return std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]); }
double dot3(const float a[3], const float b[3]) { return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2]; }

}  // namespace

// FELD: finite, unit (±1e-3) and tangent (|d · n| <= 1e-3 against the stored vertex normal)
// directions, finite curvatures with k1 >= k2.
void check_field(const View& view, Problems& problems) {
    constexpr double kTolerance = 1e-3;
    Tally non_finite(ErrorCode::non_finite, "field samples hold NaN or infinity");
    Tally not_unit(ErrorCode::field_not_unit, "field samples have a direction that is not unit length");
    Tally not_tangent(ErrorCode::field_not_tangent, "field samples have a direction not tangent to the vertex normal");
    Tally unordered(ErrorCode::curvature_unordered, "field samples have k1 < k2");
    auto at = [](size_t i) { return [i] { return "FELD[" + num(i) + "]"; }; };
    for (size_t i = 0; i < view.field.size && i < view.vertices.size; ++i) {
        const FieldSample& f = view.field[i];
        if (!finite3(f.direction) || !finite3(f.principal) || !std::isfinite(f.k1) || !std::isfinite(f.k2)) {
            non_finite.add(at(i));
            continue;
        }
        const float* normal = view.vertices[i].normal;
        if (!(std::fabs(length3(f.direction) - 1) <= kTolerance) || !(std::fabs(length3(f.principal) - 1) <= kTolerance))
            not_unit.add(at(i));
        if (!(std::fabs(dot3(f.direction, normal)) <= kTolerance) || !(std::fabs(dot3(f.principal, normal)) <= kTolerance))
            not_tangent.add(at(i));
        if (!(f.k1 >= f.k2)) unordered.add(at(i));
    }
    for (const Tally* t : {&non_finite, &not_unit, &not_tangent, &unordered}) t->report(problems);
}

// SEED: barycentrics finite, >= 0 and summing to 1 (±1e-5); phases in [0, 1); ids a permutation
// of 0..count-1, so every mark has its own look.
void check_seeds(const View& view, Problems& problems) {
    Tally bary(ErrorCode::seed_bad_barycentric,
               "seeds have barycentric coordinates that are not finite, non-negative and summing to 1");
    Tally phase(ErrorCode::seed_bad_phase, "seeds have a phase outside [0, 1)");
    Tally id(ErrorCode::seed_bad_id, "seeds have an id that repeats or is not below the seed count " + num(view.seeds.size));
    auto at = [](size_t i) { return [i] { return "SEED[" + num(i) + "]"; }; };
    std::vector<uint8_t> seen(view.seeds.size, 0);
    for (size_t i = 0; i < view.seeds.size; ++i) {
        const Seed& s = view.seeds[i];
        const float* b = s.barycentric;
        const bool bary_ok = finite3(b) && b[0] >= 0 && b[1] >= 0 && b[2] >= 0 &&
                             std::fabs(double(b[0]) + b[1] + b[2] - 1.0) <= 1e-5;
        if (!bary_ok) bary.add(at(i));
        if (!(s.phase >= 0.0f && s.phase < 1.0f)) phase.add(at(i));
        const bool id_ok = s.id < view.seeds.size && !seen[s.id];
        if (id_ok) seen[s.id] = 1;
        else id.add(at(i));
    }
    for (const Tally* t : {&bary, &phase, &id}) t->report(problems);
}

}  // namespace emesh::detail
