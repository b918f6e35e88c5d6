// The contract's analytic picture: the unit sphere under --ortho --view 0,0 --light 1,0,0
// --alpha A is a disk of radius 0.9 * H / 2 pixels, black where x < A and of gray
// ((x / 2)^2 + 0.75) elsewhere (x in disk radii, to the right).
#include <cmath>

#include <gtest/gtest.h>

#include "in_process.h"
#include "render_harness.h"

namespace inkfin_test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct DiskRender {
    Picture picture;
    double radius_px = 0;
};

// A red paper, so the disk's brightest gray (255 at x = 1) still differs from it.
DiskRender render_disk(int width, int height, const std::string& alpha, const std::string& name) {
    DiskRender disk;
    disk.picture = draw_in_process(sphere_file(), {"--size", std::to_string(width) + "x" + std::to_string(height),
                                                   "--ortho", "--view", "0,0", "--light", "1,0,0", "--alpha", alpha,
                                                   "--passes", "fill", "--background", "ff0000"},
                                   name);
    disk.radius_px = 0.9 * std::min(width, height) / 2.0;
    return disk;
}

bool inside(const Picture& p, int x, int y) {
    const uint8_t* c = p.at(x, y);
    return !(c[0] == 255 && c[1] == 0 && c[2] == 0);
}

// The disk's edge along 720 rays from the image center: the farthest covered sample.
void expect_disk_radius(const DiskRender& disk, double tolerance_px) {
    const Picture& p = disk.picture;
    const double cx = p.width / 2.0, cy = p.height / 2.0;
    double worst = 0;
    for (int ray = 0; ray < 720; ++ray) {
        const double angle = 2.0 * kPi * ray / 720;
        double edge = 0;
        for (double r = 0; r < disk.radius_px + 8; r += 0.125) {
            const int x = int(std::floor(cx + r * std::cos(angle)));
            const int y = int(std::floor(cy - r * std::sin(angle)));
            if (x < 0 || y < 0 || x >= p.width || y >= p.height) break;
            if (inside(p, x, y)) edge = r;
        }
        worst = std::max(worst, std::abs(edge - disk.radius_px));
    }
    EXPECT_LE(worst, tolerance_px) << "the disk's edge strays from radius " << disk.radius_px;

    long covered = 0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) covered += inside(p, x, y);
    EXPECT_NEAR(std::sqrt(covered / kPi), disk.radius_px, 1.0) << "radius from the disk's area";
}

TEST(SphereFill, DiskRadiusBlackBelowAlphaAndGrayFollowsFormula) {
    const DiskRender disk = render_disk(256, 256, "0.5", "sphere_fill.png");
    const Picture& p = disk.picture;
    ASSERT_EQ(p.width, 256);
    ASSERT_EQ(p.height, 256);
    expect_disk_radius(disk, 1.5);

    const double R = disk.radius_px;
    const double band = 1.5 / R;  // the threshold may fall in either of the pixels it crosses
    long black_wrong = 0, lit_wrong = 0, gray_checked = 0, outside_wrong = 0;
    int worst_gray = 0;
    for (int py = 0; py < p.height; ++py) {
        for (int px = 0; px < p.width; ++px) {
            const double x = (px + 0.5 - p.width / 2.0) / R;
            const double y = (p.height / 2.0 - (py + 0.5)) / R;
            const double r = std::sqrt(x * x + y * y);
            const uint8_t* c = p.at(px, py);
            if (r > 1.0 + 1.5 / R) {
                outside_wrong += inside(p, px, py);
                continue;
            }
            if (r > 1.0 - 1.5 / R) continue;  // the rim pixel itself
            if (x < 0.5 - band) {
                black_wrong += !(c[0] == 0 && c[1] == 0 && c[2] == 0);
            } else if (x > 0.5 + band) {
                const bool gray = c[0] == c[1] && c[1] == c[2] && c[0] >= 190;
                lit_wrong += !gray;
                if (gray && r < 1.0 - 2.0 / R) {
                    const double expected = 255.0 * ((x / 2) * (x / 2) + 0.75);
                    worst_gray = std::max(worst_gray, int(std::lround(std::abs(c[0] - expected))));
                    ++gray_checked;
                }
            }
        }
    }
    EXPECT_EQ(outside_wrong, 0) << "pixels covered outside the disk";
    EXPECT_EQ(black_wrong, 0) << "pixels left of x = alpha that are not black";
    EXPECT_EQ(lit_wrong, 0) << "pixels right of x = alpha that are not the light gray";
    EXPECT_GT(gray_checked, 5000);
    EXPECT_LE(worst_gray, 3) << "gray levels off the formula ((x/2)^2 + 0.75) * 255";
}

// The radius is set by the shorter side; a wide image keeps the disk round and centered.
TEST(SphereFill, ShorterSideSetsTheRadius) {
    // Alpha -1: no black anywhere (n.l is never below -1; -2 is refused as a usage error now).
    const DiskRender disk = render_disk(320, 200, "-1", "sphere_wide.png");
    ASSERT_EQ(disk.picture.width, 320);
    EXPECT_DOUBLE_EQ(disk.radius_px, 90.0);
    expect_disk_radius(disk, 1.5);
}

}  // namespace
}  // namespace inkfin_test
