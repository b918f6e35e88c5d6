#include "picture_shapes.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

namespace inkfin_test {

namespace {

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// The 8 neighbours of pixel `index` that lie in the picture, handed to `visit`.
template <class Visit>
void for_each_neighbour(int index, int width, int height, Visit visit) {
    const int x = index % width, y = index / width;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const int nx = x + dx, ny = y + dy;
            if (nx >= 0 && ny >= 0 && nx < width && ny < height) visit(ny * width + nx);
        }
}

// Breadth-first search from `start` over the pixels marked `member`, in 8-connected steps:
// the farthest pixel reached and its distance. `distance` is scratch of the picture's size,
// -1 where not yet reached; the pixels reached are reset to -1 before returning.
std::pair<int, int> farthest_from(int start, const std::vector<uint8_t>& member, int width, int height,
                                  std::vector<int>& distance) {
    std::vector<int> reached = {start};
    distance[size_t(start)] = 0;
    int far = start;
    for (size_t next = 0; next < reached.size(); ++next) {
        const int at = reached[next];
        if (distance[size_t(at)] > distance[size_t(far)]) far = at;
        for_each_neighbour(at, width, height, [&](int n) {
            if (!member[size_t(n)] || distance[size_t(n)] >= 0) return;
            distance[size_t(n)] = distance[size_t(at)] + 1;
            reached.push_back(n);
        });
    }
    const std::pair<int, int> result(far, distance[size_t(far)]);
    for (int pixel : reached) distance[size_t(pixel)] = -1;
    return result;
}

// The two searches of geodesic_diameter() from `start`: the second one's farthest distance.
int double_sweep(int start, const std::vector<uint8_t>& member, int width, int height, std::vector<int>& distance) {
    const int far = farthest_from(start, member, width, height, distance).first;
    return farthest_from(far, member, width, height, distance).second;
}

}  // namespace

bool parse_rgb_hex(const std::string& text, Rgb& out) {
    if (text.size() != 6) return false;
    int value[6];
    for (int i = 0; i < 6; ++i)
        if ((value[i] = hex_digit(text[size_t(i)])) < 0) return false;
    out = {uint8_t(value[0] * 16 + value[1]), uint8_t(value[2] * 16 + value[3]), uint8_t(value[4] * 16 + value[5])};
    return true;
}

long Mask::count() const { return long(std::count(on.begin(), on.end(), uint8_t(1))); }

Mask model_mask(const Picture& picture, Rgb background, int tolerance) {
    Mask mask(picture.width, picture.height);
    const int paper[3] = {background.r, background.g, background.b};
    for (size_t i = 0; i < mask.on.size(); ++i) {
        const uint8_t* p = &picture.rgba[i * 4];
        bool differs = false;
        for (int c = 0; c < 3; ++c) differs = differs || std::abs(int(p[c]) - paper[c]) > tolerance;
        mask.on[i] = differs;
    }
    return mask;
}

Mask black_pixels(const Picture& picture, const Mask& within) {
    Mask mask(picture.width, picture.height);
    const bool limited = !within.on.empty();
    for (int y = 0; y < picture.height; ++y)
        for (int x = 0; x < picture.width; ++x)
            mask.on[size_t(y) * picture.width + x] = picture.is_ink(x, y, kBlackLevel) && (!limited || within.at(x, y));
    return mask;
}

std::vector<std::vector<int>> components(const Mask& mask) {
    std::vector<std::vector<int>> result;
    std::vector<uint8_t> seen(mask.on.size(), 0);
    for (int start = 0; start < int(mask.on.size()); ++start) {
        if (!mask.on[size_t(start)] || seen[size_t(start)]) continue;
        std::vector<int> pixels = {start};
        seen[size_t(start)] = 1;
        for (size_t next = 0; next < pixels.size(); ++next)
            for_each_neighbour(pixels[next], mask.width, mask.height, [&](int n) {
                if (!mask.on[size_t(n)] || seen[size_t(n)]) return;
                seen[size_t(n)] = 1;
                pixels.push_back(n);
            });
        result.push_back(std::move(pixels));
    }
    return result;
}

bool is_small_island(long area, long model_area) { return area * 2000 < model_area; }
bool is_large_shape(long area, long model_area) { return area * 100 > model_area; }

IslandCount count_black_islands(const Picture& fill, Rgb background) {
    const Mask model = model_mask(fill, background);
    const long model_area = model.count();
    IslandCount count;
    for (const auto& island : components(black_pixels(fill, model))) {
        ++count.all;
        count.small += is_small_island(long(island.size()), model_area);
    }
    return count;
}

Mask large_black_shapes(const Picture& fill, Rgb background) {
    const Mask model = model_mask(fill, background);
    const long model_area = model.count();
    Mask large(fill.width, fill.height);
    for (const auto& shape : components(black_pixels(fill, model)))
        if (is_large_shape(long(shape.size()), model_area))
            for (int pixel : shape) large.on[size_t(pixel)] = 1;
    return large;
}

double intersection_over_union(const Mask& a, const Mask& b) {
    if (a.width != b.width || a.height != b.height) return -1;
    long both = 0, either = 0;
    for (size_t i = 0; i < a.on.size(); ++i) {
        both += a.on[i] && b.on[i];
        either += a.on[i] || b.on[i];
    }
    return either == 0 ? 1.0 : double(both) / double(either);
}

int geodesic_diameter(const std::vector<int>& pixels, int width, int height) {
    if (pixels.empty()) return 0;
    Mask piece(width, height);
    for (int pixel : pixels) piece.on[size_t(pixel)] = 1;
    std::vector<int> distance(piece.on.size(), -1);
    return double_sweep(pixels.front(), piece.on, width, height, distance);
}

PieceCount count_ink_pieces(const Picture& lines) {
    const Mask ink = black_pixels(lines);
    // A search from a piece's pixel over the whole ink mask stays in that piece (a piece is a
    // component of the mask), so one mask and one scratch serve every piece.
    std::vector<int> distance(ink.on.size(), -1);
    PieceCount count;
    for (const auto& piece : components(ink)) {
        ++count.all;
        count.short_pieces += double_sweep(piece.front(), ink.on, ink.width, ink.height, distance) < kShortPieceLength;
    }
    return count;
}

}  // namespace inkfin_test
