// emesh_dump.cpp — `emesh dump FILE KIND --json`: a section's contents for tools and tests.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "emesh_commands.h"

namespace emesh_tool {
namespace {

using nlohmann::json;

json vec3(const float* v) { return json::array({v[0], v[1], v[2]}); }
json index_or_null(uint32_t i) { return i == emesh::kNoIndex ? json(nullptr) : json(i); }

}  // namespace

int run_dump(const std::string& path, const emesh::View& view, const std::string& kind) {
    json out;
    if (kind == "vertices") {
        json positions = json::array(), normals = json::array();
        for (const emesh::Vertex& v : view.vertices) {
            positions.push_back(vec3(v.position));
            normals.push_back(vec3(v.normal));
        }
        out = {{"positions", positions}, {"normals", normals}};
    } else if (kind == "triangles") {
        json tris = json::array();
        for (const emesh::Triangle& t : view.triangles) tris.push_back({t.v[0], t.v[1], t.v[2]});
        out = {{"triangles", tris}};
    } else if (kind == "edges") {
        json edges = json::array();
        for (const emesh::Edge& e : view.edges)
            edges.push_back({{"v", {e.v0, e.v1, e.v2, index_or_null(e.v3)}},
                             {"f", {e.f0, index_or_null(e.f1)}},
                             {"flags", e.flags},
                             {"face_count", e.face_count}});
        out = {{"edges", edges}};
    } else if (kind == "metadata") {
        if (view.metadata.empty()) return fail(kInvalid, path, "the file has no META section");
        out = json::parse(view.metadata.begin(), view.metadata.end(), nullptr, false);
        if (out.is_discarded()) return fail(kInvalid, path, "META does not hold valid JSON");
    }
    printf("%s\n", out.dump().c_str());
    return kOk;
}

}  // namespace emesh_tool
