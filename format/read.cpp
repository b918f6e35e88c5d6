// read.cpp — open(): the fast, bounds-checked load path.
//
// Every offset and size is checked in 64-bit arithmetic in the form `size <= end - offset`, which
// cannot overflow, before any pointer into the file is formed.
#include <cstring>

#include "checks.h"

namespace emesh {
namespace detail {

namespace {

constexpr KnownSection kKnown[] = {
    {kTagVertices, sizeof(Vertex), true, 0},
    {kTagTriangles, sizeof(Triangle), true, 0},
    {kTagEdges, sizeof(Edge), true, 0},
    {kTagEvos, sizeof(Evo), true, 0},
    {kTagMetadata, 1, false, 0},
    {kTagField, sizeof(FieldSample), false, 1},
    {kTagSeeds, sizeof(Seed), false, 1},
    {kTagRenderVertices, sizeof(Vertex), false, 2},
    {kTagRenderMap, sizeof(uint32_t), false, 2},
    {kTagRenderTriangles, sizeof(Triangle), false, 2},
    {kTagSmoothedNormals, sizeof(uint32_t), false, 3},
    {kTagNodes, sizeof(Node), false, 4},
    {kTagJoints, sizeof(Joint), false, 4},
    {kTagSkin, sizeof(Influence) * kMaxInfluences, false, 4, sizeof(Influence)},
    {kTagBind, sizeof(Vertex), false, 4},
    {kTagRenderBind, sizeof(Vec3), false, 4},
    {kTagMorphTargets, sizeof(MorphTarget), false, 4},
    {kTagMorphDeltas, sizeof(Vertex), false, 4},
    {kTagRenderMorphDeltas, sizeof(Vec3), false, 4},
    {kTagClips, sizeof(Clip), false, 4},
    {kTagChannels, sizeof(Channel), false, 4},
    {kTagSamplers, sizeof(Sampler), false, 4},
    {kTagKeys, sizeof(float), false, 4},
};

// The render sections mean something only together (a render triangle indexes RVTX, and a
// runtime that finds RVTX draws RTRI): a file has all three or none.
constexpr uint32_t kRenderTags[] = {kTagRenderVertices, kTagRenderMap, kTagRenderTriangles};

std::string num(uint64_t v) { return std::to_string(v); }

std::string entry_name(size_t index, uint32_t tag) {
    return "section " + num(index) + " (" + tag_name(tag) + ")";
}

}  // namespace

const KnownSection* known_section(uint32_t tag) {
    for (const KnownSection& k : kKnown)
        if (k.tag == tag) return &k;
    return nullptr;
}

void Problems::add(ErrorCode code, std::string message) {
    if (stop()) return;
    list_.push_back({code, std::move(message)});
}

void check_structure(const uint8_t* data, size_t size, Problems& problems, View& out) {
    if (reinterpret_cast<uintptr_t>(data) % 8 != 0) {
        problems.add(ErrorCode::bad_value, "buffer is not 8-byte aligned");
        return;
    }
    if (size == 0) {
        problems.add(ErrorCode::truncated, "file is empty");
        return;
    }
    size_t magic_bytes = size < 8 ? size : 8;
    if (std::memcmp(data, kMagic, magic_bytes) != 0) {
        problems.add(ErrorCode::bad_magic, "not an .emesh file (magic bytes differ)");
        return;
    }
    if (size < sizeof(Header)) {
        problems.add(ErrorCode::truncated, "file has " + num(size) + " bytes, the header alone needs " +
                                               num(sizeof(Header)));
        return;
    }
    const Header* h = reinterpret_cast<const Header*>(data);
    if (h->major != kMajorVersion) {
        problems.add(ErrorCode::unsupported_major, "major version " + num(h->major) +
                                                       " is not supported (this reader reads version " +
                                                       num(kMajorVersion) + ".x)");
        return;
    }
    if (h->file_size > size) {
        problems.add(ErrorCode::truncated, "file has " + num(size) + " bytes, header.file_size says " +
                                               num(h->file_size));
        return;
    }
    if (h->file_size < size) {
        problems.add(ErrorCode::bad_header, "file has " + num(size) + " bytes, header.file_size says " +
                                                num(h->file_size) + " (trailing bytes)");
        return;
    }
    if (h->header_size < sizeof(Header) || h->header_size > size) {
        problems.add(ErrorCode::bad_header, "header.header_size " + num(h->header_size) +
                                                " is outside [" + num(sizeof(Header)) + ", " + num(size) + "]");
        return;
    }
    if (h->entry_size < sizeof(SectionEntry) || h->entry_size % 8 != 0) {
        problems.add(ErrorCode::bad_header, "header.entry_size " + num(h->entry_size) +
                                                " is not a multiple of 8 of at least " +
                                                num(sizeof(SectionEntry)));
        return;
    }
    if (h->table_offset < h->header_size || h->table_offset % 8 != 0 || h->table_offset > size) {
        problems.add(ErrorCode::table_out_of_range, "header.table_offset " + num(h->table_offset) +
                                                        " must be 8-aligned, after the header and inside the " +
                                                        num(size) + "-byte file");
        return;
    }
    uint64_t table_room = size - h->table_offset;
    if (h->section_count > table_room / h->entry_size) {
        problems.add(ErrorCode::table_out_of_range,
                     "section table of " + num(h->section_count) + " entries of " + num(h->entry_size) +
                         " bytes at offset " + num(h->table_offset) + " runs past the end of the " +
                         num(size) + "-byte file");
        return;
    }

    // Entries. A newer minor version may use longer entries: read the first 48 bytes of each.
    // With entry_size == 48 the table is a plain array, which is what View::sections exposes.
    View view;
    view.header = h;
    view.base = data;
    view.base_size = size;
    const uint8_t* table = data + h->table_offset;
    const SectionEntry* known_entries[sizeof(kKnown) / sizeof(kKnown[0])] = {};
    for (uint32_t i = 0; i < h->section_count && !problems.stop(); ++i) {
        const SectionEntry& e = *reinterpret_cast<const SectionEntry*>(table + uint64_t(i) * h->entry_size);
        std::string name = entry_name(i, e.tag);
        if (e.offset % kSectionAlignment != 0) {
            problems.add(ErrorCode::section_misaligned,
                         name + ": offset " + num(e.offset) + " is not a multiple of " + num(kSectionAlignment));
            continue;
        }
        if (e.offset > size || e.size > size - e.offset) {
            problems.add(ErrorCode::section_out_of_range, name + ": " + num(e.size) + " bytes at offset " +
                                                              num(e.offset) + " run past the end of the " +
                                                              num(size) + "-byte file");
            continue;
        }
        if (e.stride == 0 || (e.count != 0 && e.count > UINT64_MAX / e.stride) || e.count * e.stride != e.size) {
            problems.add(ErrorCode::size_mismatch, name + ": size " + num(e.size) + " is not count " +
                                                       num(e.count) + " x stride " + num(e.stride));
            continue;
        }
        const KnownSection* k = known_section(e.tag);
        if (!k) continue;  // unknown tags are skipped: the version policy's forward compatibility
        if (k->stride_step ? (e.stride % k->stride_step != 0 || e.stride > k->stride) : e.stride != k->stride) {
            problems.add(ErrorCode::bad_stride, name + ": stride " + num(e.stride) + ", version 1 requires " +
                                                    (k->stride_step ? "a multiple of " + num(k->stride_step) + " up to " : std::string()) +
                                                    num(k->stride));
            continue;
        }
        size_t slot = size_t(k - kKnown);
        if (known_entries[slot]) {
            problems.add(ErrorCode::duplicate_section, name + ": a second " + tag_name(e.tag) + " section");
            continue;
        }
        known_entries[slot] = &e;
    }
    if (problems.stop()) return;
    for (size_t slot = 0; slot < sizeof(kKnown) / sizeof(kKnown[0]); ++slot)
        if (kKnown[slot].required && !known_entries[slot])
            problems.add(ErrorCode::missing_section, "required section " + tag_name(kKnown[slot].tag) + " is missing");
    if (!problems.empty()) return;
    std::string render_present, render_missing;
    for (uint32_t tag : kRenderTags) {
        std::string& list = known_entries[size_t(known_section(tag) - kKnown)] ? render_present : render_missing;
        list += (list.empty() ? "" : ", ") + tag_name(tag);
    }
    if (!render_present.empty() && !render_missing.empty()) {
        problems.add(ErrorCode::missing_section, render_present + " without " + render_missing +
                                                     ": the render sections come all three or none");
        return;
    }

    auto span_of = [&](uint32_t tag, auto& span) {
        const SectionEntry* e = known_entries[size_t(known_section(tag) - kKnown)];
        if (!e) return;
        using T = std::remove_reference_t<decltype(*span.data)>;
        span.data = reinterpret_cast<const T*>(data + e->offset);
        span.size = size_t(e->count);
    };
    if (h->entry_size == sizeof(SectionEntry)) {
        view.sections.data = reinterpret_cast<const SectionEntry*>(table);
        view.sections.size = h->section_count;
    }
    span_of(kTagVertices, view.vertices);
    span_of(kTagTriangles, view.triangles);
    span_of(kTagEdges, view.edges);
    span_of(kTagEvos, view.evos);
    span_of(kTagMetadata, view.metadata);
    span_of(kTagField, view.field);
    span_of(kTagSeeds, view.seeds);
    span_of(kTagRenderVertices, view.render_vertices);
    span_of(kTagRenderMap, view.render_map);
    span_of(kTagRenderTriangles, view.render_triangles);
    span_of(kTagSmoothedNormals, view.smoothed_normals);
    span_of(kTagNodes, view.nodes);
    span_of(kTagJoints, view.joints);
    span_of(kTagSkin, view.skin);
    if (const SectionEntry* skin = known_entries[size_t(known_section(kTagSkin) - kKnown)]) {
        // K influences per welded vertex: the span counts influences, the entry vertices.
        view.influences_per_vertex = skin->stride / uint32_t(sizeof(Influence));
        view.skin.size = size_t(skin->count) * view.influences_per_vertex;
    }
    span_of(kTagBind, view.bind);
    span_of(kTagRenderBind, view.render_bind_normals);
    span_of(kTagMorphTargets, view.morph_targets);
    span_of(kTagMorphDeltas, view.morph_deltas);
    span_of(kTagRenderMorphDeltas, view.render_morph_deltas);
    span_of(kTagClips, view.clips);
    span_of(kTagChannels, view.channels);
    span_of(kTagSamplers, view.samplers);
    span_of(kTagKeys, view.keys);
    out = view;
}

namespace {

// Sections whose element counts must agree.
void check_counts(const View& view, Problems& problems) {
    if (view.field.data && view.field.size != view.vertices.size)
        problems.add(ErrorCode::size_mismatch, "FELD has " + num(view.field.size) + " entries, VERT has " +
                                                   num(view.vertices.size) + " (one sample per vertex)");
    if (view.evos.size != view.edges.size)
        problems.add(ErrorCode::size_mismatch, "EVOS has " + num(view.evos.size) + " entries, EDGE has " +
                                                   num(view.edges.size) + " (one EVO per edge)");
    if (view.render_map.size != view.render_vertices.size)
        problems.add(ErrorCode::size_mismatch, "RMAP has " + num(view.render_map.size) + " entries, RVTX has " +
                                                   num(view.render_vertices.size) + " (one welded vertex per render vertex)");
    if (view.render_vertices.data && view.render_triangles.size != view.triangles.size)
        problems.add(ErrorCode::size_mismatch, "RTRI has " + num(view.render_triangles.size) + " entries, TRIS has " +
                                                   num(view.triangles.size) + " (one render triangle per triangle)");
    if (view.smoothed_normals.data) {
        const size_t drawn = view.drawn_vertex_count(), levels = view.smoothed_levels();
        if (!drawn || view.smoothed_normals.size % drawn != 0 || levels < 1 || levels > kMaxSmoothedLevels)
            problems.add(ErrorCode::size_mismatch,
                         "SNRM has " + num(view.smoothed_normals.size) + " entries, not 1 to " + num(kMaxSmoothedLevels) +
                             " levels of the " + num(drawn) + (view.render_vertices.data ? " render vertices" : " vertices"));
    }
}

// Whether every index is in range, as one branch-free pass (the compiler vectorizes it): the
// load path of a viewer runs this over every file it opens, and the reporting loops below, with
// a branch per index, took a third of a second on a 6M-triangle file. They run only when this
// finds something to report.
bool all_indices_in_range(const View& view, uint32_t nv, uint32_t nt, uint32_t nr) {
    uint32_t bad = 0;
    for (size_t t = 0; t < view.triangles.size; ++t) {
        const uint32_t* v = view.triangles.data[t].v;
        bad |= uint32_t(v[0] >= nv) | uint32_t(v[1] >= nv) | uint32_t(v[2] >= nv);
    }
    for (size_t i = 0; i < view.edges.size; ++i) {
        const Edge& e = view.edges[i];
        const uint32_t no_second = uint32_t(e.f1 == kNoIndex);
        bad |= uint32_t(e.v0 >= nv) | uint32_t(e.v1 >= nv) | uint32_t(e.v2 >= nv) | uint32_t(e.f0 >= nt);
        bad |= uint32_t(e.v3 >= nv) & ~(no_second & uint32_t(e.v3 == kNoIndex));
        bad |= uint32_t(e.f1 >= nt) & ~no_second;
    }
    for (size_t i = 0; i < view.seeds.size; ++i) bad |= uint32_t(view.seeds[i].face >= nt);
    for (size_t t = 0; t < view.render_triangles.size; ++t) {
        const uint32_t* v = view.render_triangles.data[t].v;
        bad |= uint32_t(v[0] >= nr) | uint32_t(v[1] >= nr) | uint32_t(v[2] >= nr);
    }
    for (size_t i = 0; i < view.render_map.size; ++i) bad |= uint32_t(view.render_map.data[i] >= nv);
    return bad == 0;
}

}  // namespace

void check_indices(const View& view, Problems& problems) {
    const uint64_t nv = view.vertices.size, nt = view.triangles.size, nr = view.render_vertices.size;
    if (nv > kNoIndex || nt > kNoIndex || nr > kNoIndex) {
        problems.add(ErrorCode::too_large, num(nv) + " vertices, " + num(nt) + " triangles and " + num(nr) +
                                               " render vertices: version 1 indexes with 32 bits");
        return;
    }
    if (all_indices_in_range(view, uint32_t(nv), uint32_t(nt), uint32_t(nr))) {
        check_counts(view, problems);
        if (!problems.stop()) check_animation_structure(view, problems);
        return;
    }
    // Bounded reports: a corrupt section can hold millions of bad indices; name the first few.
    constexpr int kMaxReported = 8;
    int reported = 0;
    uint64_t bad = 0;
    for (size_t t = 0; t < view.triangles.size; ++t) {
        const Triangle& tri = view.triangles[t];
        for (int c = 0; c < 3; ++c) {
            if (tri.v[c] >= nv) {
                ++bad;
                if (reported++ < kMaxReported)
                    problems.add(ErrorCode::index_out_of_range, "TRIS[" + num(t) + "].v[" + num(c) + "] = " +
                                                                    num(tri.v[c]) + ", only " + num(nv) +
                                                                    " vertices");
                if (problems.stop()) return;
            }
        }
    }
    for (size_t i = 0; i < view.edges.size; ++i) {
        const Edge& e = view.edges[i];
        const bool has_second = e.f1 != kNoIndex;
        const struct {
            const char* field;
            uint32_t value;
            uint64_t limit;
            bool may_be_none;
        } fields[] = {
            {"v0", e.v0, nv, false}, {"v1", e.v1, nv, false}, {"v2", e.v2, nv, false},
            {"v3", e.v3, nv, !has_second}, {"f0", e.f0, nt, false}, {"f1", e.f1, nt, true},
        };
        for (const auto& f : fields) {
            if (f.value < f.limit || (f.may_be_none && f.value == kNoIndex)) continue;
            ++bad;
            if (reported++ < kMaxReported)
                problems.add(ErrorCode::index_out_of_range, "EDGE[" + num(i) + "]." + f.field + " = " +
                                                                num(f.value) + ", limit " + num(f.limit));
            if (problems.stop()) return;
        }
    }
    // Seeds name a triangle; a runtime fetches its corners on the GPU, so the face must exist.
    for (size_t i = 0; i < view.seeds.size; ++i) {
        if (view.seeds[i].face < nt) continue;
        ++bad;
        if (reported++ < kMaxReported)
            problems.add(ErrorCode::index_out_of_range, "SEED[" + num(i) + "].face = " + num(view.seeds[i].face) +
                                                            ", only " + num(nt) + " triangles");
        if (problems.stop()) return;
    }
    // Render triangles index RVTX, and the map names welded vertices: both reach the GPU.
    for (size_t t = 0; t < view.render_triangles.size; ++t) {
        const Triangle& tri = view.render_triangles[t];
        for (int c = 0; c < 3; ++c) {
            if (tri.v[c] < nr) continue;
            ++bad;
            if (reported++ < kMaxReported)
                problems.add(ErrorCode::index_out_of_range, "RTRI[" + num(t) + "].v[" + num(c) + "] = " + num(tri.v[c]) +
                                                                ", only " + num(nr) + " render vertices");
            if (problems.stop()) return;
        }
    }
    for (size_t i = 0; i < view.render_map.size; ++i) {
        if (view.render_map[i] < nv) continue;
        ++bad;
        if (reported++ < kMaxReported)
            problems.add(ErrorCode::index_out_of_range, "RMAP[" + num(i) + "] = " + num(view.render_map[i]) + ", only " +
                                                            num(nv) + " vertices");
        if (problems.stop()) return;
    }
    if (reported > kMaxReported)
        problems.add(ErrorCode::index_out_of_range, num(bad) + " out-of-range indices in all");
    check_counts(view, problems);
    if (!problems.stop()) check_animation_structure(view, problems);
}

}  // namespace detail

bool is_known_tag(uint32_t tag) { return detail::known_section(tag) != nullptr; }

uint16_t minor_version_of_tag(uint32_t tag) {
    const detail::KnownSection* k = detail::known_section(tag);
    return k ? k->since_minor : 0;
}

const SectionEntry* View::find(uint32_t tag) const {
    if (!header) return nullptr;
    const uint8_t* table = base + header->table_offset;
    for (uint32_t i = 0; i < header->section_count; ++i) {
        const SectionEntry* e = reinterpret_cast<const SectionEntry*>(table + uint64_t(i) * header->entry_size);
        if (e->tag == tag) return e;
    }
    return nullptr;
}

const uint8_t* View::payload(const SectionEntry& entry) const { return base + entry.offset; }

Error open(const void* data, size_t size, View& out) {
    detail::Problems problems(/*first_only=*/true);
    View view;
    detail::check_structure(static_cast<const uint8_t*>(data), size, problems, view);
    if (problems.empty()) detail::check_indices(view, problems);
    if (!problems.empty()) return problems.list().front();
    out = view;
    return {};
}

}  // namespace emesh
