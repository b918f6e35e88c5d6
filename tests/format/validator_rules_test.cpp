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
using format_test::RuleMesh;

namespace {

std::vector<emesh::Error> validate_bytes(const std::vector<uint8_t>& bytes) {
    AlignedBytes a(bytes);
    return emesh::validate(a.data(), a.size);
}

std::string listing(const std::vector<emesh::Error>& problems) {
    std::string out;
    for (const emesh::Error& e : problems) out += std::string("  ") + emesh::error_code_name(e.code) + ": " + e.message + "\n";
    return out;
}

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

TEST(ValidatorRules, EachBrokenRuleGivesOnlyItsOwnCode) {
    for (const RuleCase& c : rule_cases()) {
        const std::vector<uint8_t> bytes = c.make();
        AlignedBytes a(bytes);
        emesh::View view;
        ASSERT_FALSE(emesh::open(a.data(), a.size, view)) << c.name << ": the load path should accept it";
        const auto problems = emesh::validate(a.data(), a.size);
        ASSERT_FALSE(problems.empty()) << c.name << ": went unnoticed";
        for (const emesh::Error& e : problems)
            EXPECT_EQ(e.code, c.code) << c.name << ": expected only " << emesh::error_code_name(c.code) << ", got\n"
                                      << listing(problems);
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
    EXPECT_EQ(rows, int(ErrorCode::seed_bad_id));
    EXPECT_STREQ(emesh::error_code_name(ErrorCode(rows + 1)), "unknown") << "a code SPEC.md does not list";
}
