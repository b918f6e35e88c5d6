#include "segment_dump.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "inkfin/failure.h"
#include "output_path.h"

namespace inkfin {

namespace {

uint32_t bits_of(float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

void write_pass(std::string& out, const char* name, const std::vector<ContourSegment>& segments) {
    char line[256];
    for (const ContourSegment& s : segments) {
        int n = std::snprintf(line, sizeof line, "%s %u %u %u %u", name, s.edges.x, s.edges.y, s.edges.z, s.edges.w);
        out.append(line, size_t(n));
        for (const glsl::vec4& p : {s.a, s.b})
            for (float v : {p.x, p.y, p.z, p.w})
                out.append(line, size_t(std::snprintf(line, sizeof line, " %08x", bits_of(v))));
        out.append(line, size_t(std::snprintf(line, sizeof line, " %u\n", s.info.x)));  // the free-end bits
    }
}

}  // namespace

void check_segment_dump_output(const std::string& path, const std::vector<std::string>& inputs) {
    const emesh::OutputRefusal refusal = emesh::check_output(path, inputs, {".txt"});
    if (refusal)
        throw Failure(ExitCode(refusal.exit_code()), path, refusal.message);
}

void write_segment_dump(const std::string& path, const std::vector<ContourSegment>& shadow,
                        const std::vector<ContourSegment>& silhouette) {
    std::string text;
    write_pass(text, "shadow", shadow);
    write_pass(text, "smooth-silhouette", silhouette);
    const emesh::Error error = emesh::write_output(
        path, [&](int fd) { return emesh::write_stream(fd, text.data(), text.size()); });
    if (error) throw Failure(kExitIo, path, "cannot write the segment dump: " + error.message);
}

}  // namespace inkfin
