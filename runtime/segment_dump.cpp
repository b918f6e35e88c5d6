#include "segment_dump.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "errors.h"

namespace inkfin {

namespace {

uint32_t bits_of(float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

void write_pass(std::FILE* out, const char* name, const std::vector<ContourSegment>& segments) {
    for (const ContourSegment& s : segments) {
        std::fprintf(out, "%s %u %u %u %u", name, s.edges[0], s.edges[1], s.edges[2], s.edges[3]);
        for (float v : s.a) std::fprintf(out, " %08x", bits_of(v));
        for (float v : s.b) std::fprintf(out, " %08x", bits_of(v));
        std::fprintf(out, " %u\n", s.free_ends);
    }
}

}  // namespace

void write_segment_dump(const std::string& path, const std::vector<ContourSegment>& shadow,
                        const std::vector<ContourSegment>& silhouette) {
    std::FILE* out = std::fopen(path.c_str(), "w");
    if (!out) throw Failure(kExitIo, path, "cannot write the segment dump");
    write_pass(out, "shadow", shadow);
    write_pass(out, "smooth-silhouette", silhouette);
    const bool ok = std::ferror(out) == 0;
    if (std::fclose(out) != 0 || !ok) throw Failure(kExitIo, path, "cannot write the segment dump");
}

}  // namespace inkfin
