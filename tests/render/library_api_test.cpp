// The render library as a program embedding it uses it (inkfin/render.h): its own framebuffers,
// a viewport inside the target, a model drawn into a scene already there, and the mistakes it
// must refuse with a Failure instead of drawing something wrong.
#include <cstdint>
#include <string>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "framebuffer.h"
#include "in_process.h"
#include "emesh.h"
#include "inkfin/render.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

bool is_color(const Picture& p, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
    const uint8_t* c = p.at(x, y);
    return c[0] == r && c[1] == g && c[2] == b;
}

// A cube of half side 1.5 about the origin: the unit sphere lies strictly inside it.
const std::string& big_cube_file() {
    static const std::string path = [] {
        TestMesh cube = make_cube();
        for (auto& v : cube.vertices)
            for (float& c : v.position) c *= 1.5f;
        const std::string file = scratch_dir() + "big_cube.emesh";
        write_emesh(file, cube);
        return file;
    }();
    return path;
}

TEST(RenderLibrary, DrawsIntoItsViewportAndLeavesTheRestOfTheTarget) {
    make_test_context_current();
    inkfin::Model model = inkfin::Model::open(sphere_file());
    inkfin::Renderer renderer(model);
    inkfin::OffscreenFramebuffer target(128, 64, 0);
    target.bind();
    glClearColor(1, 0, 0, 1);  // red: what the renderer must not touch
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer.set_viewport(64, 0, 64, 64);
    renderer.draw(inkfin::InkSettings{}, inkfin::orbit_camera(renderer.info(), 0, 0, 64, 64));
    target.resolve();
    const Picture p = read_bound_picture(128, 64);
    long red_left = 0, red_right = 0, ink_right = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 128; ++x) {
            const bool red = is_color(p, x, y, 255, 0, 0);
            (x < 64 ? red_left : red_right) += red;
            ink_right += x >= 64 && p.is_ink(x, y);
        }
    EXPECT_EQ(red_left, 64 * 64) << "the renderer drew outside its viewport";
    EXPECT_EQ(red_right, 0) << "its viewport was not cleared to the background";
    EXPECT_GT(ink_right, 100) << "no sphere in the viewport";
    EXPECT_TRUE(is_color(p, 66, 2, 255, 255, 255)) << "the background is white";
}

// Clear::nothing draws into the scene that is there, depth-tested against it: the unit sphere
// drawn after a cube that encloses it is hidden entirely, so the picture is the cube's alone.
TEST(RenderLibrary, ClearNothingDrawsIntoTheSceneAlreadyThere) {
    make_test_context_current();
    inkfin::Model cube_model = inkfin::Model::open(big_cube_file());
    inkfin::Model sphere_model = inkfin::Model::open(sphere_file());
    inkfin::Renderer cube(cube_model), sphere(sphere_model);
    const inkfin::CameraMatrices camera = inkfin::orbit_camera(cube.info(), 30, 20, 96, 96);
    cube.resize(96, 96);
    sphere.resize(96, 96);
    inkfin::OffscreenFramebuffer target(96, 96, 0);
    target.bind();
    const inkfin::InkSettings look;
    cube.draw(look, camera);
    target.resolve();
    const Picture cube_alone = read_bound_picture(96, 96);
    target.bind();
    cube.draw(look, camera);
    sphere.draw(look, camera, inkfin::Renderer::Clear::nothing);
    target.resolve();
    const Picture both = read_bound_picture(96, 96);
    EXPECT_EQ(count_differing(cube_alone, both, 0), 0) << "the hidden sphere shows through the cube";
    // And drawn alone (Clear::target) the sphere is there: the check above can fail.
    target.bind();
    sphere.draw(look, camera);
    target.resolve();
    EXPECT_GT(count_differing(cube_alone, read_bound_picture(96, 96), 0), 500);
}

TEST(RenderLibrary, ATargetWithoutDepthIsRefused) {
    make_test_context_current();
    inkfin::Model model = inkfin::Model::open(sphere_file());
    inkfin::Renderer renderer(model);
    GLuint color = 0, framebuffer = 0;
    glCreateRenderbuffers(1, &color);
    glNamedRenderbufferStorage(color, GL_RGBA8, 32, 32);
    glCreateFramebuffers(1, &framebuffer);
    glNamedFramebufferRenderbuffer(framebuffer, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    try {
        renderer.draw(inkfin::InkSettings{}, inkfin::orbit_camera(renderer.info(), 0, 0, 32, 32));
        ADD_FAILURE() << "drew into a target without depth";
    } catch (const inkfin::Failure& failure) {
        EXPECT_EQ(failure.code(), inkfin::kExitUsage);
        EXPECT_NE(std::string(failure.what()).find("no depth buffer"), std::string::npos) << failure.what();
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &color);
}

TEST(RenderLibrary, SettingsThatCannotDrawAreRefusedByName) {
    make_test_context_current();
    inkfin::Model model = inkfin::Model::open(sphere_file());
    inkfin::Renderer renderer(model);
    inkfin::OffscreenFramebuffer target(32, 32, 0);
    target.bind();
    const inkfin::CameraMatrices camera = inkfin::orbit_camera(renderer.info(), 0, 0, 32, 32);
    auto refusal = [&](const inkfin::InkSettings& look) -> std::string {
        try {
            renderer.draw(look, camera);
        } catch (const inkfin::Failure& failure) {
            EXPECT_EQ(failure.code(), inkfin::kExitUsage);
            return failure.what();
        }
        return "";
    };
    inkfin::InkSettings zero_light;
    zero_light.light = glm::vec3(0.0f);
    EXPECT_EQ(refusal(zero_light).rfind("InkSettings::light ", 0), 0u) << refusal(zero_light);
    inkfin::InkSettings negative_width;
    negative_width.line_width_px = -3.0f;
    EXPECT_EQ(refusal(negative_width).rfind("InkSettings::line_width_px must be above 0", 0), 0u);
    inkfin::InkSettings nan_alpha;
    nan_alpha.alpha = std::nanf("");
    EXPECT_EQ(refusal(nan_alpha), "InkSettings::alpha is not a finite number");
    for (float bad : {-0.5f, 1.5f, std::nanf("")}) {
        inkfin::InkSettings simplify;
        simplify.simplify = bad;
        EXPECT_EQ(refusal(simplify).rfind("InkSettings::simplify must be from 0 to 1", 0), 0u) << refusal(simplify);
    }
    EXPECT_EQ(refusal(inkfin::InkSettings{}), "") << "the defaults draw";
}

TEST(RenderLibrary, MovedFromObjectsAndASecondUploadAreRefused) {
    make_test_context_current();
    inkfin::Model model = inkfin::Model::open(sphere_file());
    inkfin::Renderer first(model);
    auto code_of = [](auto&& call) {
        try {
            call();
        } catch (const inkfin::Failure& failure) {
            return int(failure.code());
        }
        return 0;
    };
    EXPECT_EQ(code_of([&] { inkfin::Renderer again(model); }), inkfin::kExitUsage) << "one Model, two uploads";
    inkfin::Renderer moved = std::move(first);
    EXPECT_EQ(code_of([&] { first.resize(8, 8); }), inkfin::kExitUsage);
    EXPECT_EQ(code_of([&] { moved.resize(8, 8); }), 0);
    inkfin::Model taken = std::move(model);
    EXPECT_EQ(code_of([&] { inkfin::Renderer from_moved(model); }), inkfin::kExitUsage);
    EXPECT_EQ(taken.path(), sphere_file());
}

// verify(): a damaged file is found before any GL (a hash, not the structure, is wrong: a low
// bit of one position flipped), and a sound one passes and still draws.
TEST(RenderLibrary, VerifyFindsADamagedFileWithoutGl) {
    std::string bytes = inkfin_test::read_file(sphere_file());
    ASSERT_EQ(reinterpret_cast<uintptr_t>(bytes.data()) % 8, 0u) << "emesh::open wants 8-byte aligned bytes";
    emesh::View view;
    ASSERT_FALSE(emesh::open(bytes.data(), bytes.size(), view));
    const size_t offset = size_t(reinterpret_cast<const char*>(view.vertices.data) - bytes.data());
    bytes[offset] ^= 1;  // the lowest mantissa bit of the first x: still a finite float
    const std::string damaged = scratch_dir() + "damaged_sphere.emesh";
    inkfin_test::write_file(damaged, bytes);
    inkfin::Model bad = inkfin::Model::open(damaged);  // the structure is fine
    try {
        bad.verify();
        ADD_FAILURE() << "a flipped payload bit passed verify()";
    } catch (const inkfin::HashMismatch& mismatch) {
        EXPECT_EQ(mismatch.code(), inkfin::kExitInvalidFile);
        EXPECT_EQ(mismatch.subject(), damaged);
        EXPECT_NE(std::string(mismatch.what()).find("VERT"), std::string::npos) << mismatch.what();
    }
    inkfin::Model unchecked = inkfin::Model::open(damaged, /*check_hashes=*/false);
    EXPECT_NO_THROW(unchecked.verify()) << "without the check there is nothing to wait for";

    inkfin::Model good = inkfin::Model::open(sphere_file());
    EXPECT_NO_THROW(good.verify());
    make_test_context_current();
    inkfin::Renderer renderer(good);
    EXPECT_EQ(renderer.info().triangles, good.info().triangles);
}

}  // namespace
}  // namespace inkfin_test
