// Issue 13's test sphere (make_scan_sphere, test_meshes.h): a closed geodesic sphere of the stated
// size, its noise radial, within its amplitude, present, smooth and the same on every run; and
// inkbake takes its OBJ as one closed, outward surface whose normals it computes, one per vertex.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

double radius_of(const emesh::Vertex& v) {
    return std::sqrt(double(v.position[0]) * v.position[0] + double(v.position[1]) * v.position[1] +
                     double(v.position[2]) * v.position[2]);
}

// Every directed side of a triangle once, and the same side the other way round once: closed,
// manifold and consistently wound.
bool closed_and_consistent(const TestMesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> sides;
    for (const emesh::Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++sides[{t.v[k], t.v[(k + 1) % 3]}];
    for (const auto& [side, count] : sides) {
        const auto back = sides.find({side.second, side.first});
        if (count != 1 || back == sides.end() || back->second != 1) return false;
    }
    return true;
}

// The volume enclosed, by the divergence theorem: positive when the triangles face outward.
double signed_volume(const TestMesh& mesh) {
    double volume = 0;
    for (const emesh::Triangle& t : mesh.triangles) {
        const float* a = mesh.vertices[t.v[0]].position;
        const float* b = mesh.vertices[t.v[1]].position;
        const float* c = mesh.vertices[t.v[2]].position;
        volume += (double(a[0]) * (double(b[1]) * c[2] - double(b[2]) * c[1]) -
                   double(a[1]) * (double(b[0]) * c[2] - double(b[2]) * c[0]) +
                   double(a[2]) * (double(b[0]) * c[1] - double(b[1]) * c[0])) / 6.0;
    }
    return volume;
}

TEST(ScanSphere, GeodesicSpheresAreClosedOutwardAndOfTheirSize) {
    for (int d : {1, 2, 7, 45}) {
        SCOPED_TRACE("divisions " + std::to_string(d));
        const TestMesh mesh = make_geodesic_sphere(d);
        EXPECT_EQ(mesh.vertices.size(), size_t(10 * d * d + 2));
        EXPECT_EQ(mesh.triangles.size(), size_t(20 * d * d));
        EXPECT_TRUE(closed_and_consistent(mesh));
        double lowest = 2, highest = 0;
        for (const emesh::Vertex& v : mesh.vertices) {
            lowest = std::min(lowest, radius_of(v));
            highest = std::max(highest, radius_of(v));
        }
        EXPECT_NEAR(lowest, 1.0, 1e-6);
        EXPECT_NEAR(highest, 1.0, 1e-6);
        // Outward, and closer to the ball's volume the finer it is: the icosahedron's is 2.536,
        // a chord's sag shrinks with the square of the edge.
        const double ball = 4.0 / 3.0 * M_PI;
        EXPECT_GT(signed_volume(mesh), 0.6 * ball);
        EXPECT_LT(signed_volume(mesh), ball);
        if (d == 45) {
            EXPECT_GT(signed_volume(mesh), 0.999 * ball);
        }
    }
}

TEST(ScanSphere, NoiseIsRadialWithinItsAmplitudeAndPresent) {
    const TestMesh noisy = make_scan_sphere(true), clean = make_scan_sphere(false);
    ASSERT_EQ(noisy.vertices.size(), 20252u);  // 10 * 45^2 + 2
    ASSERT_EQ(noisy.triangles.size(), 40500u);  // about 40k, as the test asks
    ASSERT_EQ(clean.vertices.size(), noisy.vertices.size());
    EXPECT_TRUE(closed_and_consistent(noisy));
    // The same triangles: only the radii differ.
    ASSERT_EQ(std::memcmp(noisy.triangles.data(), clean.triangles.data(), noisy.triangles.size() * sizeof(emesh::Triangle)), 0);
    const double amplitude = ScanNoise{}.amplitude;
    double sum = 0, sum_squares = 0, lowest = 2, highest = 0;
    for (size_t i = 0; i < noisy.vertices.size(); ++i) {
        const double r = radius_of(noisy.vertices[i]);
        EXPECT_NEAR(radius_of(clean.vertices[i]), 1.0, 1e-6);
        // Moved along its own radius: the direction is the clean vertex's.
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(noisy.vertices[i].position[c] / r, clean.vertices[i].position[c], 1e-6);
        lowest = std::min(lowest, r);
        highest = std::max(highest, r);
        sum += r;
        sum_squares += r * r;
    }
    const double n = double(noisy.vertices.size()), mean = sum / n;
    const double deviation = std::sqrt(std::max(0.0, sum_squares / n - mean * mean));
    EXPECT_GE(lowest, 1.0 - amplitude - 1e-6);
    EXPECT_LE(highest, 1.0 + amplitude + 1e-6);
    // Present: the bumps use a good part of the amplitude, both ways, about the unit radius.
    EXPECT_LT(lowest, 1.0 - 0.4 * amplitude);
    EXPECT_GT(highest, 1.0 + 0.4 * amplitude);
    EXPECT_NEAR(mean, 1.0, 0.1 * amplitude);
    EXPECT_GT(deviation, 0.1 * amplitude);
}

TEST(ScanSphere, NoiseIsSmoothAndBoundedEverywhere) {
    const ScanNoise noise;
    double largest = 0;
    for (int i = 0; i < 2000; ++i) {
        // Points spread through the cube about the sphere, off the lattice.
        const double x = std::sin(i * 1.7) * 1.1, y = std::cos(i * 2.3) * 1.1, z = std::sin(i * 0.37 + 1) * 1.1;
        const double here = scan_noise(x, y, z, noise);
        largest = std::max(largest, std::abs(here));
        ASSERT_LE(std::abs(here), 1.0);
        // A step of a hundredth of the finest lattice moves it little: no steps, no jumps.
        const double step = noise.feature / 4 / 100;
        EXPECT_LT(std::abs(scan_noise(x + step, y, z, noise) - here), 0.05);
        EXPECT_LT(std::abs(scan_noise(x, y - step, z + step, noise) - here), 0.05);
    }
    EXPECT_GT(largest, 0.3);
}

// make_scan_sphere(true)'s vertex 100, as this code first made it.
constexpr double kPinnedRadius100 = 0.9952000093;

TEST(ScanSphere, TheSameSphereOnEveryRunAndAnotherForAnotherSeed) {
    const TestMesh first = make_scan_sphere(true), second = make_scan_sphere(true);
    ASSERT_EQ(first.vertices.size(), second.vertices.size());
    EXPECT_EQ(std::memcmp(first.vertices.data(), second.vertices.data(), first.vertices.size() * sizeof(emesh::Vertex)), 0);
    // On every machine too: one vertex's radius, pinned (it changes only with the noise itself,
    // which would make earlier measurements of the sphere incomparable).
    EXPECT_NEAR(radius_of(first.vertices[100]), kPinnedRadius100, 1e-6);
    ScanNoise other;
    other.seed = 2;
    const TestMesh reseeded = make_noisy_sphere(kScanSphereDivisions, other);
    int moved = 0;
    for (size_t i = 0; i < first.vertices.size(); ++i) moved += std::abs(radius_of(first.vertices[i]) - radius_of(reseeded.vertices[i])) > 1e-4;
    EXPECT_GT(moved, int(first.vertices.size()) / 2);
}

TEST(ScanSphere, BakesAsOneClosedSmoothSurfaceWithComputedNormals) {
    const std::string obj = scratch_dir() + "scan_sphere.obj", baked = scratch_dir() + "scan_sphere.emesh";
    write_obj(obj, {make_scan_sphere(true)});
    const std::string text = read_file(obj);
    EXPECT_EQ(text.find("vn "), std::string::npos) << "no normals: the bake computes them, as for a scan";
    ASSERT_EQ(run_program(inkbake_path(), {obj, "-o", baked}).exit_code, 0);
    const CommandResult info = run_command({program("emesh"), "info", baked, "--json"});
    ASSERT_EQ(info.exit_code, 0) << info.err;
    for (const char* expected : {"\"vertices\": 20252", "\"triangles\": 40500", "\"boundary_edges\": 0",
                                 "\"nonmanifold_edges\": 0", "\"flipped_triangles\": 0", "\"components\": 1",
                                 "\"computed_normals\": 20252", "\"render_vertices\": 20252"})
        EXPECT_NE(info.out.find(expected), std::string::npos) << expected << " in\n" << info.out;
}

}  // namespace
}  // namespace inkfin_test
