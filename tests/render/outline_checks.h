// Checks of an outline picture against the analytic outline of the test meshes, shared by the
// outline and fin-mode tests.
#pragma once

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "render_harness.h"
#include "view_math.h"

namespace inkfin_test {

// Ink on the circle of radius R all the way round (720 rays), and nowhere else.
inline void expect_circle_outline(const Picture& p, double R, double line_width = 3.0) {
    ASSERT_EQ(p.width, 256);
    const double c = 128.0, hw = line_width / 2;
    int rays_without_ink = 0;
    for (int ray = 0; ray < 720; ++ray) {
        const double angle = 2.0 * 3.14159265358979323846 * ray / 720;
        bool ink = false;
        for (double r = R - hw; r <= R + hw && !ink; r += 0.25)
            ink = p.is_ink(int(std::floor(c + r * std::cos(angle))), int(std::floor(c - r * std::sin(angle))));
        rays_without_ink += !ink;
    }
    EXPECT_EQ(rays_without_ink, 0) << "directions where the outline has a gap";
    long stray = 0, inside = 0;
    for (int y = 0; y < p.height; ++y) {
        for (int x = 0; x < p.width; ++x) {
            if (!p.is_ink(x, y)) continue;
            const double r = std::hypot(x + 0.5 - c, y + 0.5 - c);
            stray += std::abs(r - R) > hw + 1.5;
            inside += r < R - hw - 1.5;
        }
    }
    EXPECT_EQ(inside, 0) << "ink inside the silhouette";
    EXPECT_EQ(stray, 0) << "ink off the predicted circle";
}

inline const Vec3 kHexagon[6] = {{1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}, {-1, -1, 1}, {1, -1, 1}};

// Seen along (1, 1, 1), the cube's silhouette is the hexagon of the six edges that join the
// corners other than (1, 1, 1) and (-1, -1, -1).
// Ink along the middle of the spoke from the cube's center to `end` (corner-on view: the spokes
// to the near corner's neighbours are its three visible edges), away from the hexagon and the
// center: 24 samples.
inline int spoke_ink(const Picture& p, const ViewProjector& project, Vec3 end) {
    const Pixel center = project({0, 0, 0});
    const Pixel e = project(end);
    int found = 0;
    for (int s = 8; s < 32; ++s) {
        const double t = s / 40.0;
        found += p.is_ink(int(center.x + t * (e.x - center.x)), int(center.y + t * (e.y - center.y)));
    }
    return found;
}

// The cube [-1, 1]^3 seen corner-on from (1, 1, 1): the ends of the three edges at the near
// corner, and of the three at the far corner.
inline const Vec3 kNearEnds[3] = {{-1, 1, 1}, {1, -1, 1}, {1, 1, -1}};
inline const Vec3 kFarEnds[3] = {{1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};

inline void expect_cube_silhouette(const Picture& p, const ViewProjector& project, double line_width = 3.0) {
    ASSERT_EQ(p.width, 256);
    Pixel corners[6];
    for (int i = 0; i < 6; ++i) corners[i] = project(kHexagon[i]);
    const double hw = line_width / 2;
    long stray = 0, ink = 0;
    for (int y = 0; y < p.height; ++y) {
        for (int x = 0; x < p.width; ++x) {
            if (!p.is_ink(x, y)) continue;
            ++ink;
            double nearest = 1e9;
            for (int i = 0; i < 6; ++i)
                nearest = std::min(nearest, distance_to_segment({x + 0.5, y + 0.5}, corners[i], corners[(i + 1) % 6]));
            stray += nearest > hw + 1.5;
        }
    }
    EXPECT_GT(ink, 0);
    EXPECT_EQ(stray, 0) << "ink that is not on one of the six silhouette edges";
    for (int i = 0; i < 6; ++i) {
        int missing = 0;
        for (int s = 1; s < 40; ++s) {
            const double t = s / 40.0;
            const Pixel q{corners[i].x + t * (corners[(i + 1) % 6].x - corners[i].x),
                          corners[i].y + t * (corners[(i + 1) % 6].y - corners[i].y)};
            bool found = false;
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dx = -1; dx <= 1 && !found; ++dx) found = p.is_ink(int(q.x) + dx, int(q.y) + dy);
            missing += !found;
        }
        EXPECT_EQ(missing, 0) << "gaps along silhouette edge " << i;
    }
}

}  // namespace inkfin_test
