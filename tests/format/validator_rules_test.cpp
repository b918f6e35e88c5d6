// Every rule of the validator, broken alone: each case takes the valid rule mesh, breaks exactly
// one thing SPEC.md states, writes the file again with every hash recomputed, and expects only
// that rule's code. Also: the code table in SPEC.md is the one the library names.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <cctype>
#include <sstream>

#include "emesh.h"
#include "rule_mesh.h"
#include "sample_files.h"

using emesh::ErrorCode;
using format_test::AlignedBytes;
using format_test::listing;
using format_test::validate_bytes;
using format_test::RuleMesh;

namespace {

// The index of the edge record of the pair (a, b) in a derived edge list.
size_t edge_of(const std::vector<emesh::Edge>& edges, uint32_t a, uint32_t b) {
    for (size_t i = 0; i < edges.size(); ++i)
        if (std::min(edges[i].v0, edges[i].v1) == std::min(a, b) && std::max(edges[i].v0, edges[i].v1) == std::max(a, b))
            return i;
    ADD_FAILURE() << "no edge (" << a << ", " << b << ")";
    return 0;
}

std::vector<uint8_t> with_mesh(const std::function<void(RuleMesh&)>& edit) {
    RuleMesh m = format_test::rule_mesh();
    edit(m);
    return format_test::write_rule_mesh(m);
}
std::vector<uint8_t> with_edges(const std::function<void(std::vector<emesh::Edge>&)>& edit) {
    return with_mesh([&](RuleMesh& m) { m.edit_edges = edit; });
}
std::vector<uint8_t> with_meta(const std::string& meta) {
    return with_mesh([&](RuleMesh& m) { m.meta = meta; });
}
// The 1.2 rule mesh: its normals split flat, then `edit` breaks one thing.
std::vector<uint8_t> with_render(const std::function<void(RuleMesh&)>& edit) {
    return with_mesh([&](RuleMesh& m) {
        format_test::add_flat_render_split(m);
        edit(m);
    });
}
// Render vertices a and b trade places, with their map entries, and the render triangles follow:
// everything stays consistent except RMAP's order when a and b belong to different vertices.
void swap_render_vertices(RuleMesh& m, uint32_t a, uint32_t b) {
    std::swap(m.render_vertices[a], m.render_vertices[b]);
    std::swap(m.render_map[a], m.render_map[b]);
    for (emesh::Triangle& t : m.render_triangles)
        for (uint32_t& v : t.v) v = v == a ? b : v == b ? a : v;
}

emesh::Header header_of(const std::vector<uint8_t>& bytes) {
    emesh::Header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    return h;
}
template <class T>
void put(std::vector<uint8_t>& bytes, size_t offset, T value) {
    std::memcpy(bytes.data() + offset, &value, sizeof value);
}
// A header or table edit of the valid file, then every hash recomputed.
std::vector<uint8_t> with_bytes(const std::function<void(std::vector<uint8_t>&)>& edit) {
    std::vector<uint8_t> bytes = format_test::write_rule_mesh(format_test::rule_mesh());
    edit(bytes);
    format_test::rehash_all(bytes);
    return bytes;
}
size_t entry_offset(const std::vector<uint8_t>& bytes, uint32_t i) {
    const emesh::Header h = header_of(bytes);
    return size_t(h.table_offset + uint64_t(i) * h.entry_size);
}

struct RuleCase {
    const char* name;
    ErrorCode code;
    std::function<std::vector<uint8_t>()> make;
    // A second code the break must give too, for a rule no file can break alone (ok: none).
    ErrorCode also = ErrorCode::ok;
};

std::vector<RuleCase> rule_cases() {
    using E = std::vector<emesh::Edge>;
    return {
        {"header reserved0", ErrorCode::reserved_not_zero,
         [] { return with_bytes([](auto& b) { put(b, offsetof(emesh::Header, reserved0), uint32_t(1)); }); }},
        {"header flags", ErrorCode::reserved_not_zero,
         [] { return with_bytes([](auto& b) { put(b, offsetof(emesh::Header, flags), uint32_t(4)); }); }},
        {"entry flags", ErrorCode::reserved_not_zero,
         [] { return with_bytes([](auto& b) { put(b, entry_offset(b, 1) + offsetof(emesh::SectionEntry, flags), uint32_t(1)); }); }},
        {"entry reserved", ErrorCode::reserved_not_zero,
         [] { return with_bytes([](auto& b) { put(b, entry_offset(b, 2) + offsetof(emesh::SectionEntry, reserved), uint32_t(7)); }); }},
        {"padding byte after the table", ErrorCode::padding_not_zero,
         [] { return with_bytes([](auto& b) { b[4000] = 1; }); }},
        {"minor 0 with FELD and SEED", ErrorCode::wrong_minor,
         [] { return with_bytes([](auto& b) { put(b, offsetof(emesh::Header, minor), uint16_t(0)); }); }},
        {"minor 1 without FELD or SEED", ErrorCode::wrong_minor, [] {
             std::vector<uint8_t> b = with_mesh([](RuleMesh& m) { m.field.clear(), m.seeds.clear(); });
             put(b, offsetof(emesh::Header, minor), uint16_t(1));
             format_test::rehash_all(b);
             return b;
         }},
        {"file size not a page multiple", ErrorCode::file_size_unaligned, [] {
             // Cut the padding after the last payload (SEED, 72 bytes): still zero, but too short.
             std::vector<uint8_t> b = format_test::write_rule_mesh(format_test::rule_mesh());
             const emesh::Header h = header_of(b);
             emesh::SectionEntry last;
             std::memcpy(&last, b.data() + entry_offset(b, h.section_count - 1), sizeof last);
             b.resize(size_t(last.offset + last.size));
             put(b, offsetof(emesh::Header, file_size), uint64_t(b.size()));
             format_test::rehash_all(b);
             return b;
         }},
        {"unprintable tag", ErrorCode::bad_tag, [] {
             static const uint8_t payload[4] = {1, 2, 3, 4};
             return with_mesh([](RuleMesh& m) { m.extra.push_back({emesh::make_tag('X', '\x01', 'Y', 'Z'), 1, 4, payload}); });
         }},
        {"header bounds", ErrorCode::bad_bounds,
         [] { return with_bytes([](auto& b) { put(b, offsetof(emesh::Header, bbox_max) + 4, 3.5f); }); }},
        {"header radius", ErrorCode::bad_bounds,
         [] { return with_bytes([](auto& b) { put(b, offsetof(emesh::Header, radius), 1.0f); }); }},
        {"normal not unit", ErrorCode::bad_normal,
         [] { return with_mesh([](RuleMesh& m) { for (float& c : m.vertices[3].normal) c *= 1.01f; }); }},
        {"vertex no triangle uses", ErrorCode::unused_vertex, [] {
             return with_mesh([](RuleMesh& m) {
                 m.vertices.push_back(m.vertices[0]);
                 m.field.push_back(m.field[0]);
             });
         }},
        {"triangle naming a vertex twice", ErrorCode::degenerate_triangle,
         [] { return with_mesh([](RuleMesh& m) { m.triangles.push_back({{0, 0, 1}}); }); }},
        {"edge with v0 == v1", ErrorCode::degenerate_edge, [] {
             // The first record is (0, 1); (0, 0) keeps the order.
             return with_edges([](E& e) { e[0].v0 = e[0].v1 = 0; });
         }},
        {"edges out of order", ErrorCode::edges_unsorted, [] { return with_edges([](E& e) { std::swap(e[0], e[1]); }); }},
        {"edge record repeated", ErrorCode::duplicate_edge,
         [] { return with_edges([](E& e) { e.insert(e.begin() + 3, e[3]); }); }},
        {"edge record missing", ErrorCode::missing_edge, [] { return with_edges([](E& e) { e.erase(e.begin() + 5); }); }},
        {"edge record of no triangle side", ErrorCode::unused_edge, [] {
             return with_edges([](E& e) {
                 // (0, 7) is the cube's inner diagonal, no triangle's side; inserted in order.
                 const emesh::Edge extra{0, 7, 1, emesh::kNoIndex, 0, emesh::kNoIndex,
                                         emesh::kEdgeBoundary | emesh::kEdgeAlwaysDraw, 1};
                 size_t at = 0;
                 while (at < e.size() && std::min(e[at].v0, e[at].v1) == 0 && std::max(e[at].v0, e[at].v1) < 7) ++at;
                 e.insert(e.begin() + at, extra);
             });
         }},
        {"face_count 0 on a manifold edge", ErrorCode::edge_faces_mismatch,
         [] { return with_edges([](E& e) { e[edge_of(e, 0, 3)].face_count = 0; }); }},
        {"face_count 3 on a manifold edge flagged as non-manifold", ErrorCode::edge_faces_mismatch, [] {
             return with_edges([](E& e) {
                 emesh::Edge& x = e[edge_of(e, 0, 3)];
                 x.face_count = 3;
                 x.flags |= emesh::kEdgeNonManifold | emesh::kEdgeAlwaysDraw;
             });
         }},
        {"f0 and f1 swapped", ErrorCode::edge_faces_mismatch,
         [] { return with_edges([](E& e) { std::swap(e[edge_of(e, 0, 3)].f0, e[edge_of(e, 0, 3)].f1); }); }},
        {"f1 not the second-lowest face of a non-manifold edge", ErrorCode::edge_faces_mismatch,
         [] { return with_edges([](E& e) { e[edge_of(e, 2, 3)].f1 = 12; }); }},
        {"f1 on a boundary edge", ErrorCode::edge_faces_mismatch,
         [] { return with_edges([](E& e) { e[edge_of(e, 3, 8)].f1 = 0, e[edge_of(e, 3, 8)].v3 = 0; }); }},
        {"v2 another vertex", ErrorCode::edge_vertices_mismatch,
         [] { return with_edges([](E& e) { e[edge_of(e, 0, 3)].v2 = 5; }); }},
        {"v3 another vertex", ErrorCode::edge_vertices_mismatch,
         [] { return with_edges([](E& e) { e[edge_of(e, 0, 3)].v3 = 5; }); }},
        {"v3 on a boundary edge", ErrorCode::edge_vertices_mismatch,
         [] { return with_edges([](E& e) { e[edge_of(e, 3, 8)].v3 = 0; }); }},
        {"v0 -> v1 against f0's direction", ErrorCode::edge_vertices_mismatch, [] {
             // Reversed on a boundary edge (no f1 to compare windings with).
             return with_edges([](E& e) { std::swap(e[edge_of(e, 3, 8)].v0, e[edge_of(e, 3, 8)].v1); });
         }},
        {"boundary edge without ALWAYS_DRAW, f1 = v3 = none", ErrorCode::bad_edge_flags,
         [] { return with_edges([](E& e) { e[edge_of(e, 3, 8)].flags &= ~uint32_t(emesh::kEdgeAlwaysDraw); }); }},
        {"non-manifold edge without NONMANIFOLD", ErrorCode::bad_edge_flags,
         [] { return with_edges([](E& e) { e[edge_of(e, 2, 3)].flags &= ~uint32_t(emesh::kEdgeNonManifold); }); }},
        {"ALWAYS_DRAW on a manifold edge", ErrorCode::bad_edge_flags,
         [] { return with_edges([](E& e) { e[edge_of(e, 0, 3)].flags |= emesh::kEdgeAlwaysDraw; }); }},
        {"unknown edge flag bit", ErrorCode::bad_edge_flags,
         [] { return with_edges([](E& e) { e[edge_of(e, 0, 3)].flags |= 1u << 6; }); }},
        {"INCONSISTENT cleared on disagreeing windings", ErrorCode::bad_edge_flags,
         [] { return with_edges([](E& e) { e[edge_of(e, 9, 10)].flags &= ~uint32_t(emesh::kEdgeInconsistent); }); }},
        {"INCONSISTENT on agreeing windings", ErrorCode::bad_edge_flags,
         [] { return with_edges([](E& e) { e[edge_of(e, 0, 3)].flags |= emesh::kEdgeInconsistent; }); }},
        {"CREASE on a boundary edge", ErrorCode::bad_edge_flags,
         [] { return with_edges([](E& e) { e[edge_of(e, 3, 8)].flags |= emesh::kEdgeCrease; }); }},
        {"EVO position", ErrorCode::evo_mismatch,
         [] { return with_mesh([](RuleMesh& m) { m.edit_evos = [](std::vector<emesh::Evo>& v) { v[4].v2[1] += 0.5f; }; }); }},
        {"EVO normal", ErrorCode::evo_mismatch,
         [] { return with_mesh([](RuleMesh& m) { m.edit_evos = [](std::vector<emesh::Evo>& v) { v[7].n1[0] = -v[7].n1[0]; }; }); }},
        {"EVO of an ALWAYS_DRAW edge with v3 its own", ErrorCode::evo_mismatch, [] {
             return with_mesh([](RuleMesh& m) {
                 m.edit_evos = [](std::vector<emesh::Evo>& v) { std::memcpy(v.back().v3, v.back().v0, 12); };
             });
         }},
        {"META {}garbage", ErrorCode::bad_metadata, [] { return with_meta("{}garbage"); }},
        {"META trailing comma", ErrorCode::bad_metadata, [] { return with_meta(R"({"a":1,})"); }},
        {"META unclosed nesting", ErrorCode::bad_metadata, [] { return with_meta(R"({"a":{"b":[1,2})"); }},
        {"META an array", ErrorCode::bad_metadata, [] { return with_meta("[1]"); }},
        {"META two objects", ErrorCode::bad_metadata, [] { return with_meta("{} {}"); }},
        {"META duplicate key", ErrorCode::bad_metadata, [] { return with_meta(R"({"a":1,"a":2})"); }},
        {"META invalid UTF-8", ErrorCode::bad_metadata, [] { return with_meta("{\"a\":\"\xC3\x28\"}"); }},
        {"META empty", ErrorCode::bad_metadata, [] { return with_meta(""); }},
        {"META nested too deep", ErrorCode::bad_metadata,
         [] { return with_meta("{\"a\":" + std::string(100, '[') + std::string(100, ']') + "}"); }},
        {"META source a number", ErrorCode::metadata_type, [] { return with_meta(R"({"source":5})"); }},
        {"META source true", ErrorCode::metadata_type, [] { return with_meta(R"({"source":true})"); }},
        {"META source null", ErrorCode::metadata_type, [] { return with_meta(R"({"source":null})"); }},
        {"META source an array", ErrorCode::metadata_type, [] { return with_meta(R"({"source":["a"]})"); }},
        {"META source an object", ErrorCode::metadata_type, [] { return with_meta(R"({"source":{}})"); }},
        {"META generator a number", ErrorCode::metadata_type, [] { return with_meta(R"({"generator":1})"); }},
        {"META options a string", ErrorCode::metadata_type, [] { return with_meta(R"({"options":"x"})"); }},
        {"META symmetry 3", ErrorCode::metadata_type,
         [] { return with_meta(R"({"options":{"field":{"symmetry":3}}})"); }},
        {"META marks negative", ErrorCode::metadata_type, [] { return with_meta(R"({"options":{"marks":-1}})"); }},
        {"META subdivide fractional", ErrorCode::metadata_type, [] { return with_meta(R"({"options":{"subdivide":1.5}})"); }},
        {"META fix_orientation a number", ErrorCode::metadata_type,
         [] { return with_meta(R"({"options":{"fix_orientation":1}})"); }},
        {"META a stat a string", ErrorCode::metadata_type, [] { return with_meta(R"({"stats":{"vertices":"13"}})"); }},
        {"field direction not unit", ErrorCode::field_not_unit,
         [] { return with_mesh([](RuleMesh& m) { for (float& c : m.field[2].direction) c *= 1.1f; }); }},
        {"field direction along the normal", ErrorCode::field_not_tangent, [] {
             return with_mesh([](RuleMesh& m) { std::memcpy(m.field[1].direction, m.vertices[1].normal, 12); });
         }},
        {"k1 < k2", ErrorCode::curvature_unordered, [] { return with_mesh([](RuleMesh& m) { std::swap(m.field[4].k1, m.field[4].k2); }); }},
        {"field NaN", ErrorCode::non_finite, [] { return with_mesh([](RuleMesh& m) { m.field[0].k1 = NAN; }); }},
        {"vertex position infinite", ErrorCode::non_finite, [] {
             // The EVOs copy it, so they hold it too: both are non_finite.
             return with_mesh([](RuleMesh& m) { m.vertices[5].position[0] = INFINITY; });
         }},
        {"seed barycentrics summing to 0.9", ErrorCode::seed_bad_barycentric,
         [] { return with_mesh([](RuleMesh& m) { m.seeds[1].barycentric[2] = 0.4f; }); }},
        {"seed barycentric negative", ErrorCode::seed_bad_barycentric, [] {
             return with_mesh([](RuleMesh& m) {
                 float* b = m.seeds[2].barycentric;
                 b[0] = 1.25f, b[1] = -0.25f, b[2] = 0;
             });
         }},
        {"seed phase 1", ErrorCode::seed_bad_phase, [] { return with_mesh([](RuleMesh& m) { m.seeds[0].phase = 1.0f; }); }},
        {"seed id repeated", ErrorCode::seed_bad_id, [] { return with_mesh([](RuleMesh& m) { m.seeds[2].id = 2; }); }},
        {"seed id past the count", ErrorCode::seed_bad_id, [] { return with_mesh([](RuleMesh& m) { m.seeds[2].id = 3; }); }},
        {"META crease_min_run a string", ErrorCode::metadata_type,
         [] { return with_meta(R"({"options":{"crease_min_run":"long"}})"); }},
        {"minor 1 with render sections", ErrorCode::wrong_minor, [] {
             std::vector<uint8_t> b = with_render([](RuleMesh&) {});
             put(b, offsetof(emesh::Header, minor), uint16_t(1));
             format_test::rehash_all(b);
             return b;
         }},
        {"minor 2 without render sections", ErrorCode::wrong_minor,
         [] { return with_bytes([](auto& b) { put(b, offsetof(emesh::Header, minor), uint16_t(2)); }); }},
        {"header reserved0 in a 1.2 file", ErrorCode::reserved_not_zero, [] {
             std::vector<uint8_t> b = with_render([](RuleMesh&) {});
             put(b, offsetof(emesh::Header, reserved0), uint32_t(1));
             format_test::rehash_all(b);
             return b;
         }},
        {"CREASE on a boundary edge in a 1.2 file", ErrorCode::bad_edge_flags, [] {
             return with_render([](RuleMesh& m) {
                 m.edit_edges = [](E& e) { e[edge_of(e, 3, 8)].flags |= emesh::kEdgeCrease; };
             });
         }},
        {"render vertex off its welded vertex's position", ErrorCode::render_position_mismatch, [] {
             return with_render([](RuleMesh& m) {
                 float& x = m.render_vertices[4].position[0];
                 x = std::nextafter(x, 2.0f);
             });
         }},
        {"render normal not unit", ErrorCode::bad_normal,
         [] { return with_render([](RuleMesh& m) { for (float& c : m.render_vertices[6].normal) c *= 1.01f; }); }},
        {"render normal NaN", ErrorCode::non_finite,
         [] { return with_render([](RuleMesh& m) { m.render_vertices[5].normal[1] = NAN; }); }},
        {"RMAP out of order", ErrorCode::render_map_unordered, [] {
             // Render vertex 2 is welded vertex 0's last, 3 is vertex 1's first.
             return with_render([](RuleMesh& m) { swap_render_vertices(m, 2, 3); });
         }},
        // Every welded vertex a triangle uses is reached through RTRI, so one without render
        // vertex is either unused (here: a vertex added after the split) or a corner RTRI maps
        // wrongly: the rule never breaks alone.
        {"welded vertex without render vertex", ErrorCode::render_map_uncovered, [] {
             return with_render([](RuleMesh& m) {
                 m.vertices.push_back(m.vertices[0]);
                 m.field.push_back(m.field[0]);
             });
         }, ErrorCode::unused_vertex},
        {"two render vertices of one welded vertex with one normal", ErrorCode::render_redundant_split, [] {
             return with_render([](RuleMesh& m) { std::memcpy(m.render_vertices[1].normal, m.render_vertices[0].normal, 12); });
         }},
        {"render triangle corner of another welded vertex", ErrorCode::render_triangle_mismatch,
         [] { return with_render([](RuleMesh& m) { m.render_triangles[0].v[0] = m.render_triangles[0].v[1]; }); }},
    };
}

}  // namespace

TEST(ValidatorRules, TheRuleMeshIsValid) {
    const std::vector<uint8_t> bytes = format_test::write_rule_mesh(format_test::rule_mesh());
    const auto problems = validate_bytes(bytes);
    EXPECT_TRUE(problems.empty()) << listing(problems);
    // It holds every kind of edge the rules talk about.
    const auto edges = format_test::derive_edges(format_test::rule_mesh().triangles);
    uint32_t all = 0;
    for (const emesh::Edge& e : edges) all |= e.flags;
    EXPECT_EQ(all, emesh::kEdgeBoundary | emesh::kEdgeNonManifold | emesh::kEdgeInconsistent | emesh::kEdgeAlwaysDraw);
}

TEST(ValidatorRules, TheRuleMeshWithRenderVerticesIsValid) {
    RuleMesh m = format_test::rule_mesh();
    format_test::add_flat_render_split(m);
    // Flat: the cube's corners get 3 normals (4 at the fin's edge), the fin's tip 1, the twisted
    // pair's shared edge 2 each (the two triangles face opposite ways) and its tips 1.
    EXPECT_EQ(m.render_vertices.size(), 6u * 3 + 2 * 4 + 1 + 2 * 2 + 2);
    const std::vector<uint8_t> bytes = format_test::write_rule_mesh(m);
    EXPECT_EQ(header_of(bytes).minor, 2);
    const auto problems = validate_bytes(bytes);
    EXPECT_TRUE(problems.empty()) << listing(problems);
}

// The validator checks CREASE only for "has f1" in every minor: it recomputes neither the
// dihedral (1.0, 1.1) nor the bake's hard-edge and run decision (1.2). A CREASE on the flat
// diagonal (0, 3) of a cube face is therefore accepted in both.
TEST(ValidatorRules, CreaseWithASecondFaceIsAcceptedInEveryMinor) {
    auto crease_on_flat_diagonal = [](std::vector<emesh::Edge>& e) { e[edge_of(e, 0, 3)].flags |= emesh::kEdgeCrease; };
    const std::vector<uint8_t> v11 = with_edges(crease_on_flat_diagonal);
    const std::vector<uint8_t> v12 = with_render([&](RuleMesh& m) { m.edit_edges = crease_on_flat_diagonal; });
    EXPECT_EQ(header_of(v11).minor, 1);
    EXPECT_EQ(header_of(v12).minor, 2);
    EXPECT_TRUE(validate_bytes(v11).empty()) << listing(validate_bytes(v11));
    EXPECT_TRUE(validate_bytes(v12).empty()) << listing(validate_bytes(v12));
}

TEST(ValidatorRules, EachBrokenRuleGivesOnlyItsOwnCode) {
    for (const RuleCase& c : rule_cases()) {
        const std::vector<uint8_t> bytes = c.make();
        AlignedBytes a(bytes);
        emesh::View view;
        ASSERT_FALSE(emesh::open(a.data(), a.size, view)) << c.name << ": the load path should accept it";
        const auto problems = emesh::validate(a.data(), a.size);
        ASSERT_FALSE(problems.empty()) << c.name << ": went unnoticed";
        bool seen = false, seen_also = false;
        for (const emesh::Error& e : problems) {
            seen = seen || e.code == c.code;
            seen_also = seen_also || e.code == c.also;
            EXPECT_TRUE(e.code == c.code || e.code == c.also)
                << c.name << ": expected only " << emesh::error_code_name(c.code)
                << (c.also == ErrorCode::ok ? "" : std::string(" and ") + emesh::error_code_name(c.also)) << ", got\n"
                << listing(problems);
        }
        EXPECT_TRUE(seen) << c.name << ": no " << emesh::error_code_name(c.code) << " in\n" << listing(problems);
        EXPECT_TRUE(c.also == ErrorCode::ok || seen_also) << c.name << ": no " << emesh::error_code_name(c.also);
    }
}

// The reviewer's crash: with f1 = v3 = none and no ALWAYS_DRAW, the EVO check read
// vertices[0xFFFFFFFF]. Under ASan (test_format_asan) any such read fails the test.
TEST(ValidatorRules, BoundaryEdgeWithoutAlwaysDrawIsReportedWithoutReadingVertexNone) {
    const std::vector<uint8_t> bytes =
        with_edges([](std::vector<emesh::Edge>& e) { e[edge_of(e, 3, 8)].flags = emesh::kEdgeBoundary; });
    const auto problems = validate_bytes(bytes);
    ASSERT_EQ(problems.size(), 1u) << listing(problems);
    EXPECT_EQ(problems[0].code, ErrorCode::bad_edge_flags);
    EXPECT_NE(problems[0].message.find("ALWAYS_DRAW"), std::string::npos) << problems[0].message;
}

TEST(ValidatorRules, TriangleIndexChangedToAnotherInRangeVertexIsCaught) {
    // Every corner of every triangle moved to every other vertex, hashes recomputed: the EDGE
    // section no longer matches TRIS, whatever the new index.
    const RuleMesh base = format_test::rule_mesh();
    const std::vector<emesh::Edge> edges = format_test::derive_edges(base.triangles);
    for (size_t t = 0; t < base.triangles.size(); ++t)
        for (int c = 0; c < 3; ++c)
            for (uint32_t v = 0; v < base.vertices.size(); ++v) {
                if (v == base.triangles[t].v[c]) continue;
                RuleMesh m = base;
                m.triangles[t].v[c] = v;
                m.edit_edges = [&](std::vector<emesh::Edge>& e) { e = edges; };  // the old EDGE
                const auto problems = validate_bytes(format_test::write_rule_mesh(m));
                EXPECT_FALSE(problems.empty()) << "TRIS[" << t << "].v[" << c << "] = " << v << " went unnoticed";
            }
}

TEST(ValidatorRules, ProblemsNameTheFirstOffenderAndTheCount) {
    const auto problems = validate_bytes(with_edges([](std::vector<emesh::Edge>& e) {
        e[edge_of(e, 0, 3)].face_count = 0;
        e[edge_of(e, 0, 1)].face_count = 0;
    }));
    ASSERT_EQ(problems.size(), 1u) << listing(problems);
    EXPECT_EQ(problems[0].message.rfind("2 edges name other faces than the triangles that use them (first EDGE[", 0), 0u)
        << problems[0].message;
}

TEST(ValidatorRules, LaterMinorsMayUseReservedFields) {
    // A 1.7 file: flags and reserved fields belong to that minor, so this validator accepts them.
    const auto problems = validate_bytes(with_bytes([](auto& b) {
        put(b, offsetof(emesh::Header, minor), uint16_t(7));
        put(b, offsetof(emesh::Header, reserved0), uint32_t(1));
        put(b, entry_offset(b, 1) + offsetof(emesh::SectionEntry, flags), uint32_t(1));
    }));
    EXPECT_TRUE(problems.empty()) << listing(problems);
}

TEST(ValidatorRules, SpecTableListsEveryCodeWithTheLibrarysName) {
    std::ifstream spec(std::string(INKFIN_TESTS_DIR) + "/../format/SPEC.md");
    ASSERT_TRUE(spec) << "format/SPEC.md";
    std::stringstream text;
    text << spec.rdbuf();
    const std::string all = text.str();
    const size_t begin = all.find("| code | name |");
    ASSERT_NE(begin, std::string::npos) << "SPEC.md has no code table";
    const std::string s = all.substr(begin, all.find("\n\n", begin) - begin);
    // Rows "| N | name | meaning |" (std::regex is avoided: GCC 12 warns inside it under ASan).
    int rows = 0, expected = 1;
    std::istringstream lines(s);
    for (std::string line; std::getline(lines, line);) {
        if (line.size() < 3 || line[0] != '|' || !std::isdigit(static_cast<unsigned char>(line[line.find_first_not_of("| ")])))
            continue;
        std::vector<std::string> cells;
        std::istringstream cols(line.substr(1));
        for (std::string cell; std::getline(cols, cell, '|');) {
            const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
            cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
        }
        ASSERT_GE(cells.size(), 2u) << line;
        const int code = std::stoi(cells[0]);
        EXPECT_EQ(code, expected++) << "the table is numbered in order, without gaps";
        EXPECT_EQ(cells[1], emesh::error_code_name(ErrorCode(code))) << "code " << code;
        ++rows;
    }
    EXPECT_EQ(rows, int(ErrorCode::rest_pose_mismatch));  // the last code
    EXPECT_STREQ(emesh::error_code_name(ErrorCode(rows + 1)), "unknown") << "a code SPEC.md does not list";
}
