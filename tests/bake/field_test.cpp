// Curvature and the direction field on surfaces whose principal directions are known: a cylinder
// (k1 around, k2 = 0 along the axis), a torus (k1 = 1/r around the tube everywhere) and a sphere
// (umbilic everywhere, so only smoothness can be asked for).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "soup_builders.h"
#include "vec3d.h"

using bake_test::bake_ok;
using inkbake::Vec3d;

namespace {

// Open cylinder of radius 1 around +Y, height `height`, as quads.
inkbake::PolygonSoup cylinder(int segments, int rings, float height) {
    std::vector<inkbake::Vec3f> p;
    std::vector<std::vector<uint32_t>> quads;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const double phi = 2 * M_PI * s / segments;
            p.push_back({float(std::cos(phi)), float(height * r / rings), float(std::sin(phi))});
        }
    auto at = [&](int r, int s) { return uint32_t(r * segments + s % segments); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) quads.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)});
    return bake_test::soup(p, quads);
}

// Torus around +Y: tube radius `r` at distance `big_r` from the axis.
inkbake::PolygonSoup torus(int around, int tube, double big_r, double r) {
    std::vector<inkbake::Vec3f> p;
    std::vector<std::vector<uint32_t>> quads;
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < tube; ++j) {
            const double u = 2 * M_PI * i / around, v = 2 * M_PI * j / tube;
            const double rho = big_r + r * std::cos(v);
            p.push_back({float(rho * std::cos(u)), float(r * std::sin(v)), float(rho * std::sin(u))});
        }
    auto at = [&](int i, int j) { return uint32_t((i % around) * tube + j % tube); };
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < tube; ++j) quads.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    return bake_test::soup(p, quads);
}

inkbake::BakeOptions with_field(int symmetry = 2) {
    inkbake::BakeOptions o;
    o.field = true;
    o.field_symmetry = symmetry;
    return o;
}

Vec3d vec(const float v[3]) { return inkbake::to_vec3d(v); }

// Angle in degrees between two directions of an n-field (lines for n = 2, crosses for n = 4):
// the smallest over the n equivalent turns, in [0, 180 / n].
double field_angle_deg(const Vec3d& a, const Vec3d& b, int symmetry) {
    const double c = dot(inkbake::normalized(a), inkbake::normalized(b));
    double angle = std::acos(std::fmax(-1.0, std::fmin(1.0, c))) * 180 / M_PI;
    const double period = 360.0 / symmetry;
    angle = std::fmod(angle, period);
    return std::fmin(angle, period - angle);
}

// Fraction of vertices whose field direction is within `tolerance_deg` of expected(position).
template <class Expected>
double fraction_aligned(const inkbake::BakedMesh& m, int symmetry, double tolerance_deg, Expected expected) {
    size_t ok = 0;
    for (size_t i = 0; i < m.vertices.size(); ++i)
        ok += field_angle_deg(vec(m.field[i].direction), expected(vec(m.vertices[i].position)), symmetry) <= tolerance_deg;
    return double(ok) / double(m.vertices.size());
}

void expect_unit_tangent_finite(const inkbake::BakedMesh& m) {
    ASSERT_EQ(m.field.size(), m.vertices.size());
    for (size_t i = 0; i < m.field.size(); ++i) {
        const emesh::FieldSample& f = m.field[i];
        ASSERT_TRUE(std::isfinite(f.k1) && std::isfinite(f.k2)) << i;
        EXPECT_GE(f.k1, f.k2) << i;
        EXPECT_NEAR(length(vec(f.direction)), 1.0, 1e-5) << i;
        EXPECT_NEAR(length(vec(f.principal)), 1.0, 1e-5) << i;
        EXPECT_NEAR(dot(vec(f.direction), vec(m.vertices[i].normal)), 0.0, 1e-5) << i;
        EXPECT_NEAR(dot(vec(f.principal), vec(m.vertices[i].normal)), 0.0, 1e-5) << i;
    }
}

Vec3d around_y(const Vec3d& p) { return inkbake::normalized(Vec3d{-p.z, 0, p.x}); }

}  // namespace

TEST(Field, CylinderCurvatureIsOneAroundAndZeroAlong) {
    inkbake::BakedMesh m = bake_ok(cylinder(64, 48, 4), with_field());
    expect_unit_tangent_finite(m);
    double k1 = 0, k2 = 0;
    for (const auto& f : m.field) k1 += f.k1, k2 += f.k2;
    EXPECT_NEAR(k1 / m.field.size(), 1.0, 0.02);
    EXPECT_NEAR(k2 / m.field.size(), 0.0, 0.02);
}

TEST(Field, LineFieldOnACylinderFollowsTheCircumference) {
    inkbake::BakedMesh m = bake_ok(cylinder(64, 48, 4), with_field(2));
    EXPECT_GE(fraction_aligned(m, 2, 10.0, around_y), 0.95);
    EXPECT_EQ(m.stats.field_undirected_vertices, 0u);
}

TEST(Field, CrossFieldOnACylinderFollowsTheAxisAndCircumference) {
    inkbake::BakedMesh m = bake_ok(cylinder(64, 48, 4), with_field(4));
    expect_unit_tangent_finite(m);
    EXPECT_GE(fraction_aligned(m, 4, 10.0, around_y), 0.95);
}

TEST(Field, TorusFieldFollowsTheTube) {
    // k1 = 1/r = 1.33 around the tube beats the curvature along the ring (-0.8 .. 0.36)
    // everywhere, so the k1 line field runs around the tube: perpendicular to the ring direction.
    for (int symmetry : {2, 4}) {
        inkbake::BakedMesh m = bake_ok(torus(96, 48, 2.0, 0.75), with_field(symmetry));
        expect_unit_tangent_finite(m);
        auto around_tube = [](const Vec3d& p) {
            const Vec3d ring = around_y(p);
            const Vec3d to_center = inkbake::normalized(Vec3d{p.x, 0, p.z});
            const Vec3d normal = inkbake::normalized(p - 2.0 * to_center);
            return cross(normal, ring);
        };
        EXPECT_GE(fraction_aligned(m, symmetry, 10.0, around_tube), 0.95) << "symmetry " << symmetry;
    }
}

TEST(Field, SphereFieldIsSmooth) {
    // All umbilic: k1 = k2 = 1, and no direction is preferred, so the field must be smooth.
    // Neighbouring directions (the other one projected onto this vertex's tangent plane) differ
    // by less than 5 degrees on average; a random line field would average 45.
    inkbake::BakedMesh m = bake_ok(bake_test::uv_sphere(32, 64), with_field(2));
    expect_unit_tangent_finite(m);
    double k1 = 0, k2 = 0;
    for (const auto& f : m.field) k1 += f.k1, k2 += f.k2;
    EXPECT_NEAR(k1 / m.field.size(), 1.0, 0.05);
    EXPECT_NEAR(k2 / m.field.size(), 1.0, 0.05);
    std::vector<double> diffs;
    for (const auto& e : m.edges) {
        const Vec3d n = vec(m.vertices[e.v0].normal);
        Vec3d other = vec(m.field[e.v1].direction);
        other = other - dot(other, n) * n;
        diffs.push_back(field_angle_deg(vec(m.field[e.v0].direction), other, 2));
    }
    double mean = 0;
    for (double d : diffs) mean += d;
    mean /= double(diffs.size());
    std::sort(diffs.begin(), diffs.end());
    EXPECT_LT(mean, 5.0);
    EXPECT_LT(diffs[diffs.size() * 95 / 100], 10.0);  // and 95% of edges under 10 degrees
    RecordProperty("mean_neighbour_angle_deg", std::to_string(mean));
}

TEST(Field, FlatGridGetsAConstantField) {
    // No curvature at all: the field falls back on the tangent frames, which are equal where the
    // normals are, so every direction is the same.
    inkbake::BakedMesh m = bake_ok(bake_test::grid(6, 5), with_field());
    expect_unit_tangent_finite(m);
    for (const auto& f : m.field) {
        EXPECT_EQ(f.k1, 0.0f);
        EXPECT_NEAR(field_angle_deg(vec(f.direction), vec(m.field[0].direction), 2), 0.0, 1e-6);
    }
}
