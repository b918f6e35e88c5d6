// Shape figures of inkview's pictures, for judging how clean a drawing is (issue 13, "Shape
// simplification"): how many specks of black lie in the fill, how many short scraps of line the
// strokes break into, and whether the big shadow shapes stay where they were. Everything works
// on plain pixels, so a picture of any origin (inkview's PNG, a synthetic test picture) is
// measured alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "picture.h"

namespace inkfin_test {

struct Rgb {
    uint8_t r = 0, g = 0, b = 0;
};
// "rrggbb" (six hex digits, as inkview's --background takes it); false when it is not that.
bool parse_rgb_hex(const std::string& text, Rgb& out);

// One flag per pixel, row by row, top row first.
struct Mask {
    int width = 0, height = 0;
    std::vector<uint8_t> on;
    Mask() = default;
    Mask(int w, int h) : width(w), height(h), on(size_t(w) * h, 0) {}
    bool at(int x, int y) const { return on[size_t(y) * width + x] != 0; }
    long count() const;
};

// The ink threshold: a pixel is black when every colour channel is under it (Picture::is_ink's).
constexpr int kBlackLevel = 64;

// The model: every pixel whose colour differs from `background` by more than `tolerance` in a
// channel. Render with a background the model never takes (inkview --background ff0000: the fill
// is black or grey-white, the strokes black).
Mask model_mask(const Picture& picture, Rgb background, int tolerance = 8);
// Pixels with every colour channel under kBlackLevel, within `within` (when it is not empty).
Mask black_pixels(const Picture& picture, const Mask& within = Mask());

// The 8-connected components of a mask (pixels touching at a corner belong together), each as
// its pixels' indices (y * width + x), in the order of their first pixel in row order.
std::vector<std::vector<int>> components(const Mask& mask);

// An island is small when its area is under 0.05% of the model's (area * 2000 < model area),
// a shape large when its area is over 1% of it (area * 100 > model area): integer comparisons,
// so an island of exactly the threshold's area is not small.
bool is_small_island(long area, long model_area);
bool is_large_shape(long area, long model_area);

struct IslandCount {
    long small = 0;  // black components under 0.05% of the model's area
    long all = 0;    // all black components
};
// The black components of a fill render inside its model mask.
IslandCount count_black_islands(const Picture& fill, Rgb background);

// The union of the black components over 1% of the model's area: the drawing's big shadow shapes.
Mask large_black_shapes(const Picture& fill, Rgb background);
// |a and b| / |a or b|; 1 when both are empty; -1 when their sizes differ.
double intersection_over_union(const Mask& a, const Mask& b);

// A component's length in pixels: its geodesic diameter, found by two breadth-first searches in
// 8-connected steps (from any pixel to the farthest, then from that one to the farthest; the
// second distance). Exact on paths, rings and trees of pixels; a lower bound on blobs, which is
// all a stroke's length needs. A single pixel is 0 long, a straight run of n pixels n - 1.
int geodesic_diameter(const std::vector<int>& pixels, int width, int height);

// A piece is short when its length is under 30 px.
constexpr int kShortPieceLength = 30;

struct PieceCount {
    long short_pieces = 0;  // ink components under kShortPieceLength long
    long all = 0;           // all ink components
};
// The ink components (black pixels) of a lines-only render (inkview --passes outline, or
// outline,shadow,smooth-silhouette).
PieceCount count_ink_pieces(const Picture& lines);

}  // namespace inkfin_test
