// A picture as inkview writes it (RGBA8, top row first) and reading one from a PNG: shared by the
// render tests and the tools that measure pictures (picture_shapes.h), which need no GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace inkfin_test {

struct Picture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
    bool is_ink(int x, int y, int level = 64) const {
        if (x < 0 || y < 0 || x >= width || y >= height) return false;
        const uint8_t* p = at(x, y);
        return p[0] < level && p[1] < level && p[2] < level;
    }
};

// Reads a PNG (4 channels); width 0 when it cannot.
Picture read_png(const std::string& path);

}  // namespace inkfin_test
