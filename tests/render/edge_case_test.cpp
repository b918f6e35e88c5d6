// Meshes at the edge of what a file may hold: nothing at all, and one lone triangle (whose
// three edges are boundaries, drawn always, from both sides).
#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

TEST(RenderEdgeCases, EmptyMeshGivesBlankPaper) {
    const std::string mesh = scratch_dir() + "empty.emesh";
    write_emesh(mesh, TestMesh{});
    const Picture p = draw_in_process(mesh, {"--size", "64x48", "--background", "102030"});
    ASSERT_EQ(p.width, 64);
    ASSERT_EQ(p.height, 48);
    long other = 0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) other += !(p.at(x, y)[0] == 0x10 && p.at(x, y)[1] == 0x20 && p.at(x, y)[2] == 0x30);
    EXPECT_EQ(other, 0);
}

// One triangle in the z = 0 plane, seen from the front and from behind.
TEST(RenderEdgeCases, LoneTriangleHasItsThreeBoundaryEdgesFromBothSides) {
    TestMesh mesh;
    mesh.vertices.resize(3);
    const float corners[3][2] = {{-1, -1}, {1, -1}, {-1, 1}};
    for (int i = 0; i < 3; ++i) {
        mesh.vertices[i].position[0] = corners[i][0];
        mesh.vertices[i].position[1] = corners[i][1];
        mesh.vertices[i].normal[2] = 1;
    }
    mesh.triangles.push_back({{0, 1, 2}});
    const std::string file = scratch_dir() + "triangle.emesh";
    write_emesh(file, mesh);
    for (const char* view : {"0,0", "180,0"}) {
        SCOPED_TRACE(view);
        const Picture p = draw_in_process(file, {"--size", "128x128", "--ortho", "--view", view, "--passes", "outline",
                                                 "--line-width", "4"});
        ASSERT_EQ(p.width, 128);
        // Radius sqrt(2) about the center (0, 0): a unit is 0.9 * 64 / sqrt(2) pixels.
        const double unit = 0.9 * 64 / std::sqrt(2.0);
        const double flip = std::string(view) == "0,0" ? 1 : -1;  // from behind, +x is on the left
        auto pixel = [&](double x, double y) { return std::pair<int, int>{int(64 + flip * x * unit), int(64 - y * unit)}; };
        for (auto [x, y] : {std::pair{0.0, -1.0}, std::pair{-1.0, 0.0}, std::pair{0.0, 0.0}}) {
            const auto [px, py] = pixel(x, y);
            bool ink = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) ink = ink || p.is_ink(px + dx, py + dy);
            EXPECT_TRUE(ink) << "no ink on the edge through (" << x << ", " << y << ")";
        }
        const auto [cx, cy] = pixel(-0.4, -0.4);
        EXPECT_FALSE(p.is_ink(cx, cy)) << "ink inside the triangle";
    }
}

}  // namespace
}  // namespace inkfin_test
