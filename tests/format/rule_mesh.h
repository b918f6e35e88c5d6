// rule_mesh.h — a small mesh with every kind of edge (manifold, boundary, non-manifold,
// inconsistently wound) and every section (FELD, SEED, META), kept as arrays so a validator test
// can break one rule and write the file again with every hash recomputed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "emesh.h"

namespace format_test {

struct RuleMesh {
    std::vector<emesh::Vertex> vertices;
    std::vector<emesh::Triangle> triangles;
    std::vector<emesh::FieldSample> field;
    std::vector<emesh::Seed> seeds;
    std::string meta;
    // The 1.2 render sections, written through WriteInput's render spans when not empty (the
    // valid mesh has none: add_flat_render_split() makes them).
    std::vector<emesh::Vertex> render_vertices;
    std::vector<uint32_t> render_map;
    std::vector<emesh::Triangle> render_triangles;
    std::vector<emesh::SectionSource> extra;  // more sections, appended as given

    // Hooks between the derivation steps, so a test can break EDGE or EVOS and keep the rest
    // of the file consistent with what it broke (EVOs follow the edited edges).
    std::function<void(std::vector<emesh::Edge>&)> edit_edges;
    std::function<void(std::vector<emesh::Evo>&)> edit_evos;
};

// The valid mesh: a closed cube (8 vertices, 12 triangles), a fin triangle on one cube edge
// (making it non-manifold, with two boundary edges), and two triangles that share an edge with
// disagreeing windings. A unit tangent field, three seeds, and META as inkbake writes it.
RuleMesh rule_mesh();

// Flat-shaded render sections for the mesh as it is: every triangle's corners get its face
// normal, render vertices of one welded vertex that would get the same normal bits are one, and
// they are numbered welded vertex by welded vertex (each one's in the order its triangles first
// reach it). A vertex no triangle uses gets one render vertex with its own normal.
void add_flat_render_split(RuleMesh& mesh);

// EDGE as SPEC.md defines it from TRIS, computed here on its own (a map from vertex pairs to the
// triangle sides on them, in triangle order): the reference the validator is tested against.
// A triangle that names a vertex twice has no sides.
std::vector<emesh::Edge> derive_edges(const std::vector<emesh::Triangle>& triangles);
// EVOs from the vertices each edge names (v3 = v2 on ALWAYS_DRAW edges; zeros for a none).
std::vector<emesh::Evo> derive_evos(const std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Edge>& edges);

// The file: edges and EVOs derived (through the hooks), bounds computed, every hash right.
std::vector<uint8_t> write_rule_mesh(const RuleMesh& mesh);

// After a test edits header or table bytes: every section hash and the table hash recomputed
// (entries and the table must lie inside the bytes).
void rehash_all(std::vector<uint8_t>& bytes);

}  // namespace format_test
