// Shape simplification's bake side (smoothed_normals.h, SNRM): the heat step keeps what it must
// keep (a flat plane, a sphere's radial normals: its components are eigenfunctions of the
// Laplacian, so only their length changes), removes what it should (noise on a sphere's normals,
// more at coarser scales), stops at hard edges (a cube's faces stay flat), and inkbake's
// --simplify-scales parsing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "smoothed_normals.h"
#include "soup_builders.h"

namespace {

using inkbake::BakedMesh;
using inkbake::BakeOptions;

double angle_deg(const float a[3], const double b[3]) {
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / lb;
    return std::acos(std::fmin(1.0, std::fmax(-1.0, c))) * 180.0 / M_PI;
}

// Level `level` of vertex v of SNRM-layout words.
void decoded(const std::vector<uint32_t>& words, size_t count, size_t level, size_t v, float n[3]) {
    emesh::decode_octahedral(words[level * count + v], n);
}

BakedMesh sphere_mesh() { return bake_test::bake_ok(bake_test::uv_sphere(48, 96)); }

TEST(SmoothedNormals, AFlatPlaneKeepsItsNormalAtEveryScale) {
    const BakedMesh m = bake_test::bake_ok(bake_test::grid(20, 20));
    const std::vector<uint32_t> words = inkbake::smoothed_normals(m.vertices, m.triangles, {0.05f, 0.5f, 5.0f}, 1.0);
    ASSERT_EQ(words.size(), 3 * m.vertices.size());
    for (size_t l = 0; l < 3; ++l)
        for (size_t v = 0; v < m.vertices.size(); ++v) {
            float n[3];
            decoded(words, m.vertices.size(), l, v, n);
            const double own[3] = {m.vertices[v].normal[0], m.vertices[v].normal[1], m.vertices[v].normal[2]};
            ASSERT_LT(angle_deg(n, own), 0.01) << "level " << l << " vertex " << v;
        }
}

TEST(SmoothedNormals, ASphereKeepsItsRadialNormals) {
    const BakedMesh m = sphere_mesh();
    const std::vector<uint32_t> words = inkbake::smoothed_normals(m.vertices, m.triangles, inkbake::kDefaultSimplifyScales, 1.0);
    double worst = 0;
    for (size_t l = 0; l < 3; ++l)
        for (size_t v = 0; v < m.vertices.size(); ++v) {
            float n[3];
            decoded(words, m.vertices.size(), l, v, n);
            const double radial[3] = {m.vertices[v].position[0], m.vertices[v].position[1], m.vertices[v].position[2]};
            worst = std::fmax(worst, angle_deg(n, radial));
        }
    EXPECT_LT(worst, 0.5);
}

// Normals with random tilts of about 15 degrees: each scale brings them closer to the radial
// direction, and the coarsest (0.12 radii) to within a fifth of the noise.
TEST(SmoothedNormals, NoiseOnASphereIsSmoothedAwayMoreAtCoarserScales) {
    BakedMesh m = sphere_mesh();
    std::mt19937 rng(3);
    std::normal_distribution<float> tilt(0.0f, 0.27f);
    double noisy_mean = 0;
    for (emesh::Vertex& v : m.vertices) {
        float n[3] = {v.position[0] + tilt(rng), v.position[1] + tilt(rng), v.position[2] + tilt(rng)};
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int c = 0; c < 3; ++c) v.normal[c] = n[c] / len;
        const double radial[3] = {v.position[0], v.position[1], v.position[2]};
        noisy_mean += angle_deg(v.normal, radial) / double(m.vertices.size());
    }
    const std::vector<uint32_t> words = inkbake::smoothed_normals(m.vertices, m.triangles, inkbake::kDefaultSimplifyScales, 1.0);
    double previous = noisy_mean;
    for (size_t l = 0; l < 3; ++l) {
        double mean = 0;
        for (size_t v = 0; v < m.vertices.size(); ++v) {
            float n[3];
            decoded(words, m.vertices.size(), l, v, n);
            const double radial[3] = {m.vertices[v].position[0], m.vertices[v].position[1], m.vertices[v].position[2]};
            mean += angle_deg(n, radial) / double(m.vertices.size());
        }
        std::printf("[ smoothing ] noise %.2f deg mean; scale %.2f: %.2f deg\n", noisy_mean,
                    double(inkbake::kDefaultSimplifyScales[l]), mean);
        EXPECT_LT(mean, previous) << "level " << l;
        previous = mean;
    }
    EXPECT_LT(previous, noisy_mean / 5);
}

// A cube baked without normals has hard edges (render vertices, one set per face): smoothing
// over the render triangles never crosses them, so every level is the face's own normal.
TEST(SmoothedNormals, TheBakeSmoothsOverRenderVerticesSoHardEdgesStayHard) {
    BakeOptions options;
    options.simplify_scales = {0.1f, 1.0f};
    const BakedMesh m = bake_test::bake_ok(bake_test::cube_quads(), options);
    ASSERT_EQ(m.render_vertices.size(), 24u);
    ASSERT_EQ(m.smoothed_normals.size(), 2 * 24u);
    for (size_t l = 0; l < 2; ++l)
        for (size_t v = 0; v < 24; ++v) {
            float n[3];
            decoded(m.smoothed_normals, 24, l, v, n);
            const double own[3] = {m.render_vertices[v].normal[0], m.render_vertices[v].normal[1], m.render_vertices[v].normal[2]};
            EXPECT_LT(angle_deg(n, own), 0.01) << "level " << l << " render vertex " << v;
        }
    // A smooth mesh gets them per welded vertex, and its CREASE flags follow the run rule (the
    // file is 1.3): none on a sphere.
    options.simplify_scales = {0.05f};
    const BakedMesh sphere = bake_test::bake_ok(bake_test::uv_sphere(24, 48), options);
    EXPECT_TRUE(sphere.render_vertices.empty());
    EXPECT_EQ(sphere.smoothed_normals.size(), sphere.vertices.size());
    EXPECT_EQ(sphere.stats.crease_edges, 0u);
}

// The same cube with every render vertex's normal tilted at random by about 10 degrees, smoothed
// at 100 model radii (far beyond a face): each face's four render vertices share only each other
// (and have equal masses, the corners' Voronoi areas of a square split in two),
// so every one of them comes to its face's mean tilted normal (computed here), and none leans
// toward a neighbouring face, 90 degrees away, whose vertices it does not share.
TEST(SmoothedNormals, NoiseOnAHardFaceAveragesWithinTheFaceOnly) {
    const BakedMesh m = bake_test::bake_ok(bake_test::cube_quads());
    ASSERT_EQ(m.render_vertices.size(), 24u);
    std::vector<emesh::Vertex> tilted = m.render_vertices;
    std::mt19937 rng(11);
    std::normal_distribution<float> tilt(0.0f, 0.18f);
    for (emesh::Vertex& v : tilted) {
        float n[3] = {v.normal[0] + tilt(rng), v.normal[1] + tilt(rng), v.normal[2] + tilt(rng)};
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int c = 0; c < 3; ++c) v.normal[c] = n[c] / len;
    }
    // A face's render vertices are those with its normal before the tilt.
    auto same_face = [&](size_t a, size_t b) {
        const float* p = m.render_vertices[a].normal;
        const float* q = m.render_vertices[b].normal;
        return p[0] * q[0] + p[1] * q[1] + p[2] * q[2] > 0.99f;
    };
    const std::vector<uint32_t> words = inkbake::smoothed_normals(tilted, m.render_triangles, {100.0f}, 1.0);
    double worst = 0, tilted_worst = 0;
    for (size_t v = 0; v < 24; ++v) {
        double mean[3] = {0, 0, 0};
        for (size_t u = 0; u < 24; ++u)
            if (same_face(u, v))
                for (int c = 0; c < 3; ++c) mean[c] += tilted[u].normal[c];
        float n[3];
        decoded(words, 24, 0, v, n);
        worst = std::fmax(worst, angle_deg(n, mean));
        tilted_worst = std::fmax(tilted_worst, angle_deg(tilted[v].normal, mean));
    }
    std::printf("[ smoothing ] cube faces: tilted normals up to %.2f deg from their face's mean, smoothed %.3f deg\n",
                tilted_worst, worst);
    EXPECT_GT(tilted_worst, 5.0);
    EXPECT_LT(worst, 0.05);
}

TEST(SmoothedNormals, ScaleListsAreParsedOrRefusedWithTheReason) {
    std::vector<float> scales;
    std::string problem;
    ASSERT_TRUE(inkbake::parse_simplify_scales("0.02,0.05,0.12", scales, problem)) << problem;
    EXPECT_EQ(scales, (std::vector<float>{0.02f, 0.05f, 0.12f}));
    ASSERT_TRUE(inkbake::parse_simplify_scales("10", scales, problem)) << problem;
    const struct {
        const char* text;
        const char* reason;
    } bad[] = {
        {"", "scale 1 (\"\") is not a number"},
        {"0.1,", "scale 2 (\"\") is not a number"},
        {"0.1,x", "scale 2 (\"x\") is not a number"},
        {"0", "scale 1 (0) is not above 0 and at most 10 model radii"},
        {"11", "scale 1 (11) is not above 0 and at most 10 model radii"},
        {"0.05,0.02", "scale 2 (0.02) is not above scale 1: the scales increase"},
        {"0.1,0.1", "scale 2 (0.1) is not above scale 1: the scales increase"},
        {"1,2,3,4,5,6,7,8,9", "more than 8 scales"},
        {"nan", "scale 1 (\"nan\") is not a number"},
        {"1e-50", "scale 1 (1e-50) is not above 0 and at most 10 model radii"},
    };
    for (const auto& b : bad) {
        EXPECT_FALSE(inkbake::parse_simplify_scales(b.text, scales, problem)) << b.text;
        EXPECT_EQ(problem, b.reason) << b.text;
    }
}

}  // namespace
