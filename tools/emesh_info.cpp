// emesh_info.cpp — `emesh info` and `emesh validate`.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "emesh_commands.h"

namespace emesh_tool {
namespace {

using nlohmann::json;

std::string hex64(uint64_t v) {
    char buf[24];
    snprintf(buf, sizeof buf, "%016llx", (unsigned long long)v);
    return buf;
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
                        {"count", e.count}, {"stride", e.stride}, {"hash", hex64(e.hash)},
                        {"known", emesh::is_known_tag(e.tag)}});
    }
    return list;
}

}  // namespace

int run_info(const std::string& path, const emesh::View& view, bool as_json) {
    const emesh::Header& h = *view.header;
    const EdgeCounts c = count_edges(view);
    const std::string version = std::to_string(h.major) + "." + std::to_string(h.minor);
    json metadata = nullptr;
    if (!view.metadata.empty()) metadata = json::parse(view.metadata.begin(), view.metadata.end(), nullptr, false);
    if (metadata.is_discarded()) metadata = nullptr;
    if (as_json) {
        json out = {
            {"file", path},
            {"version", version},
            {"file_size", h.file_size},
            {"vertices", view.vertices.size},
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
            {"sections", section_table(view)},
            {"metadata", metadata},
        };
        printf("%s\n", out.dump(2).c_str());
        return kOk;
    }
    printf("%s: emesh %s, %llu bytes\n", path.c_str(), version.c_str(), (unsigned long long)h.file_size);
    printf("  vertices   %zu\n  triangles  %zu\n", view.vertices.size, view.triangles.size);
    printf("  edges      %zu (boundary %llu, non-manifold %llu, crease %llu, diagonal %llu, inconsistent %llu)\n",
           view.edges.size, (unsigned long long)c.boundary, (unsigned long long)c.nonmanifold,
           (unsigned long long)c.crease, (unsigned long long)c.diagonal, (unsigned long long)c.inconsistent);
    printf("  bounds     [%g, %g, %g] .. [%g, %g, %g], radius %g\n", h.bbox_min[0], h.bbox_min[1], h.bbox_min[2],
           h.bbox_max[0], h.bbox_max[1], h.bbox_max[2], h.radius);
    if (metadata.is_object() && metadata.contains("source"))
        printf("  source     %s\n", metadata["source"].get<std::string>().c_str());
    printf("  sections   %-6s %10s %12s %10s %6s  %s\n", "tag", "offset", "size", "count", "stride", "hash");
    for (const json& s : section_table(view))
        printf("             %-6s %10llu %12llu %10llu %6u  %s\n", s["tag"].get<std::string>().c_str(),
               (unsigned long long)s["offset"].get<uint64_t>(), (unsigned long long)s["size"].get<uint64_t>(),
               (unsigned long long)s["count"].get<uint64_t>(), s["stride"].get<unsigned>(),
               s["hash"].get<std::string>().c_str());
    return kOk;
}

int run_validate(const std::string& path, const emesh::MappedFile& file, bool as_json) {
    const std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size());
    if (as_json) {
        json list = json::array();
        for (const emesh::Error& e : problems)
            list.push_back({{"code", int(e.code)}, {"name", emesh::error_code_name(e.code)}, {"message", e.message}});
        printf("%s\n", json{{"file", path}, {"valid", problems.empty()}, {"problems", list}}.dump(2).c_str());
    } else if (problems.empty()) {
        printf("%s: valid\n", path.c_str());
    } else {
        for (const emesh::Error& e : problems)
            fprintf(stderr, "emesh: error: %s: %s: %s\n", path.c_str(), emesh::error_code_name(e.code), e.message.c_str());
    }
    return problems.empty() ? kOk : kInvalid;
}

}  // namespace emesh_tool
