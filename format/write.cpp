// write.cpp — the writer's layout (offsets, hashes) and the file built in memory.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "write_layout.h"

namespace emesh {
namespace {

uint64_t align_up(uint64_t v) { return (v + kSectionAlignment - 1) / kSectionAlignment * kSectionAlignment; }

}  // namespace

const SectionSource* section_without_payload(const WriteInput& input) {
    for (const SectionSource& s : input.sections)
        if (s.count && s.stride && !s.data && !s.generate) return &s;
    return nullptr;
}

// SNRM holds whole levels of the drawn vertices (emesh.h, View::smoothed_normals).
Error check_smoothed_input(const WriteInput& input) {
    uint64_t drawn = input.render_vertices.size;
    for (const SectionSource& s : input.sections)
        if (s.tag == kTagVertices && !drawn) drawn = s.count;
    for (const SectionSource& s : input.sections) {
        if (s.tag != kTagSmoothedNormals) continue;
        if (!drawn || s.count % drawn != 0 || s.count / drawn < 1 || s.count / drawn > kMaxSmoothedLevels)
            return {ErrorCode::size_mismatch, "SNRM has " + std::to_string(s.count) + " entries, not 1 to " +
                                                  std::to_string(kMaxSmoothedLevels) + " levels of " +
                                                  std::to_string(drawn) + " drawn vertices"};
    }
    return {};
}

Error check_render_input(const WriteInput& input) {
    if (Error e = check_smoothed_input(input)) return e;
    const size_t nr = input.render_vertices.size, nm = input.render_map.size, nt = input.render_triangles.size;
    if (!nr && !nm && !nt) return {};
    if (!nr || !nm || !nt)
        return {ErrorCode::missing_section,
                "render sections come all three or none: RVTX has " + std::to_string(nr) + " vertices, RMAP " +
                    std::to_string(nm) + " entries, RTRI " + std::to_string(nt) + " triangles"};
    if (nm != nr)
        return {ErrorCode::size_mismatch, "RMAP has " + std::to_string(nm) + " entries, RVTX " + std::to_string(nr) +
                                              " vertices (one welded vertex per render vertex)"};
    for (const SectionSource& s : input.sections) {
        if (s.tag == kTagRenderVertices || s.tag == kTagRenderMap || s.tag == kTagRenderTriangles)
            return {ErrorCode::duplicate_section, "section " + tag_name(s.tag) + " is given both in the sections and as render sections"};
        if (s.tag == kTagTriangles && s.count != nt)
            return {ErrorCode::size_mismatch, "RTRI has " + std::to_string(nt) + " triangles, TRIS " + std::to_string(s.count) +
                                                  " (one render triangle per triangle)"};
    }
    return {};
}

WriteInput with_render_sections(const WriteInput& input) {
    WriteInput out = input;
    out.render_vertices = {};
    out.render_map = {};
    out.render_triangles = {};
    if (input.render_vertices.empty()) return out;
    out.sections.push_back({kTagRenderVertices, sizeof(Vertex), input.render_vertices.size, input.render_vertices.data});
    out.sections.push_back({kTagRenderMap, sizeof(uint32_t), input.render_map.size, input.render_map.data});
    out.sections.push_back({kTagRenderTriangles, sizeof(Triangle), input.render_triangles.size, input.render_triangles.data});
    return out;
}

Layout plan_layout(const WriteInput& input) {
    Layout layout;
    Header& h = layout.header;
    std::memset(&h, 0, sizeof h);
    std::memcpy(h.magic, kMagic, 8);
    h.major = kMajorVersion;
    // The lowest minor that describes every section written: files without the 1.1 to 1.4
    // sections stay 1.0 (or 1.1) files, so old readers' validators and the golden file's bytes
    // are unaffected.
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
        layout.entries.push_back(e);
        cursor = align_up(cursor + e.size);
    }
    h.file_size = cursor;
    return layout;
}

void seal_layout(Layout& layout, const std::vector<uint64_t>& section_hashes) {
    for (size_t i = 0; i < layout.entries.size(); ++i) layout.entries[i].hash = section_hashes[i];
    // The hash covers the header and the table: lay both out contiguously to compute it.
    Header& h = layout.header;
    h.table_hash = 0;
    std::vector<uint8_t> head(sizeof(Header) + layout.entries.size() * sizeof(SectionEntry));
    std::memcpy(head.data(), &h, sizeof h);
    std::memcpy(head.data() + sizeof h, layout.entries.data(), layout.entries.size() * sizeof(SectionEntry));
    h.table_hash = header_table_hash(head.data());
}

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

std::vector<uint8_t> serialize(const WriteInput& given) {
    if (Error e = check_animation_input(given)) throw std::invalid_argument("serialize: " + e.message);
    if (Error e = check_render_input(given)) throw std::invalid_argument("serialize: " + e.message);
    const WriteInput input = with_render_sections(given);
    if (const SectionSource* s = section_without_payload(input))
        throw std::invalid_argument("serialize: section " + tag_name(s->tag) + " has neither data nor a generator");
    Layout layout = plan_layout(input);
    std::vector<uint8_t> bytes(size_t(layout.header.file_size), 0);
    std::vector<uint64_t> hashes;
    for (size_t i = 0; i < input.sections.size(); ++i) {
        const SectionSource& s = input.sections[i];
        uint8_t* payload = bytes.data() + layout.entries[i].offset;
        const size_t size = size_t(layout.entries[i].size);
        if (size && s.data) std::memcpy(payload, s.data, size);
        else if (size) s.generate(0, s.count, payload);
        hashes.push_back(xxh64(payload, size));
    }
    seal_layout(layout, hashes);
    std::memcpy(bytes.data(), &layout.header, sizeof(Header));
    std::memcpy(bytes.data() + layout.header.table_offset, layout.entries.data(),
                layout.entries.size() * sizeof(SectionEntry));
    return bytes;
}

}  // namespace emesh
