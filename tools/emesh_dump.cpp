// emesh_dump.cpp — `emesh dump FILE KIND --json`: a section's contents for tools and tests.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "emesh_commands.h"
#include "json_text.h"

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
    } else if (kind == "render_vertices") {
        // What a runtime draws: RVTX with the welded vertex of each (RMAP), or, in a file without
        // them, the welded vertices themselves.
        json positions = json::array(), normals = json::array(), welded = json::array();
        const bool split = view.render_vertices.data != nullptr;
        const emesh::Span<emesh::Vertex> drawn = split ? view.render_vertices : view.vertices;
        for (size_t i = 0; i < drawn.size; ++i) {
            positions.push_back(vec3(drawn[i].position));
            normals.push_back(vec3(drawn[i].normal));
            welded.push_back(split ? view.render_map[i] : uint32_t(i));  // open() checked RMAP.count == RVTX.count
        }
        out = {{"positions", positions}, {"normals", normals}, {"vertices", welded}};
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
    } else if (kind == "field") {
        if (!view.find(emesh::kTagField)) return fail(inkfin::kExitInvalidFile, path, "the file has no FELD section (bake with --field)");
        json positions = json::array(), directions = json::array(), principal = json::array();
        json k1 = json::array(), k2 = json::array();
        for (size_t i = 0; i < view.field.size; ++i) {
            const emesh::FieldSample& f = view.field[i];
            positions.push_back(vec3(view.vertices[i].position));  // open() checked FELD.count == VERT.count
            directions.push_back(vec3(f.direction));
            principal.push_back(vec3(f.principal));
            k1.push_back(f.k1);
            k2.push_back(f.k2);
        }
        out = {{"positions", positions}, {"directions", directions}, {"principal_directions", principal},
               {"k1", k1}, {"k2", k2}};
    } else if (kind == "marks") {
        if (!view.find(emesh::kTagSeeds)) return fail(inkfin::kExitInvalidFile, path, "the file has no SEED section (bake with --marks)");
        json positions = json::array(), ids = json::array(), faces = json::array(), bary = json::array();
        json phases = json::array();
        for (const emesh::Seed& s : view.seeds) {
            const emesh::Triangle& t = view.triangles[s.face];  // open() checked face < TRIS.count
            double p[3] = {0, 0, 0};
            for (int c = 0; c < 3; ++c)
                for (int a = 0; a < 3; ++a) p[a] += double(s.barycentric[c]) * view.vertices[t.v[c]].position[a];
            positions.push_back({p[0], p[1], p[2]});
            ids.push_back(s.id);
            faces.push_back(s.face);
            bary.push_back(vec3(s.barycentric));
            phases.push_back(s.phase);
        }
        out = {{"positions", positions}, {"ids", ids}, {"faces", faces}, {"barycentric", bary}, {"phases", phases}};
    } else if (kind == "smoothed_normals") {
        if (!view.find(emesh::kTagSmoothedNormals))
            return fail(inkfin::kExitInvalidFile, path, "the file has no SNRM section (bake with --simplify)");
        // Level by level, each the drawn vertices' normals (render_vertices' order), decoded.
        const size_t drawn = view.drawn_vertex_count();
        json levels = json::array();
        for (size_t l = 0; l < view.smoothed_levels(); ++l) {
            json normals = json::array();
            for (size_t v = 0; v < drawn; ++v) {
                float n[3];
                emesh::decode_octahedral(view.smoothed_normals[l * drawn + v], n);
                normals.push_back(vec3(n));
            }
            levels.push_back(normals);
        }
        out = {{"levels", levels}};
    } else if (kind == "metadata") {
        if (view.metadata.empty()) return fail(inkfin::kExitInvalidFile, path, "the file has no META section");
        // The format library's strict reader first: it bounds the nesting, which the JSON
        // library would otherwise follow until the stack runs out.
        emesh::JsonValue checked;
        std::string error;
        if (!emesh::parse_json(view.metadata.data, view.metadata.size, checked, error))
            return fail(inkfin::kExitInvalidFile, path, "META does not hold valid JSON: " + error);
        out = json::parse(view.metadata.begin(), view.metadata.end(), nullptr, false);
        if (out.is_discarded()) return fail(inkfin::kExitInvalidFile, path, "META does not hold valid JSON");
    }
    printf("%s\n", out.dump().c_str());
    return inkfin::kExitOk;
}

}  // namespace emesh_tool
