// emesh_info.cpp — `emesh info` and `emesh validate`.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "verify_hashes.h"
#include "emesh_commands.h"
#include "json_text.h"

namespace emesh_tool {
namespace {

using nlohmann::json;

// JSON text for stdout. A file name need not be UTF-8: its invalid bytes become U+FFFD rather
// than an exception from the JSON library.
std::string dump(const json& value) { return value.dump(2, ' ', false, json::error_handler_t::replace); }

// META as the strict reader of the format library sees it: any shape is read without a crash,
// and only text that reader accepts (valid UTF-8, one value, bounded nesting) reaches the JSON
// library, so what `emesh validate` accepts `emesh info` prints.
struct Metadata {
    bool present = false;
    bool valid = false;
    std::string error;   // why it is not valid JSON
    emesh::JsonValue value;
};

Metadata read_metadata(const emesh::View& view) {
    Metadata m;
    if (!view.metadata.data) return m;
    m.present = true;
    m.valid = emesh::parse_json(view.metadata.data, view.metadata.size, m.value, m.error);
    return m;
}

struct EdgeCounts {
    uint64_t boundary = 0, nonmanifold = 0, crease = 0, diagonal = 0, inconsistent = 0;
};

EdgeCounts count_edges(const emesh::View& view) {
    EdgeCounts c;
    for (const emesh::Edge& e : view.edges) {
        c.boundary += (e.flags & emesh::kEdgeBoundary) != 0;
        c.nonmanifold += (e.flags & emesh::kEdgeNonManifold) != 0;
        c.crease += (e.flags & emesh::kEdgeCrease) != 0;
        c.diagonal += (e.flags & emesh::kEdgeDiagonal) != 0;
        c.inconsistent += (e.flags & emesh::kEdgeInconsistent) != 0;
    }
    return c;
}

json section_table(const emesh::View& view) {
    json list = json::array();
    const emesh::Header& h = *view.header;
    for (uint32_t i = 0; i < h.section_count; ++i) {
        const auto& e = *reinterpret_cast<const emesh::SectionEntry*>(view.base + h.table_offset + uint64_t(i) * h.entry_size);
        list.push_back({{"tag", emesh::tag_name(e.tag)}, {"offset", e.offset}, {"size", e.size},
                        {"count", e.count}, {"stride", e.stride}, {"hash", emesh::hash_hex(e.hash)},
                        {"known", emesh::is_known_tag(e.tag)}});
    }
    return list;
}

// The vertices a runtime draws: the render vertices of a 1.2 file that has them, else the welded
// ones (SPEC.md, RVTX).
size_t render_vertex_count(const emesh::View& view) {
    return view.render_vertices.data ? view.render_vertices.size : view.vertices.size;
}

}  // namespace

// The clips as `emesh info` lists them: META's names when it holds one string per clip, else
// "clip N" (SPEC.md), and each duration in seconds.
json clip_list(const emesh::View& view, const Metadata& meta) {
    const emesh::JsonValue* names = meta.valid ? meta.value.find("clips") : nullptr;
    const bool named = names && names->type == emesh::JsonValue::Type::array && names->items.size() == view.clips.size;
    json list = json::array();
    for (size_t i = 0; i < view.clips.size; ++i) {
        const bool has_name = named && names->items[i].type == emesh::JsonValue::Type::string;
        list.push_back({{"name", has_name ? names->items[i].string : "clip " + std::to_string(i)},
                        {"duration", view.clips[i].duration}});
    }
    return list;
}

int run_info(const std::string& path, const emesh::View& view, bool as_json) {
    const emesh::Header& h = *view.header;
    const EdgeCounts c = count_edges(view);
    const std::string version = std::to_string(h.major) + "." + std::to_string(h.minor);
    const Metadata meta = read_metadata(view);
    json metadata = nullptr;
    if (meta.valid) metadata = json::parse(view.metadata.begin(), view.metadata.end(), nullptr, false);
    if (metadata.is_discarded()) metadata = nullptr;
    const json clips = clip_list(view, meta);
    if (as_json) {
        json out = {
            {"file", path},
            {"version", version},
            {"file_size", h.file_size},
            {"vertices", view.vertices.size},
            {"render_vertices", render_vertex_count(view)},
            {"smoothed_levels", view.smoothed_levels()},
            {"triangles", view.triangles.size},
            {"edges", view.edges.size},
            {"boundary_edges", c.boundary},
            {"nonmanifold_edges", c.nonmanifold},
            {"crease_edges", c.crease},
            {"diagonal_edges", c.diagonal},
            {"inconsistent_edges", c.inconsistent},
            {"bbox_min", {h.bbox_min[0], h.bbox_min[1], h.bbox_min[2]}},
            {"bbox_max", {h.bbox_max[0], h.bbox_max[1], h.bbox_max[2]}},
            {"radius", h.radius},
            {"joints", view.joints.size},
            {"morph_targets", view.morph_targets.size},
            {"clips", clips},
            {"sections", section_table(view)},
            {"metadata", metadata},
        };
        printf("%s\n", dump(out).c_str());
        return inkfin::kExitOk;
    }
    printf("%s: emesh %s, %llu bytes\n", path.c_str(), version.c_str(), (unsigned long long)h.file_size);
    printf("  vertices   %zu\n", view.vertices.size);
    if (view.render_vertices.data)
        printf("  render     %zu vertices (RVTX: split where normals differ)\n", render_vertex_count(view));
    else
        printf("  render     %zu vertices (the welded ones: no RVTX)\n", render_vertex_count(view));
    if (view.smoothed_levels())
        printf("  simplify   %zu levels of smoothed normals (SNRM: inkview --simplify)\n", view.smoothed_levels());
    printf("  triangles  %zu\n", view.triangles.size);
    printf("  edges      %zu (boundary %llu, non-manifold %llu, crease %llu, diagonal %llu, inconsistent %llu)\n",
           view.edges.size, (unsigned long long)c.boundary, (unsigned long long)c.nonmanifold,
           (unsigned long long)c.crease, (unsigned long long)c.diagonal, (unsigned long long)c.inconsistent);
    printf("  bounds     [%g, %g, %g] .. [%g, %g, %g], radius %g\n", h.bbox_min[0], h.bbox_min[1], h.bbox_min[2],
           h.bbox_max[0], h.bbox_max[1], h.bbox_max[2], h.radius);
    if (view.animated()) {
        printf("  animation  %zu joints (%u influences a vertex), %zu morph targets, %zu clips\n", view.joints.size,
               view.influences_per_vertex, view.morph_targets.size, view.clips.size);
        for (const json& clip : clips)
            printf("  clip       %s, %g s\n", clip["name"].get<std::string>().c_str(), clip["duration"].get<double>());
    }
    const emesh::JsonValue* source = meta.value.find("source");
    if (source && source->type == emesh::JsonValue::Type::string)
        printf("  source     %s\n", source->string.c_str());
    else if (source)
        printf("  source     (a JSON %s, not a file name)\n", emesh::json_type_name(source->type));
    if (meta.present && !meta.valid) printf("  metadata   not valid JSON: %s\n", meta.error.c_str());
    printf("  sections   %-6s %10s %12s %10s %6s  %s\n", "tag", "offset", "size", "count", "stride", "hash");
    for (const json& s : section_table(view))
        printf("             %-6s %10llu %12llu %10llu %6u  %s\n", s["tag"].get<std::string>().c_str(),
               (unsigned long long)s["offset"].get<uint64_t>(), (unsigned long long)s["size"].get<uint64_t>(),
               (unsigned long long)s["count"].get<uint64_t>(), s["stride"].get<unsigned>(),
               s["hash"].get<std::string>().c_str());
    return inkfin::kExitOk;
}

int run_validate(const std::string& path, const emesh::MappedFile& file, bool as_json) {
    const std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size());
    if (as_json) {
        json list = json::array();
        for (const emesh::Error& e : problems)
            list.push_back({{"code", int(e.code)}, {"name", emesh::error_code_name(e.code)}, {"message", e.message}});
        printf("%s\n", dump(json{{"file", path}, {"valid", problems.empty()}, {"problems", list}}).c_str());
    } else if (problems.empty()) {
        printf("%s: valid\n", path.c_str());
    } else {
        for (const emesh::Error& e : problems)
            fprintf(stderr, "emesh: error: %s: %s: %s\n", path.c_str(), emesh::error_code_name(e.code), e.message.c_str());
    }
    return problems.empty() ? inkfin::kExitOk : inkfin::kExitInvalidFile;
}

}  // namespace emesh_tool
