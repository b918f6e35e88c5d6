// Mark seeds: the count asked for, blue-noise spacing, valid barycentrics, stable ids, and the
// same bytes every time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "poisson_seeds.h"
#include "soup_builders.h"
#include "vec3d.h"

using bake_test::bake_ok;

namespace {

inkbake::Vec3d seed_position(const inkbake::BakedMesh& m, const emesh::Seed& s) {
    inkbake::Vec3d p;
    for (int c = 0; c < 3; ++c) p += double(s.barycentric[c]) * inkbake::position_of(m.vertices, m.triangles[s.face].v[c]);
    return p;
}

double surface_area(const inkbake::BakedMesh& m) {
    double a = 0;
    for (const auto& t : m.triangles) {
        const auto p0 = inkbake::position_of(m.vertices, t.v[0]), p1 = inkbake::position_of(m.vertices, t.v[1]),
                   p2 = inkbake::position_of(m.vertices, t.v[2]);
        a += 0.5 * length(cross(p1 - p0, p2 - p0));
    }
    return a;
}

void expect_blue_noise_seeds(const inkbake::BakedMesh& m, uint32_t count) {
    ASSERT_EQ(m.seeds.size(), size_t(count));  // sample elimination keeps exactly the count
    std::vector<bool> seen(count, false);
    for (const emesh::Seed& s : m.seeds) {
        ASSERT_LT(s.face, m.triangles.size());
        ASSERT_LT(s.id, count);
        EXPECT_FALSE(seen[s.id]);
        seen[s.id] = true;
        for (float b : s.barycentric) EXPECT_GE(b, 0.0f);
        EXPECT_NEAR(double(s.barycentric[0]) + s.barycentric[1] + s.barycentric[2], 1.0, 1e-6);
        EXPECT_GE(s.phase, 0.0f);
        EXPECT_LT(s.phase, 1.0f);
    }
    // The promise: no two seeds closer than 0.8 r_max = sqrt(A / (2 sqrt(3) N)), the spacing of
    // N points in a hexagonal packing. Uniform random points would break it (their closest pair
    // shrinks like 1/N); measured spacing is stored in the stats and checked brute force here.
    const double r_max = std::sqrt(surface_area(m) / (2 * std::sqrt(3.0) * count));
    double closest = INFINITY;
    for (size_t i = 0; i < m.seeds.size(); ++i)
        for (size_t j = i + 1; j < m.seeds.size(); ++j)
            closest = std::fmin(closest, length(seed_position(m, m.seeds[i]) - seed_position(m, m.seeds[j])));
    EXPECT_GE(closest, 0.8 * r_max);  // measured: 1.26 (sphere) and 1.30 (grid) times r_max
    EXPECT_NEAR(closest, m.stats.seed_spacing, 1e-9 + 1e-6 * closest);
    ::testing::Test::RecordProperty("closest_over_r_max", std::to_string(closest / r_max));
}

inkbake::BakeOptions with_marks(uint32_t count) {
    inkbake::BakeOptions o;
    o.marks = count;
    return o;
}

}  // namespace

TEST(Seeds, SphereGetsTheCountWithBlueNoiseSpacing) {
    expect_blue_noise_seeds(bake_ok(bake_test::uv_sphere(24, 48), with_marks(500)), 500);
}

TEST(Seeds, OpenGridGetsTheCountWithBlueNoiseSpacing) {
    expect_blue_noise_seeds(bake_ok(bake_test::grid(10, 4), with_marks(300)), 300);
}

TEST(Seeds, DensityFollowsArea) {
    // A grid of 10 x 4 unit quads: the left half (x < 5) holds half the area, so about half the seeds.
    inkbake::BakedMesh m = bake_ok(bake_test::grid(10, 4), with_marks(1000));
    size_t left = 0;
    for (const auto& s : m.seeds) left += seed_position(m, s).x < 5;
    EXPECT_NEAR(double(left) / 1000, 0.5, 0.03);
}

TEST(Seeds, SameMeshSameSeedsByteForByte) {
    inkbake::BakedMesh a = bake_ok(bake_test::uv_sphere(12, 24), with_marks(200));
    inkbake::BakedMesh b = bake_ok(bake_test::uv_sphere(12, 24), with_marks(200));
    ASSERT_EQ(a.seeds.size(), b.seeds.size());
    EXPECT_EQ(0, std::memcmp(a.seeds.data(), b.seeds.data(), a.seeds.size() * sizeof(emesh::Seed)));
}
