// The 1.1 sections FELD (per-vertex curvature and field) and SEED (mark seeds): what the reader
// refuses on the load path, what the validator names, and the minor version they stamp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "emesh.h"
#include "sample_files.h"

using format_test::AlignedBytes;
using format_test::open_bytes;
using format_test::validate_bytes;

namespace {

// The cube sample's vertex normals, read back from its own file.
std::vector<emesh::Vertex> cube_vertices() {
    AlignedBytes bytes(format_test::cube_file());
    emesh::View view;
    EXPECT_FALSE(emesh::open(bytes.data(), bytes.size, view));
    return {view.vertices.begin(), view.vertices.end()};
}

// A valid field for the cube: direction = normalize(n x X), principal = n x direction.
std::vector<emesh::FieldSample> cube_field() {
    std::vector<emesh::FieldSample> out;
    for (const emesh::Vertex& v : cube_vertices()) {
        const float* n = v.normal;
        float d[3] = {0, n[2], -n[1]};
        const float l = std::sqrt(d[1] * d[1] + d[2] * d[2]);
        d[1] /= l, d[2] /= l;
        emesh::FieldSample f;
        std::memcpy(f.direction, d, 12);
        f.principal[0] = n[1] * d[2] - n[2] * d[1];
        f.principal[1] = n[2] * d[0] - n[0] * d[2];
        f.principal[2] = n[0] * d[1] - n[1] * d[0];
        f.k1 = 1.0f;
        f.k2 = 0.5f;
        out.push_back(f);
    }
    return out;
}

std::vector<emesh::Seed> three_seeds() {
    return {{0, 2, {1, 0, 0}, 0.25f}, {11, 0, {0.25f, 0.25f, 0.5f}, 0.0f}, {5, 1, {0.5f, 0.5f, 0}, 0.75f}};
}

std::vector<uint8_t> cube_with(const std::vector<emesh::FieldSample>& field, const std::vector<emesh::Seed>& seeds) {
    std::vector<emesh::SectionSource> extra;
    if (!field.empty()) extra.push_back({emesh::kTagField, sizeof(emesh::FieldSample), field.size(), field.data()});
    if (!seeds.empty()) extra.push_back({emesh::kTagSeeds, sizeof(emesh::Seed), seeds.size(), seeds.data()});
    return format_test::cube_file_with(extra);
}

bool has_problem(const std::vector<emesh::Error>& problems, emesh::ErrorCode code, const std::string& part) {
    for (const emesh::Error& e : problems)
        if (e.code == code && e.message.find(part) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(SurfaceSections, FieldAndSeedsReadValidateAndMakeTheFile11) {
    const std::vector<uint8_t> bytes = cube_with(cube_field(), three_seeds());
    AlignedBytes a(bytes);
    emesh::View view;
    ASSERT_FALSE(emesh::open(a.data(), a.size, view));
    EXPECT_EQ(view.header->minor, 1);
    EXPECT_EQ(view.field.size, 8u);
    EXPECT_EQ(view.seeds.size, 3u);
    EXPECT_EQ(view.seeds[1].face, 11u);
    EXPECT_TRUE(emesh::is_known_tag(emesh::kTagField));
    EXPECT_TRUE(emesh::is_known_tag(emesh::kTagSeeds));
    const std::vector<emesh::Error> problems = emesh::validate(a.data(), a.size);
    EXPECT_TRUE(problems.empty()) << problems.front().message;
}

TEST(SurfaceSections, WithoutThemTheWriterStillWrites10) {
    AlignedBytes a(format_test::cube_file());
    EXPECT_EQ(reinterpret_cast<const emesh::Header*>(a.data())->minor, 0);
}

TEST(SurfaceSections, FieldCountMustEqualVertexCount) {
    std::vector<emesh::FieldSample> field = cube_field();
    field.pop_back();
    const emesh::Error e = open_bytes(cube_with(field, {}));
    EXPECT_EQ(e.code, emesh::ErrorCode::size_mismatch);
    EXPECT_EQ(e.message, "FELD has 7 entries, VERT has 8 (one sample per vertex)");
}

TEST(SurfaceSections, FieldWithAnotherStrideIsRefused) {
    const std::vector<emesh::FieldSample> field = cube_field();
    const std::vector<uint8_t> bytes =
        format_test::cube_file_with({{emesh::kTagField, 16, field.size() * 2, field.data()}});
    EXPECT_EQ(open_bytes(bytes).code, emesh::ErrorCode::bad_stride);
}

TEST(SurfaceSections, SeedOnAMissingTriangleIsRefusedOnTheLoadPath) {
    std::vector<emesh::Seed> seeds = three_seeds();
    seeds[1].face = 12;  // the cube has 12 triangles
    const emesh::Error e = open_bytes(cube_with({}, seeds));
    EXPECT_EQ(e.code, emesh::ErrorCode::index_out_of_range);
    EXPECT_EQ(e.message, "SEED[1].face = 12, only 12 triangles");
}

TEST(SurfaceSections, ValidatorNamesBadFieldValues) {
    std::vector<emesh::FieldSample> field = cube_field();
    field[1].direction[0] += 0.5f;  // neither unit nor tangent
    field[3].k1 = NAN;
    field[4].k2 = 2.0f;  // above k1
    const std::vector<emesh::Error> problems = validate_bytes(cube_with(field, {}));
    EXPECT_TRUE(has_problem(problems, emesh::ErrorCode::field_not_unit, "not unit length (first FELD[1])"));
    EXPECT_TRUE(has_problem(problems, emesh::ErrorCode::field_not_tangent, "not tangent to the vertex normal (first FELD[1])"));
    EXPECT_TRUE(has_problem(problems, emesh::ErrorCode::non_finite, "1 field samples hold NaN or infinity (first FELD[3])"));
    EXPECT_TRUE(has_problem(problems, emesh::ErrorCode::curvature_unordered, "k1 < k2 (first FELD[4])"));
    EXPECT_FALSE(open_bytes(cube_with(field, {})));  // values are the validator's job, not the load path's
}

TEST(SurfaceSections, ValidatorNamesBadSeeds) {
    std::vector<emesh::Seed> seeds = three_seeds();
    seeds[0].barycentric[0] = -0.1f;  // negative
    seeds[2].barycentric[2] = 0.1f;   // sums to 1.1
    seeds[1].phase = 1.0f;            // [0, 1) excludes 1
    seeds[2].id = 2;                  // repeats seed 0's id
    const std::vector<emesh::Error> problems = validate_bytes(cube_with({}, seeds));
    EXPECT_TRUE(has_problem(problems, emesh::ErrorCode::seed_bad_barycentric, "2 seeds have barycentric coordinates"));
    EXPECT_TRUE(has_problem(problems, emesh::ErrorCode::seed_bad_phase, "phase outside [0, 1) (first SEED[1])"));
    EXPECT_TRUE(has_problem(problems, emesh::ErrorCode::seed_bad_id, "id that repeats or is not below the seed count 3 (first SEED[2])"));
}
