// picture_shapes.h against synthetic pictures whose answers are known by construction: discs,
// rectangles and lines drawn here pixel by pixel, so every area, count and length is counted or
// stated from the drawing itself.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "picture_shapes.h"

namespace inkfin_test {
namespace {

const Rgb kRed{255, 0, 0};
const Rgb kWhite{235, 235, 235};  // the fill's lit grey-white
const Rgb kBlack{0, 0, 0};

Picture blank(int width, int height, Rgb colour) {
    Picture picture;
    picture.width = width;
    picture.height = height;
    picture.rgba.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < picture.rgba.size(); i += 4) {
        picture.rgba[i] = colour.r;
        picture.rgba[i + 1] = colour.g;
        picture.rgba[i + 2] = colour.b;
        picture.rgba[i + 3] = 255;
    }
    return picture;
}

void put(Picture& picture, int x, int y, Rgb colour) {
    uint8_t* p = &picture.rgba[(size_t(y) * picture.width + x) * 4];
    p[0] = colour.r;
    p[1] = colour.g;
    p[2] = colour.b;
}

// Returns the number of pixels drawn, for the tests' expected areas.
long rectangle(Picture& picture, int x0, int y0, int w, int h, Rgb colour) {
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) put(picture, x, y, colour);
    return long(w) * h;
}
// The pixels whose centres lie within `outer` of (cx, cy) and beyond `inner`: a disc, or a ring.
long ring(Picture& picture, int cx, int cy, double inner, double outer, Rgb colour) {
    long drawn = 0;
    const int reach = int(std::ceil(outer));
    for (int y = cy - reach; y <= cy + reach; ++y)
        for (int x = cx - reach; x <= cx + reach; ++x) {
            const double d = std::hypot(x - cx, y - cy);
            if (d <= outer && d > inner) {
                put(picture, x, y, colour);
                ++drawn;
            }
        }
    return drawn;
}
long disc(Picture& picture, int cx, int cy, double radius, Rgb colour) {
    return ring(picture, cx, cy, -1, radius, colour);
}
// `n` pixels from (x, y) in steps of (dx, dy).
void run(Picture& picture, int x, int y, int dx, int dy, int n, Rgb colour) {
    for (int i = 0; i < n; ++i) put(picture, x + i * dx, y + i * dy, colour);
}

// The one component of `picture`'s black pixels (the test draws exactly one).
std::vector<int> only_piece(const Picture& picture) {
    const auto pieces = components(black_pixels(picture));
    EXPECT_EQ(pieces.size(), 1u);
    return pieces.empty() ? std::vector<int>() : pieces.front();
}

// The true geodesic diameter by brute force: a search from every pixel, the largest distance.
// The test pictures keep their drawings off the picture's edges, so no step leaves the picture.
int brute_force_diameter(const std::vector<int>& pixels, int width, int height) {
    std::vector<uint8_t> member(size_t(width) * height, 0);
    for (int p : pixels) member[size_t(p)] = 1;
    int best = 0;
    for (int start : pixels) {
        std::vector<int> distance(member.size(), -1);
        std::vector<int> queue = {start};
        distance[size_t(start)] = 0;
        for (size_t i = 0; i < queue.size(); ++i) {
            const int p = queue[i];
            best = std::max(best, distance[size_t(p)]);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int q = p + dy * width + dx;
                    if (!member[size_t(q)] || distance[size_t(q)] >= 0) continue;
                    distance[size_t(q)] = distance[size_t(p)] + 1;
                    queue.push_back(q);
                }
        }
    }
    return best;
}

TEST(PictureShapes, ParsesInkviewsBackgroundColour) {
    Rgb colour;
    ASSERT_TRUE(parse_rgb_hex("ff0000", colour));
    EXPECT_EQ(colour.r, 255);
    EXPECT_EQ(colour.g, 0);
    EXPECT_EQ(colour.b, 0);
    ASSERT_TRUE(parse_rgb_hex("1A2b3C", colour));
    EXPECT_EQ(colour.r, 0x1a);
    EXPECT_EQ(colour.g, 0x2b);
    EXPECT_EQ(colour.b, 0x3c);
    EXPECT_FALSE(parse_rgb_hex("ff000", colour));
    EXPECT_FALSE(parse_rgb_hex("#ff0000", colour));
    EXPECT_FALSE(parse_rgb_hex("gg0000", colour));
}

TEST(PictureShapes, TheMaskIsWhatDiffersFromTheBackground) {
    Picture picture = blank(100, 80, kRed);
    const long white = rectangle(picture, 10, 10, 40, 30, kWhite);
    disc(picture, 30, 25, 8, kBlack);  // inside the white: adds nothing to the mask
    put(picture, 80, 70, {250, 5, 3});  // within the tolerance of the background: not the model
    put(picture, 81, 70, {255, 0, 40});  // beyond it: one more model pixel
    const Mask mask = model_mask(picture, kRed);
    EXPECT_EQ(mask.count(), white + 1);
    EXPECT_TRUE(mask.at(10, 10));
    EXPECT_FALSE(mask.at(9, 10));
    EXPECT_FALSE(mask.at(80, 70));
    EXPECT_TRUE(mask.at(81, 70));
}

TEST(PictureShapes, BlackIsEveryChannelUnder64) {
    Picture picture = blank(10, 10, kWhite);
    put(picture, 1, 1, {63, 63, 63});
    put(picture, 2, 1, {64, 0, 0});
    put(picture, 3, 1, {0, 0, 64});
    const Mask black = black_pixels(picture);
    EXPECT_EQ(black.count(), 1);
    EXPECT_TRUE(black.at(1, 1));
}

TEST(PictureShapes, PixelsTouchingAtACornerAreOneComponent) {
    Picture picture = blank(40, 40, kWhite);
    put(picture, 5, 5, kBlack);
    put(picture, 6, 6, kBlack);  // diagonal neighbour of (5, 5)
    put(picture, 8, 8, kBlack);  // a gap of one pixel: apart
    put(picture, 10, 5, kBlack);
    put(picture, 9, 6, kBlack);  // the other diagonal
    // A checkerboard: no two black pixels share a side, all share corners.
    long checker = 0;
    for (int y = 20; y < 30; ++y)
        for (int x = 20; x < 30; ++x)
            if ((x + y) % 2 == 0) {
                put(picture, x, y, kBlack);
                ++checker;
            }
    const auto found = components(black_pixels(picture));
    ASSERT_EQ(found.size(), 4u);
    // In the order of their first pixel, row by row.
    EXPECT_EQ(found[0].size(), 2u);  // (5, 5) and (6, 6)
    EXPECT_EQ(found[1].size(), 2u);  // (10, 5) and (9, 6)
    EXPECT_EQ(found[2].size(), 1u);  // (8, 8)
    EXPECT_EQ(long(found[3].size()), checker);
}

TEST(PictureShapes, SmallIslandsAreUnderOneTwoThousandthOfTheModel) {
    // A 200 x 200 model: 40000 pixels, so an island is small under 20 pixels.
    EXPECT_TRUE(is_small_island(19, 40000));
    EXPECT_FALSE(is_small_island(20, 40000));
    EXPECT_FALSE(is_large_shape(400, 40000));
    EXPECT_TRUE(is_large_shape(401, 40000));

    Picture picture = blank(260, 260, kRed);
    ASSERT_EQ(rectangle(picture, 30, 30, 200, 200, kWhite), 40000);
    const long big = disc(picture, 100, 100, 40, kBlack);
    ASSERT_GT(big * 100, 40000);
    ASSERT_EQ(disc(picture, 180, 60, 1, kBlack), 5);  // the centre and its four side neighbours
    disc(picture, 180, 80, 1, kBlack);
    disc(picture, 180, 100, 1, kBlack);
    ASSERT_EQ(rectangle(picture, 170, 150, 4, 5, kBlack), 20);  // exactly at the threshold: not small
    ASSERT_EQ(rectangle(picture, 170, 170, 19, 1, kBlack), 19);  // one under it: small
    const long medium = rectangle(picture, 40, 200, 20, 20, kBlack);  // 400: neither small nor large
    ASSERT_EQ(medium, 400);

    const IslandCount islands = count_black_islands(picture, kRed);
    EXPECT_EQ(islands.all, 7);
    EXPECT_EQ(islands.small, 4);

    // Only the big disc is over 1%: the large shapes are its pixels.
    const Mask large = large_black_shapes(picture, kRed);
    EXPECT_EQ(large.count(), big);
    EXPECT_TRUE(large.at(100, 100));
    EXPECT_FALSE(large.at(180, 60));
    EXPECT_FALSE(large.at(45, 205));
    // The specks do not change the large shapes: the same disc alone matches them exactly.
    Picture clean = blank(260, 260, kRed);
    rectangle(clean, 30, 30, 200, 200, kWhite);
    disc(clean, 100, 100, 40, kBlack);
    EXPECT_DOUBLE_EQ(intersection_over_union(large, large_black_shapes(clean, kRed)), 1.0);
}

TEST(PictureShapes, BlackOutsideTheModelIsNoIsland) {
    // With a black background every black pixel is background: nothing is an island.
    Picture picture = blank(50, 50, kBlack);
    rectangle(picture, 10, 10, 20, 20, kWhite);
    EXPECT_EQ(count_black_islands(picture, kBlack).all, 0);
}

TEST(PictureShapes, IntersectionOverUnion) {
    Mask a(30, 20), b(30, 20);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) {
            a.on[size_t(y) * 30 + x] = 1;
            b.on[size_t(y) * 30 + x + 5] = 1;
        }
    // 50 pixels in both, 150 in either.
    EXPECT_DOUBLE_EQ(intersection_over_union(a, b), 50.0 / 150.0);
    EXPECT_DOUBLE_EQ(intersection_over_union(a, a), 1.0);
    EXPECT_DOUBLE_EQ(intersection_over_union(Mask(30, 20), Mask(30, 20)), 1.0);
    EXPECT_DOUBLE_EQ(intersection_over_union(a, Mask(30, 20)), 0.0);
    EXPECT_EQ(intersection_over_union(a, Mask(20, 30)), -1);
}

TEST(PictureShapes, StraightRunsAreTheirPixelCountLessOne) {
    for (const auto& [dx, dy] : std::vector<std::pair<int, int>>{{1, 0}, {0, 1}, {1, 1}, {1, -1}}) {
        SCOPED_TRACE(std::to_string(dx) + "," + std::to_string(dy));
        Picture picture = blank(100, 100, kWhite);
        run(picture, 20, 60, dx, dy, 37, kBlack);
        EXPECT_EQ(geodesic_diameter(only_piece(picture), 100, 100), 36);
    }
    Picture dot = blank(10, 10, kWhite);
    put(dot, 4, 4, kBlack);
    EXPECT_EQ(geodesic_diameter(only_piece(dot), 10, 10), 0);
}

TEST(PictureShapes, ABentLineIsMeasuredAlongIt) {
    // An L: 40 pixels across, then 25 down from its end; the far ends are 39 + 24 steps apart
    // along it, but the corner may be cut by one diagonal step: 39 + 24 - 1.
    Picture picture = blank(100, 100, kWhite);
    run(picture, 10, 10, 1, 0, 40, kBlack);
    run(picture, 49, 11, 0, 1, 24, kBlack);
    const std::vector<int> piece = only_piece(picture);
    EXPECT_EQ(geodesic_diameter(piece, 100, 100), 39 + 24 - 1);
    EXPECT_EQ(geodesic_diameter(piece, 100, 100), brute_force_diameter(piece, 100, 100));
    // A U (three sides of a square, 30 pixels each): the way round, not the gap across.
    Picture u = blank(100, 100, kWhite);
    run(u, 10, 10, 0, 1, 30, kBlack);
    run(u, 11, 39, 1, 0, 29, kBlack);
    run(u, 39, 10, 0, 1, 29, kBlack);
    const std::vector<int> u_piece = only_piece(u);
    EXPECT_EQ(geodesic_diameter(u_piece, 100, 100), brute_force_diameter(u_piece, 100, 100));
    EXPECT_EQ(geodesic_diameter(u_piece, 100, 100), 29 * 3 - 2);
}

TEST(PictureShapes, ARingIsHalfWayRound) {
    // A ring of radius about 30, two pixels thick. Around half of it in 8-connected steps, a
    // step covering the larger of its x and y moves: along the inner edge 2 * sqrt(2) * r.
    Picture picture = blank(100, 100, kWhite);
    ring(picture, 50, 50, 29, 31, kBlack);
    const std::vector<int> piece = only_piece(picture);
    const int length = geodesic_diameter(piece, 100, 100);
    // Two pixels thick it is no longer a simple cycle: two searches give a lower bound on the
    // true diameter, here within a pixel of it.
    const int exact = brute_force_diameter(piece, 100, 100);
    EXPECT_LE(length, exact);
    EXPECT_GE(length, exact - 1);
    EXPECT_NEAR(length, 2 * std::sqrt(2.0) * 29.5, 3);
}

TEST(PictureShapes, ShortPiecesAreUnder30Pixels) {
    Picture picture = blank(300, 200, kRed);
    run(picture, 10, 10, 1, 0, 30, kBlack);   // 29 long: short
    run(picture, 10, 20, 1, 0, 31, kBlack);   // 30 long: not short
    run(picture, 10, 30, 1, 1, 12, kBlack);   // 11 long: short
    put(picture, 100, 10, kBlack);            // a speck: short
    ring(picture, 200, 100, 39, 41, kBlack);  // a closed outline: long
    ring(picture, 60, 150, 3, 5, kBlack);     // a little closed loop: about 2.8 * 4, short
    // Two 20-pixel diagonals meeting at a corner: one piece 39 long, not short.
    run(picture, 100, 40, 1, 1, 20, kBlack);
    run(picture, 120, 60, 1, -1, 20, kBlack);
    put(picture, 250, 190, {70, 70, 70});  // grey, not ink
    const PieceCount pieces = count_ink_pieces(picture);
    EXPECT_EQ(pieces.all, 7);
    EXPECT_EQ(pieces.short_pieces, 4);
}

}  // namespace
}  // namespace inkfin_test
