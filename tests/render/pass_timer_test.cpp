// The window panel's figures from the frame drawer: each pass drawn has a GPU time, in drawing
// order, and only those; the stroke segment count is the number of segments the passes drew
// (as --dump-segments reads them back).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framebuffer.h"
#include "in_process.h"
#include "inkfin/render.h"
#include "render_harness.h"
#include "render_internals.h"

namespace inkfin_test {
namespace {

TEST(PassTimer, EveryPassDrawnIsTimedInOrderAndTheStrokeCountIsTheSegmentsDrawn) {
    make_test_context_current();
    inkfin::Model model = inkfin::Model::open(sphere_file());
    inkfin::Renderer renderer(model);
    renderer.resize(128, 128);
    inkfin::OffscreenFramebuffer target(128, 128, 0);
    target.bind();
    inkfin::FrameDrawer& drawer = inkfin::RenderInternals::drawer(renderer);
    inkfin::InkSettings look;
    look.passes.shadow = look.passes.smooth_silhouette = true;
    const inkfin::CameraMatrices camera = inkfin::orbit_camera(renderer.info(), 30.0f, 20.0f, 128, 128);

    renderer.draw(look, camera);
    drawer.timer().finish_frame();
    EXPECT_TRUE(drawer.timer().last_frame().empty()) << "off unless asked for";

    drawer.timer().enable(true);
    renderer.draw(look, camera);
    drawer.timer().finish_frame();
    std::vector<std::string> names;
    for (const inkfin::PassTime& t : drawer.timer().last_frame()) {
        names.push_back(t.pass);
        EXPECT_TRUE(std::isfinite(t.ms) && t.ms >= 0.0) << t.pass << ": " << t.ms;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"fill", "outline", "shadow", "smooth-silhouette"}));
    const size_t segments = drawer.shadow_segments().size() + drawer.silhouette_segments().size();
    EXPECT_GT(segments, 100u);
    EXPECT_EQ(drawer.stroke_segment_count(), segments);

    look.passes = {};
    look.passes.outline = false;  // the fill alone
    renderer.draw(look, camera);
    drawer.timer().finish_frame();
    ASSERT_EQ(drawer.timer().last_frame().size(), 1u);
    EXPECT_EQ(drawer.timer().last_frame()[0].pass, "fill");
    EXPECT_EQ(drawer.stroke_segment_count(), 0u) << "no surface pass drawn: no strokes";
}

}  // namespace
}  // namespace inkfin_test
