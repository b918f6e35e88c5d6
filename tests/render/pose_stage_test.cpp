// The GPU's pose stage against the CPU's: an animated file (the split, skinned, morphing cube the
// format tests build, kept as a fuzz seed) posed at several times of its clip by the renderer, its
// buffers read back and compared with inkfin::anim::pose_mesh() (the reference emesh export writes), and
// the fins' EVOs with EVOs built here from the CPU's posed welded vertices by SPEC.md's rule.
// Then every pass drawn at two times: the pictures differ, and each repeats run to run; and the
// rest pose (clip -1) draws what a still renderer of the file draws.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "anim/pose.h"
#include "emesh.h"
#include "framebuffer.h"
#include "in_process.h"
#include "inkfin/render.h"
#include "render_harness.h"
#include "render_internals.h"

namespace inkfin_test {
namespace {

std::string animated_cube_file() { return std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/animated_cube.emesh"; }

template <class T>
std::vector<T> read_buffer(GLuint buffer, size_t count) {
    std::vector<T> out(count);
    glGetNamedBufferSubData(buffer, 0, GLsizeiptr(count * sizeof(T)), out.data());
    return out;
}

float distance(const float a[3], const float b[3]) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

struct MappedView {
    emesh::MappedFile file;
    emesh::View view;
};

void open_view(const std::string& path, MappedView& out) {
    ASSERT_FALSE(out.file.map(path));
    ASSERT_FALSE(emesh::open(out.file.data(), out.file.size(), out.view));
}

TEST(PoseStage, TheGpuPoseIsTheCpuPoseAtEveryTime) {
    make_test_context_current();
    MappedView file;
    open_view(animated_cube_file(), file);
    const emesh::View& view = file.view;
    ASSERT_TRUE(view.animated());
    ASSERT_FALSE(view.clips.empty());
    ASSERT_FALSE(view.render_vertices.empty()) << "the split cube: render vertices posed through RMAP";
    const inkfin::anim::Rig rig = inkfin::anim::Rig::from(view);
    const float tolerance = 1e-5f * 2.0f * view.header->radius;

    inkfin::Model model = inkfin::Model::open(animated_cube_file());
    inkfin::Renderer renderer(model);
    renderer.resize(64, 64);
    inkfin::OffscreenFramebuffer target(64, 64, 0);
    target.bind();
    const inkfin::GpuMesh& mesh = inkfin::RenderInternals::drawer(renderer).mesh();
    ASSERT_TRUE(mesh.animated());
    const double duration = view.clips[0].duration;
    for (double t : {0.0, 0.3 * duration, 0.71 * duration, duration}) {
        SCOPED_TRACE("time " + std::to_string(t));
        inkfin::InkSettings look;
        look.clip = 0;
        look.time = t;
        look.fins = inkfin::FinMode::paper;  // the fins that need the EVOs built again (the others read EDGE)
        renderer.draw(look, inkfin::orbit_camera(renderer.info(), 30.0f, 20.0f, 64, 64));
        const inkfin::anim::PosedMesh cpu = inkfin::anim::pose_mesh(view, inkfin::anim::evaluate(rig, 0, t));
        const auto drawn = read_buffer<emesh::Vertex>(mesh.vertices.get(), view.render_vertices.size);
        const auto welded = read_buffer<emesh::Vertex>(mesh.welded_vertices.get(), view.vertices.size);
        ASSERT_EQ(cpu.render_vertices.size(), drawn.size());
        float worst = 0.0f, worst_normal = 0.0f;
        for (size_t i = 0; i < drawn.size(); ++i) {
            worst = std::max(worst, distance(drawn[i].position, cpu.render_vertices[i].position));
            worst_normal = std::max(worst_normal, distance(drawn[i].normal, cpu.render_vertices[i].normal));
        }
        for (size_t i = 0; i < welded.size(); ++i) {
            worst = std::max(worst, distance(welded[i].position, cpu.vertices[i].position));
            worst_normal = std::max(worst_normal, distance(welded[i].normal, cpu.vertices[i].normal));
        }
        EXPECT_LE(worst, tolerance);
        EXPECT_LE(worst_normal, 1e-5f);
        // The fins: each EVO from EDGE's indices and the posed welded vertices (v3 is v2 on an
        // edge that is always drawn), as SPEC.md's EVOS section says.
        const auto evos = read_buffer<emesh::Evo>(mesh.evos.get(), view.edges.size);
        float worst_evo = 0.0f;
        for (size_t e = 0; e < view.edges.size; ++e) {
            const emesh::Edge& edge = view.edges[e];
            const uint32_t v3 = (edge.flags & emesh::kEdgeAlwaysDraw) ? edge.v2 : edge.v3;
            const emesh::Evo& g = evos[e];
            worst_evo = std::max({worst_evo, distance(g.v0, cpu.vertices[edge.v0].position),
                                  distance(g.v1, cpu.vertices[edge.v1].position),
                                  distance(g.v2, cpu.vertices[edge.v2].position), distance(g.v3, cpu.vertices[v3].position),
                                  distance(g.n0, cpu.vertices[edge.v0].normal) * view.header->radius,
                                  distance(g.n1, cpu.vertices[edge.v1].normal) * view.header->radius});
        }
        EXPECT_LE(worst_evo, tolerance);
    }
    // Back to the rest pose: the file's own vertices, bit for bit.
    renderer.draw(inkfin::InkSettings{}, inkfin::orbit_camera(renderer.info(), 30.0f, 20.0f, 64, 64));
    const auto rest = read_buffer<emesh::Vertex>(mesh.vertices.get(), view.render_vertices.size);
    for (size_t i = 0; i < rest.size(); ++i)
        for (int k = 0; k < 3; ++k) ASSERT_EQ(rest[i].position[k], view.render_vertices[i].position[k]) << i;
}

Picture draw_at(const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> look = {"--size", "160x160", "--view", "30,20",
                                     "--passes", "fill,outline,shadow,smooth-silhouette"};
    look.insert(look.end(), extra.begin(), extra.end());
    return draw_in_process(animated_cube_file(), look, name);
}

TEST(PoseStage, EveryPassMovesWithTheClipAndRepeats) {
    for (const char* fins : {"paper", "pulled", "geometry"}) {
        SCOPED_TRACE(fins);
        const Picture a = draw_at({"--strokes", "segments", "--fins", fins, "--time", "0.1"}, "pose_a.png");
        const Picture b = draw_at({"--strokes", "segments", "--fins", fins, "--time", "0.6"}, "pose_b.png");
        const Picture a_again = draw_at({"--strokes", "segments", "--fins", fins, "--time", "0.1"}, "pose_a_again.png");
        EXPECT_GT(count_differing(a, b, 0), 200) << "two times of the clip, two pictures";
        EXPECT_EQ(count_differing(a, a_again, 0), 0) << "the same time, the same picture";
    }
    // Paper fins (EVOs built again for the pose) and pulled and geometry fins (the posed vertices
    // read through EDGE) draw the same posed outline.
    const Picture paper = draw_at({"--strokes", "segments", "--fins", "paper", "--time", "0.6"}, "pose_paper.png");
    EXPECT_EQ(count_differing(paper, draw_at({"--strokes", "segments", "--fins", "geometry", "--time", "0.6"}, "pose_geometry.png"), 0), 0);
    EXPECT_EQ(count_differing(paper, draw_at({"--strokes", "segments", "--fins", "pulled", "--time", "0.6"}, "pose_pulled.png"), 0), 0);
    // The chained outline of the same pose: drawn again alike.
    const Picture chained = draw_at({"--time", "0.6"}, "pose_chained.png");
    EXPECT_EQ(count_differing(chained, draw_at({"--time", "0.6"}, "pose_chained_again.png"), 0), 0);
    EXPECT_GT(count_ink(chained), 200);
}

TEST(PoseStage, AClipOnAStillFileOrOutOfRangeIsRefusedByName) {
    make_test_context_current();
    inkfin::Model still = inkfin::Model::open(sphere_file());
    inkfin::Renderer renderer(still);
    inkfin::OffscreenFramebuffer target(32, 32, 0);
    target.bind();
    inkfin::InkSettings look;
    look.clip = 0;
    try {
        renderer.draw(look, inkfin::orbit_camera(renderer.info(), 0.0f, 0.0f, 32, 32));
        ADD_FAILURE() << "a clip was drawn on a still file";
    } catch (const inkfin::Failure& f) {
        EXPECT_EQ(f.code(), inkfin::kExitUsage);
        EXPECT_NE(std::string(f.what()).find("InkSettings::clip 0 is not a clip of this model"), std::string::npos) << f.what();
    }
    look.clip = -1;
    look.time = std::nan("");
    EXPECT_THROW(renderer.draw(look, inkfin::orbit_camera(renderer.info(), 0.0f, 0.0f, 32, 32)), inkfin::Failure);
}

}  // namespace
}  // namespace inkfin_test
