// An 8-bit RGBA picture in memory, top row first (as PNG stores it, not as GL reads it).
#pragma once

#include <cstdint>
#include <vector>

namespace inkfin {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4
};

}  // namespace inkfin
