// gltf_accessor_test.cpp — accessors as KHR_mesh_quantization, interleaving and sparse storage
// allow them, and every accessor, bufferView and index that does not match the bytes there.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "gltf_test_support.h"

namespace gltf_test {
namespace {

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125, kFloat = 5126;

using Build = std::function<Json(BufferBuilder& buffer, Json& doc)>;

// One node showing mesh 0, whose one primitive `build` returns after filling the buffer (and
// editing the document, if it needs to).
Json document_with(const Build& build) {
    Json doc = {{"asset", {{"version", "2.0"}}}, {"nodes", Json::array({{{"mesh", 0}}})}};
    BufferBuilder buffer(doc);
    const Json primitive = build(buffer, doc);
    doc["meshes"] = Json::array({{{"primitives", Json::array({primitive})}}});
    buffer.finish_embedded();
    return doc;
}

Json positions_only(int accessor) { return {{"attributes", {{"POSITION", accessor}}}}; }

// Makes accessor `accessor` sparse: elements `targets` replaced by `values` (VEC3 floats).
void add_sparse(BufferBuilder& buffer, Json& doc, int accessor,
                const std::vector<uint32_t>& targets, const std::vector<float>& values) {
    const int indices = buffer.add_view(raw_u16(targets));
    const int value_view = buffer.add_view(raw_floats(values));
    doc["accessors"][size_t(accessor)]["sparse"] = {
        {"count", targets.size()},
        {"indices", {{"bufferView", indices}, {"componentType", kUnsignedShort}}},
        {"values", {{"bufferView", value_view}}}};
}

std::string bytes_of(std::initializer_list<int> values) {
    std::string out;
    for (int v : values) out += char(v & 0xFF);
    return out;
}

void expect_point(const Vec3f& actual, Vec3f expected, float tolerance = 1e-6f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(GltfAccessors, QuantizedPositionsAndNormals) {
    TempDir dir;
    const Json doc = document_with([](BufferBuilder& buffer, Json&) {
        // UNSIGNED_SHORT normalized VEC3, padded to 8 bytes per element as the extension asks.
        std::string positions = raw_u16({0, 0, 0, 0, 65535, 0, 0, 0, 0, 32768, 65535, 0});
        const int position = buffer.add_accessor(buffer.add_view(positions, 8), kUnsignedShort, 3,
                                                 "VEC3", 0, /*normalized=*/true);
        // BYTE normalized VEC3 normals, 4 bytes apart: -128 clamps to -1 like -127.
        const int normal = buffer.add_accessor(
            buffer.add_view(bytes_of({0, 0, 127, 0, -128, 0, 0, 0, 0, -127, 0, 0}), 4), kByte, 3,
            "VEC3", 0, true);
        return Json{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}};
    });
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    ASSERT_EQ(result.soup.positions.size(), 3u);
    expect_point(result.soup.positions[0], {0, 0, 0});
    expect_point(result.soup.positions[1], {1, 0, 0});
    expect_point(result.soup.positions[2], {0, 32768 / 65535.0f, 1});
    ASSERT_EQ(result.soup.normals.size(), 3u);
    expect_point(result.soup.normals[0], {0, 0, 1});
    expect_point(result.soup.normals[1], {-1, 0, 0});
    expect_point(result.soup.normals[2], {0, -1, 0});
}

TEST(GltfAccessors, UnnormalizedIntegersKeepTheirValues) {
    TempDir dir;
    const Json doc = document_with([](BufferBuilder& buffer, Json&) {
        const int position = buffer.add_accessor(
            buffer.add_view(bytes_of({200, 0, 0, 0, 0, 7, 0, 0, 0, 0, 255, 0}), 4), kUnsignedByte,
            3, "VEC3");
        return positions_only(position);
    });
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    expect_point(result.soup.positions[0], {200, 0, 0});
    expect_point(result.soup.positions[1], {0, 7, 0});
    expect_point(result.soup.positions[2], {0, 0, 255});

    const Json shorts = document_with([](BufferBuilder& buffer, Json&) {
        const int position = buffer.add_accessor(
            buffer.add_view(raw_u16({65535, 0, 0, 0, 0, 32767, 0, 0, 0, 0, 1, 0}), 8), kShort, 3,
            "VEC3");
        return positions_only(position);
    });
    const Imported signed_result = import_document(dir, shorts);
    ASSERT_FALSE(signed_result.error) << signed_result.error.message;
    expect_point(signed_result.soup.positions[0], {-1, 0, 0});
    expect_point(signed_result.soup.positions[1], {0, 32767, 0});
}

TEST(GltfAccessors, InterleavedPositionsAndNormalsWithByteStride) {
    TempDir dir;
    const Json doc = document_with([](BufferBuilder& buffer, Json&) {
        // position xyz, normal xyz, per vertex: 24 bytes apart.
        const int view = buffer.add_view(raw_floats({0, 0, 0, 0, 0, 1,  //
                                                     2, 0, 0, 0, 0, 1,  //
                                                     0, 3, 0, 0, 0, 1}),
                                         24);
        const int position = buffer.add_accessor(view, kFloat, 3, "VEC3");
        const int normal = buffer.add_accessor(view, kFloat, 3, "VEC3", 12);
        return Json{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}};
    });
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    expect_point(result.soup.positions[1], {2, 0, 0});
    expect_point(result.soup.positions[2], {0, 3, 0});
    for (const Vec3f& n : result.soup.normals) expect_point(n, {0, 0, 1});
}

TEST(GltfAccessors, SparseAccessorsReplaceTheirElements) {
    TempDir dir;
    const Json doc = document_with([](BufferBuilder& buffer, Json& doc) {
        const int position = buffer.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
        add_sparse(buffer, doc, position, {2}, {0, 5, 0});
        return positions_only(position);
    });
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    expect_point(result.soup.positions[1], {1, 0, 0});
    expect_point(result.soup.positions[2], {0, 5, 0});

    // Without a bufferView the base is zeros.
    const Json zeros = document_with([](BufferBuilder& buffer, Json& doc) {
        const int position = buffer.add_accessor(-1, kFloat, 3, "VEC3");
        add_sparse(buffer, doc, position, {0, 2}, {4, 0, 0, 0, 0, 6});
        return positions_only(position);
    });
    const Imported sparse_only = import_document(dir, zeros);
    ASSERT_FALSE(sparse_only.error) << sparse_only.error.message;
    expect_point(sparse_only.soup.positions[0], {4, 0, 0});
    expect_point(sparse_only.soup.positions[1], {0, 0, 0});
    expect_point(sparse_only.soup.positions[2], {0, 0, 6});
}

struct BadAccessor {
    const char* name;
    Build build;
    const char* message;
};

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

TEST(GltfAccessors, AccessorsThatDoNotMatchTheirBytesAreCleanErrors) {
    const BadAccessor cases[] = {
        {"POSITION of type VEC2",
         [](BufferBuilder& b, Json&) {
             return positions_only(
                 b.add_accessor(b.add_view(raw_floats({0, 0, 1, 0, 0, 1})), kFloat, 3, "VEC2"));
         },
         "mesh 0 primitive 0: POSITION accessor 0: type VEC2, VEC3 expected"},
        {"POSITION of UNSIGNED_INT",
         [](BufferBuilder& b, Json&) {
             return positions_only(b.add_accessor(b.add_view(raw_u32({0, 0, 0, 1, 0, 0, 0, 1, 0})),
                                                  kUnsignedInt, 3, "VEC3"));
         },
         "mesh 0 primitive 0: POSITION accessor 0: component type UNSIGNED_INT is not allowed for "
         "a "
         "VEC3 attribute"},
        {"POSITION of component type 5130",
         [](BufferBuilder& b, Json&) {
             return positions_only(
                 b.add_accessor(b.add_view(std::string(72, '\0')), 5130, 3, "VEC3"));
         },
         "mesh 0 primitive 0: POSITION accessor 0: component type 5130 is not allowed for a VEC3 "
         "attribute"},
        {"FLOAT indices",
         [](BufferBuilder& b, Json&) {
             Json primitive = positions_only(b.add_vec3(kTriangle));
             primitive["indices"] =
                 b.add_accessor(b.add_view(raw_floats({0, 1, 2})), kFloat, 3, "SCALAR");
             return primitive;
         },
         "mesh 0 primitive 0: indices accessor 1: component type FLOAT is not allowed for indices"},
        {"count beyond the bufferView",
         [](BufferBuilder& b, Json&) {
             return positions_only(
                 b.add_accessor(b.add_view(raw_floats(kTriangle)), kFloat, 4, "VEC3"));
         },
         "mesh 0 primitive 0: POSITION accessor 0: 4 elements of 12 bytes, 12 apart from byte 0, "
         "need 48 bytes; bufferView 0 has 36"},
        {"byteOffset beyond the bufferView",
         [](BufferBuilder& b, Json&) {
             return positions_only(
                 b.add_accessor(b.add_view(raw_floats(kTriangle)), kFloat, 3, "VEC3", 4));
         },
         "mesh 0 primitive 0: POSITION accessor 0: 3 elements of 12 bytes, 12 apart from byte 4, "
         "need 40 bytes; bufferView 0 has 36"},
        {"count that would overflow a size computation",
         [](BufferBuilder& b, Json&) {
             return positions_only(b.add_accessor(b.add_view(raw_floats(kTriangle)), kFloat,
                                                  size_t(1) << 62, "VEC3"));
         },
         "mesh 0 primitive 0: POSITION accessor 0: 4611686018427387904 elements of 12 bytes, 12 "
         "apart "
         "from byte 0, need more than 10^18 bytes; bufferView 0 has 36"},
        {"bufferView outside its buffer",
         [](BufferBuilder& b, Json& doc) {
             const int position = b.add_vec3(kTriangle);
             doc["bufferViews"][0]["byteOffset"] = 8;
             return positions_only(position);
         },
         "mesh 0 primitive 0: POSITION accessor 0: bufferView 0 (36 bytes from byte 8) lies "
         "outside "
         "buffer 0 (36 bytes)"},
        {"bufferView index out of range",
         [](BufferBuilder& b, Json& doc) {
             const int position = b.add_vec3(kTriangle);
             doc["accessors"][0]["bufferView"] = 7;
             return positions_only(position);
         },
         "mesh 0 primitive 0: POSITION accessor 0: bufferView 7 out of range (1 bufferView)"},
        {"accessor index out of range",
         [](BufferBuilder& b, Json&) {
             b.add_vec3(kTriangle);
             return positions_only(9);
         },
         "mesh 0 primitive 0: POSITION: accessor 9 out of range (1 accessor)"},
        {"byteStride smaller than an element",
         [](BufferBuilder& b, Json&) {
             return positions_only(
                 b.add_accessor(b.add_view(raw_floats(kTriangle), 4), kFloat, 3, "VEC3"));
         },
         "mesh 0 primitive 0: POSITION accessor 0: bufferView 0 has byteStride 4, less than the "
         "12-byte element"},
        {"fewer normals than positions",
         [](BufferBuilder& b, Json&) {
             const int position = b.add_vec3(kTriangle);
             const int normal = b.add_vec3({0, 0, 1, 0, 0, 1});
             return Json{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}};
         },
         "mesh 0 primitive 0: NORMAL has 2 elements, POSITION has 3"},
        {"accessor without bufferView and a huge count",
         [](BufferBuilder& b, Json&) {
             return positions_only(b.add_accessor(-1, kFloat, size_t(1) << 30, "VEC3"));
         },
         "mesh 0 primitive 0: POSITION accessor 0 has no bufferView, and its count 1073741824 is "
         "more than the 16777216 such an accessor may have"},
        {"index out of range",
         [](BufferBuilder& b, Json&) {
             Json primitive = positions_only(b.add_vec3(kTriangle));
             primitive["indices"] = b.add_indices({0, 1, 3}, kUnsignedShort);
             return primitive;
         },
         "mesh 0 primitive 0: index 3 out of range (3 positions), element 2 of indices accessor 1"},
        {"sparse index out of range",
         [](BufferBuilder& b, Json& doc) {
             const int position = b.add_vec3(kTriangle);
             add_sparse(b, doc, position, {7}, {0, 0, 0});
             return positions_only(position);
         },
         "mesh 0 primitive 0: POSITION accessor 0 (sparse): index 7 out of range (3 elements)"},
        {"sparse count beyond the accessor's",
         [](BufferBuilder& b, Json& doc) {
             const int position = b.add_vec3(kTriangle);
             add_sparse(b, doc, position, {0, 1, 2, 0}, std::vector<float>(12, 0.0f));
             return positions_only(position);
         },
         "mesh 0 primitive 0: POSITION accessor 0 (sparse): count 4 is not within the accessor's "
         "3"},
        {"sparse values beyond their bufferView",
         [](BufferBuilder& b, Json& doc) {
             const int position = b.add_vec3(kTriangle);
             add_sparse(b, doc, position, {1}, {0});
             return positions_only(position);
         },
         "mesh 0 primitive 0: POSITION accessor 0 (sparse) values: 1 element of 12 bytes, 12 apart "
         "from byte 0, need 12 bytes; bufferView 2 has 4"},
    };
    TempDir dir;
    for (const BadAccessor& c : cases) {
        SCOPED_TRACE(c.name);
        const Imported result = import_document(dir, document_with(c.build));
        EXPECT_EQ(result.error.kind, ImportError::invalid);
        EXPECT_EQ(result.error.message, c.message);
        EXPECT_EQ(result.soup.positions.size(), 0u);
    }
}

TEST(GltfAccessors, AccessorWithoutBufferViewReadsAsZeros) {
    TempDir dir;
    const Json doc = document_with([](BufferBuilder& b, Json&) {
        return positions_only(b.add_accessor(-1, kFloat, 3, "VEC3"));
    });
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    ASSERT_EQ(result.soup.positions.size(), 3u);
    for (const Vec3f& p : result.soup.positions) expect_point(p, {0, 0, 0});
}

TEST(GltfAccessors, IndexComponentTypes) {
    TempDir dir;
    for (int type : {kUnsignedByte, kUnsignedShort, kUnsignedInt}) {
        SCOPED_TRACE(type);
        const Json doc = document_with([type](BufferBuilder& b, Json&) {
            Json primitive = positions_only(b.add_vec3(kTriangle));
            primitive["indices"] = b.add_indices({2, 1, 0}, type);
            return primitive;
        });
        const Imported result = import_document(dir, doc);
        ASSERT_FALSE(result.error) << result.error.message;
        ASSERT_EQ(result.soup.corner_position.size(), 3u);
        EXPECT_EQ(result.soup.corner_position[0], 2u);
        EXPECT_EQ(result.soup.corner_position[1], 1u);
        EXPECT_EQ(result.soup.corner_position[2], 0u);
    }
}

TEST(GltfAccessors, NonFiniteValuesAreKeptAsRead) {
    TempDir dir;
    const float inf = INFINITY, nan = NAN;
    const Json doc = document_with([&](BufferBuilder& b, Json&) {
        const int position = b.add_vec3({inf, 0, 0, 1, nan, 0, 0, 1, -inf});
        const int normal = b.add_vec3({nan, nan, nan, 0, 0, 0, 0, 0, 1});
        return Json{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}};
    });
    const Imported result = import_document(dir, doc);
    ASSERT_FALSE(result.error) << result.error.message;
    EXPECT_EQ(result.soup.positions[0].x, inf);
    EXPECT_TRUE(std::isnan(result.soup.positions[1].y));
    EXPECT_EQ(result.soup.positions[2].z, -inf);
    EXPECT_TRUE(std::isnan(result.soup.normals[0].x));
    expect_point(result.soup.normals[1], {0, 0, 0});  // a zero normal stays zero
}

}  // namespace
}  // namespace gltf_test
