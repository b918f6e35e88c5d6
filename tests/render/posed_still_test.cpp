// A posed frame is the pose as a still mesh: the skinned tube (scripts/make_skinned_tube.py,
// baked from its GLB) drawn at a time of its clip, against the CPU's pose of it at that time
// (anim::pose_mesh, what emesh export --time writes) written as a still file and drawn with the
// same camera. The fill (its shading is the normals') must agree pixel for pixel but for float
// rounding; the lines must lie where the still mesh's lie (their brush is parameterized about
// each file's own bounds, so the ink's texture may differ, not its place).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "anim/pose.h"
#include "emesh.h"
#include "framebuffer.h"
#include "in_process.h"
#include "inkfin/render.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

constexpr int kSize = 256;

Picture draw(inkfin::Model& model, const inkfin::CameraMatrices& camera, inkfin::InkSettings look) {
    inkfin::Renderer renderer(model);
    renderer.resize(kSize, kSize);
    inkfin::OffscreenFramebuffer target(kSize, kSize, 0);
    target.bind();
    renderer.draw(look, camera);
    target.resolve();
    return read_bound_picture(kSize, kSize);
}

TEST(PosedFrame, IsTheCpuPoseDrawnAsAStillMesh) {
    if (!file_exists(inkbake_path()) || !program_on_path("python3")) GTEST_SKIP() << "needs inkbake and python3";
    const std::string glb = scratch_dir() + "tube.glb", baked = scratch_dir() + "tube.emesh";
    RunResult made = run_program("python3", {std::string(INKFIN_TESTS_DIR) + "/../scripts/make_skinned_tube.py", glb,
                                             "--triangles", "6000"});
    ASSERT_EQ(made.exit_code, 0) << made.stderr_text;
    RunResult bake = run_program(inkbake_path(), {glb, "-o", baked, "-q"});
    ASSERT_EQ(bake.exit_code, 0) << bake.stderr_text;

    make_test_context_current();
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(baked));
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size(), view));
    ASSERT_TRUE(view.animated());
    ASSERT_TRUE(view.render_vertices.empty()) << "a smooth tube: one normal a vertex";
    const inkfin::anim::Rig rig = inkfin::anim::Rig::from(view);

    inkfin::Model animated = inkfin::Model::open(baked);
    const inkfin::CameraMatrices camera = inkfin::orbit_camera(animated.info(), 30.0f, 15.0f, kSize, kSize);
    for (double t : {0.3, 1.1}) {
        SCOPED_TRACE("time " + std::to_string(t));
        const inkfin::anim::PosedMesh posed = inkfin::anim::pose_mesh(view, inkfin::anim::evaluate(rig, 0, t));
        TestMesh still_mesh;
        still_mesh.vertices = posed.vertices;
        still_mesh.triangles.assign(view.triangles.begin(), view.triangles.end());
        const std::string still_path = scratch_dir() + "tube_posed_still.emesh";
        write_emesh(still_path, still_mesh);

        for (const bool lines : {false, true}) {
            inkfin::InkSettings look;
            look.passes.outline = lines;
            look.passes.shadow = look.passes.smooth_silhouette = lines;
            inkfin::Model model = inkfin::Model::open(baked);
            inkfin::InkSettings posed_look = look;
            posed_look.clip = 0;
            posed_look.time = t;
            const Picture frame = draw(model, camera, posed_look);
            inkfin::Model still = inkfin::Model::open(still_path);
            const Picture expected = draw(still, camera, look);
            const long ink = count_ink(expected);
            ASSERT_GT(ink, 200);
            if (!lines) {
                EXPECT_LE(count_differing(frame, expected, 2), kSize * kSize / 1000) << "the fill: the same shading";
            } else {
                EXPECT_LE(ink_without_partner(frame, expected, 1), ink / 100) << "of " << ink << " ink pixels";
                inkfin::Model again = inkfin::Model::open(baked);
                EXPECT_GT(ink_without_partner(draw(again, camera, look), expected, 1), ink / 10)
                    << "the rest pose is not this pose: the comparison can fail";
            }
        }
    }
}

}  // namespace
}  // namespace inkfin_test
