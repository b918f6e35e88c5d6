// --frame: sphere (the default) fits the bounding sphere, the same size from every view; box fits
// the bounding box as the camera sees it, so a wide model fills a wide picture. Measured on the
// ink of a box 4 x 1 x 1 seen from the front, against the extents computed here.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

const std::string& wide_box_file() {
    static const std::string path = [] {
        TestMesh box = make_cube();
        for (auto& v : box.vertices) v.position[0] *= 2.0f;  // [-2, 2] x [-0.5, 0.5] x [-0.5, 0.5]
        for (auto& v : box.vertices) {
            v.position[1] *= 0.5f;
            v.position[2] *= 0.5f;
        }
        const std::string file = scratch_dir() + "wide_box.emesh";
        write_emesh(file, box);
        return file;
    }();
    return path;
}

struct InkExtent {
    int left = 1 << 30, right = -1, top = 1 << 30, bottom = -1;
    int width() const { return right - left + 1; }
    int height() const { return bottom - top + 1; }
};

InkExtent ink_extent(const Picture& p) {
    InkExtent e;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x)
            if (p.at(x, y)[0] < 250 || p.at(x, y)[1] < 250) {  // anything not the white paper
                e.left = std::min(e.left, x);
                e.right = std::max(e.right, x);
                e.top = std::min(e.top, y);
                e.bottom = std::max(e.bottom, y);
            }
    return e;
}

// Ortho from the front: the box's screen extent is its x and y size. Sphere framing sizes the
// picture by the radius sqrt(2^2 + 0.5^2 + 0.5^2) = 2.121: the 4 units of width take
// 4 / (2 * 2.121 / 0.9 * 2.5) of 1000 px = 339 px. Box framing: the width binds (4 / 1 against
// 1000 / 400), so the box takes 0.9 of the width: 900 px.
TEST(Framing, BoxFillsTheWidthOfAWidePictureSphereDoesNot) {
    const std::vector<std::string> look = {"--size", "1000x400", "--ortho", "--passes", "fill,outline", "--line-width",
                                           "1", "--creases", "off"};
    std::vector<std::string> box_look = look;
    box_look.insert(box_look.end(), {"--frame", "box"});
    const InkExtent sphere = ink_extent(draw_in_process(wide_box_file(), look, "frame_sphere.png"));
    const InkExtent box = ink_extent(draw_in_process(wide_box_file(), box_look, "frame_box.png"));
    const double radius = std::sqrt(4.0 + 0.25 + 0.25);
    EXPECT_NEAR(sphere.width(), 4.0 / (2.0 * radius / 0.9 * 2.5) * 1000.0, 3.0);
    EXPECT_NEAR(box.width(), 900.0, 3.0);
    EXPECT_NEAR(box.height(), 900.0 / 4.0, 3.0);  // the same scale on both axes
    EXPECT_NEAR(0.5 * (box.left + box.right), 500.0, 2.0) << "centred";
}

// Perspective, from a corner: every corner of the box is inside fit of the frustum, and the box
// touches the fit line on the side that binds (within a few pixels).
TEST(Framing, BoxFramingInPerspectiveKeepsTheBoxWithinFit) {
    const Picture p = draw_in_process(wide_box_file(), {"--size", "800x400", "--view", "35,25", "--frame", "box",
                                                        "--passes", "fill", "--creases", "off"},
                                      "frame_box_persp.png");
    const InkExtent e = ink_extent(p);
    ASSERT_GT(e.width(), 0);
    const double margin_x = 0.05 * 800, margin_y = 0.05 * 400;  // (1 - 0.9) / 2 of each side
    EXPECT_GE(e.left, margin_x - 2);
    EXPECT_LE(e.right, 800 - margin_x + 2);
    EXPECT_GE(e.top, margin_y - 2);
    EXPECT_LE(e.bottom, 400 - margin_y + 2);
    // Binding: the picture's extent on one axis reaches the fit lines (the box's corners do;
    // its silhouette is the hull of the corners' projections).
    const bool fills_x = e.left <= margin_x + 3 || e.right >= 800 - margin_x - 3;
    const bool fills_y = e.top <= margin_y + 3 || e.bottom >= 400 - margin_y - 3;
    EXPECT_TRUE(fills_x || fills_y) << "the box does not reach the fit on either axis: " << e.left << ".." << e.right
                                    << " x " << e.top << ".." << e.bottom;
}

}  // namespace
}  // namespace inkfin_test
