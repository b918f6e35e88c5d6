// write.cpp — the writer: layout and serialization, written to disk through write_atomically().
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <thread>

#include "emesh.h"

namespace emesh {
namespace {

uint64_t align_up(uint64_t v) { return (v + kSectionAlignment - 1) / kSectionAlignment * kSectionAlignment; }

// Header and table for the input, with every payload's offset and hash filled in.
struct Layout {
    Header header;
    std::vector<SectionEntry> entries;
};

Layout plan(const WriteInput& input) {
    Layout layout;
    Header& h = layout.header;
    std::memset(&h, 0, sizeof h);
    std::memcpy(h.magic, kMagic, 8);
    h.major = kMajorVersion;
    // The lowest minor that describes every section written: files without the 1.1 sections
    // stay 1.0 files, so old readers' validators and the golden file's bytes are unaffected.
    h.minor = 0;
    for (const SectionSource& s : input.sections)
        if (minor_version_of_tag(s.tag) > h.minor) h.minor = minor_version_of_tag(s.tag);
    h.header_size = sizeof(Header);
    h.table_offset = sizeof(Header);
    h.section_count = uint32_t(input.sections.size());
    h.entry_size = sizeof(SectionEntry);
    std::memcpy(h.bbox_min, input.bbox_min, sizeof h.bbox_min);
    std::memcpy(h.bbox_max, input.bbox_max, sizeof h.bbox_max);
    h.radius = input.radius;
    uint64_t cursor = align_up(h.table_offset + uint64_t(h.section_count) * h.entry_size);
    for (const SectionSource& s : input.sections) {
        SectionEntry e;
        std::memset(&e, 0, sizeof e);
        e.tag = s.tag;
        e.offset = cursor;
        e.count = s.count;
        e.stride = s.stride;
        e.size = s.count * s.stride;
        e.hash = xxh64(s.data, size_t(e.size));
        layout.entries.push_back(e);
        cursor = align_up(cursor + e.size);
    }
    h.file_size = cursor;
    // The hash covers the header and the table: lay both out contiguously to compute it.
    std::vector<uint8_t> head(sizeof(Header) + layout.entries.size() * sizeof(SectionEntry));
    std::memcpy(head.data(), &h, sizeof h);
    std::memcpy(head.data() + sizeof h, layout.entries.data(), layout.entries.size() * sizeof(SectionEntry));
    h.table_hash = header_table_hash(head.data());
    return layout;
}

}  // namespace

void compute_bounds(Span<Vertex> vertices, float bbox_min[3], float bbox_max[3], float& radius) {
    for (int a = 0; a < 3; ++a) {
        bbox_min[a] = vertices.empty() ? 0.0f : INFINITY;
        bbox_max[a] = vertices.empty() ? 0.0f : -INFINITY;
    }
    for (const Vertex& v : vertices)
        for (int a = 0; a < 3; ++a) {
            bbox_min[a] = std::fmin(bbox_min[a], v.position[a]);
            bbox_max[a] = std::fmax(bbox_max[a], v.position[a]);
        }
    double center[3], r2 = 0;
    for (int a = 0; a < 3; ++a) center[a] = 0.5 * (double(bbox_min[a]) + double(bbox_max[a]));
    for (const Vertex& v : vertices) {
        double d2 = 0;
        for (int a = 0; a < 3; ++a) d2 += (v.position[a] - center[a]) * (v.position[a] - center[a]);
        r2 = std::fmax(r2, d2);
    }
    radius = float(std::sqrt(r2));
}

std::vector<uint8_t> serialize(const WriteInput& input) {
    Layout layout = plan(input);
    std::vector<uint8_t> bytes(size_t(layout.header.file_size), 0);
    std::memcpy(bytes.data(), &layout.header, sizeof(Header));
    std::memcpy(bytes.data() + layout.header.table_offset, layout.entries.data(),
                layout.entries.size() * sizeof(SectionEntry));
    for (size_t i = 0; i < input.sections.size(); ++i)
        if (layout.entries[i].size)
            std::memcpy(bytes.data() + layout.entries[i].offset, input.sections[i].data, size_t(layout.entries[i].size));
    return bytes;
}

namespace {

struct Piece {
    const void* data;
    size_t size;
    uint64_t offset;
};

// Writes the pieces in chunks of 16 MiB, on two threads when there is more than one chunk: the
// copy into the page cache is most of a big bake's write time, and it runs on any core.
Error write_pieces(int fd, const std::vector<Piece>& pieces) {
    constexpr size_t kChunk = size_t(16) << 20;
    std::vector<Piece> chunks;
    for (const Piece& piece : pieces)
        for (size_t done = 0; done < piece.size; done += kChunk)
            chunks.push_back({static_cast<const uint8_t*>(piece.data) + done, std::min(kChunk, piece.size - done),
                              piece.offset + done});
    std::atomic<size_t> next{0};
    std::atomic<bool> failed{false};
    Error errors[2];
    auto drain = [&](Error& error) {
        for (size_t i = next++; i < chunks.size() && !failed; i = next++)
            if ((error = write_all(fd, chunks[i].data, chunks[i].size, chunks[i].offset))) failed = true;
    };
    if (chunks.size() > 1 && std::thread::hardware_concurrency() > 1) {
        std::thread helper(drain, std::ref(errors[1]));
        drain(errors[0]);
        helper.join();
    } else {
        drain(errors[0]);
    }
    return errors[0] ? errors[0] : errors[1];
}

}  // namespace

Error write_file_atomic(const std::string& path, const WriteInput& input) {
    const Layout layout = plan(input);
    return write_atomically(path, [&](int fd) -> Error {
        if (ftruncate(fd, off_t(layout.header.file_size)) != 0)  // zero padding for free
            return {ErrorCode::io, std::string("cannot size the file: ") + std::strerror(errno)};
        std::vector<Piece> pieces = {
            {&layout.header, sizeof(Header), 0},
            {layout.entries.data(), layout.entries.size() * sizeof(SectionEntry), layout.header.table_offset}};
        for (size_t i = 0; i < input.sections.size(); ++i)
            pieces.push_back({input.sections[i].data, size_t(layout.entries[i].size), layout.entries[i].offset});
        return write_pieces(fd, pieces);
    });
}

}  // namespace emesh
