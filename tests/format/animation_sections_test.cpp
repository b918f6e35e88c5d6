// animation_sections_test.cpp — format 1.4's animation sections: a tiny skinned, morphing,
// animated cube built by hand (its bind pose solved here from the rest pose with this test's own
// matrix code), which opens, validates clean and fills the View; then one broken file per rule
// of the reader and the validator, each giving its code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rule_mesh.h"
#include "sample_files.h"

namespace {

using emesh::ErrorCode;
using format_test::listing;

// --- Matrix helpers of this test (double, column-major 4x4 and plain 3x3).
struct M4 {
    double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};
M4 mul(const M4& a, const M4& b) {
    M4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            r.m[c * 4 + row] = 0;
            for (int k = 0; k < 4; ++k) r.m[c * 4 + row] += a.m[k * 4 + row] * b.m[c * 4 + k];
        }
    return r;
}
M4 translate(double x, double y, double z) {
    M4 r;
    r.m[12] = x, r.m[13] = y, r.m[14] = z;
    return r;
}
M4 rotate_y(double radians) {
    M4 r;
    r.m[0] = std::cos(radians), r.m[2] = -std::sin(radians), r.m[8] = std::sin(radians), r.m[10] = std::cos(radians);
    return r;
}
// The inverse of a rotation followed by a translation.
M4 rigid_inverse(const M4& a) {
    M4 r;
    for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 3; ++row) r.m[c * 4 + row] = a.m[row * 4 + c];
    for (int row = 0; row < 3; ++row) r.m[12 + row] = -(r.m[row] * a.m[12] + r.m[4 + row] * a.m[13] + r.m[8 + row] * a.m[14]);
    return r;
}
// Solves the 3x3 linear part of `a` times x = y (Cramer's rule).
void solve3(const M4& a, const double y[3], double x[3]) {
    auto e = [&](int row, int col) { return a.m[col * 4 + row]; };
    const double det = e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0)) +
                       e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0));
    for (int k = 0; k < 3; ++k) {
        double cols[3][3];
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col) cols[row][col] = col == k ? y[row] : e(row, col);
        x[k] = (cols[0][0] * (cols[1][1] * cols[2][2] - cols[1][2] * cols[2][1]) -
                cols[0][1] * (cols[1][0] * cols[2][2] - cols[1][2] * cols[2][0]) +
                cols[0][2] * (cols[1][0] * cols[2][1] - cols[1][1] * cols[2][0])) /
               det;
    }
}
void to_float(const M4& a, float out[16]) {
    for (int i = 0; i < 16; ++i) out[i] = float(a.m[i]);
}

// The animated cube. Rest pose: the cube of sample_files (VERT), or its split (RVTX).
//   node 0: root at (0, 2, 0), turned 90 degrees about Y; node 1: its child, 1 along its X.
//   joint 0: node 0 with the identity inverse bind matrix (so it moves and turns its vertices);
//   joint 1: node 1 with its node's inverse (so at rest it leaves them where they are).
//   Vertices at x < 0 follow joint 0 fully, those at x > 0 half and half (a blend that is no
//   rotation, which tests the normals' cofactor rule). One morph target on node 1 (default weight
//   0.5) moves vertex 7 by (0, 0, 0.2). One clip, "wave": node 1's rotation (LINEAR, 0 to 1 s)
//   and its weights (STEP, 0 and 0.5 s).
struct AnimatedCube {
    std::vector<emesh::Node> nodes;
    std::vector<emesh::Joint> joints;
    std::vector<emesh::Influence> skin;  // K = 2 per vertex
    uint32_t influences = 2;
    std::vector<emesh::Vertex> bind;
    std::vector<emesh::Vec3> render_bind;  // with split
    std::vector<emesh::MorphTarget> targets;
    std::vector<emesh::Vertex> deltas;
    std::vector<emesh::Vec3> render_deltas;  // with split
    std::vector<emesh::Clip> clips;
    std::vector<emesh::Channel> channels;
    std::vector<emesh::Sampler> samplers;
    std::vector<float> keys;
    std::string meta = R"({"generator":"format_test","clips":["wave"]})";
    bool split = false;
    std::vector<emesh::SectionSource> extra;
    std::vector<uint32_t> omit;  // tags left out

    emesh::WriteInput input() const {
        emesh::WriteInput in = split ? format_test::split_cube_input() : format_test::cube_input();
        for (emesh::SectionSource& s : in.sections)
            if (s.tag == emesh::kTagMetadata) s.data = meta.data(), s.count = meta.size();
        auto add = [&](uint32_t tag, uint32_t stride, uint64_t count, const void* data) {
            for (uint32_t o : omit)
                if (o == tag) return;
            in.sections.push_back({tag, stride, count, data});
        };
        add(emesh::kTagNodes, sizeof(emesh::Node), nodes.size(), nodes.data());
        add(emesh::kTagJoints, sizeof(emesh::Joint), joints.size(), joints.data());
        add(emesh::kTagSkin, 8 * influences, skin.size() / influences, skin.data());
        add(emesh::kTagBind, sizeof(emesh::Vertex), bind.size(), bind.data());
        if (split) add(emesh::kTagRenderBind, sizeof(emesh::Vec3), render_bind.size(), render_bind.data());
        add(emesh::kTagMorphTargets, sizeof(emesh::MorphTarget), targets.size(), targets.data());
        add(emesh::kTagMorphDeltas, sizeof(emesh::Vertex), deltas.size(), deltas.data());
        if (split) add(emesh::kTagRenderMorphDeltas, sizeof(emesh::Vec3), render_deltas.size(), render_deltas.data());
        add(emesh::kTagClips, sizeof(emesh::Clip), clips.size(), clips.data());
        add(emesh::kTagChannels, sizeof(emesh::Channel), channels.size(), channels.data());
        add(emesh::kTagSamplers, sizeof(emesh::Sampler), samplers.size(), samplers.data());
        add(emesh::kTagKeys, sizeof(float), keys.size(), keys.data());
        in.sections.insert(in.sections.end(), extra.begin(), extra.end());
        return in;
    }
    std::vector<uint8_t> bytes() const { return emesh::serialize(input()); }
};

AnimatedCube animated_cube(bool split = false) {
    AnimatedCube a;
    a.split = split;
    const double quarter = std::acos(-1.0) / 2;
    const float s = float(std::sqrt(0.5));
    a.nodes.push_back({emesh::kNoIndex, {0, 2, 0}, {0, s, 0, s}, {1, 1, 1}, 0});
    a.nodes.push_back({0, {1, 0, 0}, {0, 0, 0, 1}, {1, 1, 1}, 0});
    const M4 g0 = mul(translate(0, 2, 0), rotate_y(quarter)), g1 = mul(g0, translate(1, 0, 0));
    emesh::Joint j0{0, {}}, j1{1, {}};
    to_float(M4(), j0.inverse_bind);
    to_float(rigid_inverse(g1), j1.inverse_bind);
    a.joints = {j0, j1};
    const M4 s0 = g0;  // G(node 0) * identity
    M4 s1;             // G(node 1) * its inverse: the identity
    for (int k = 0; k < 16; ++k) s1.m[k] = mul(g1, rigid_inverse(g1)).m[k];
    a.targets.push_back({0.5f, 1, 0});
    const emesh::WriteInput cube = format_test::cube_input();
    const emesh::Vertex* rest = static_cast<const emesh::Vertex*>(cube.sections[0].data);
    a.deltas.assign(8, emesh::Vertex{});
    a.deltas[7].position[2] = 0.2f;
    for (uint32_t v = 0; v < 8; ++v) {
        const bool blended = rest[v].position[0] > 0;
        M4 m = s0;
        if (blended) {
            a.skin.push_back({0, 0.5f});
            a.skin.push_back({1, 0.5f});
            for (int k = 0; k < 16; ++k) m.m[k] = 0.5 * s0.m[k] + 0.5 * s1.m[k];
        } else {
            a.skin.push_back({0, 1.0f});
            a.skin.push_back({0, 0.0f});
        }
        // b = M^-1 (rest - translation) - 0.5 delta; nb = M^T n normalized (cof(M)^-1 is M^T / det).
        double y[3], b[3], nb[3], len = 0;
        for (int k = 0; k < 3; ++k) y[k] = rest[v].position[k] - m.m[12 + k];
        solve3(m, y, b);
        for (int k = 0; k < 3; ++k) {
            nb[k] = 0;
            for (int row = 0; row < 3; ++row) nb[k] += m.m[k * 4 + row] * rest[v].normal[row];
            len += nb[k] * nb[k];
        }
        emesh::Vertex bv{};
        for (int k = 0; k < 3; ++k) {
            bv.position[k] = float(b[k] - 0.5 * a.deltas[v].position[k]);
            bv.normal[k] = float(nb[k] / std::sqrt(len));
        }
        a.bind.push_back(bv);
    }
    if (split) {
        const format_test::SplitCube& sc = format_test::split_cube();
        for (size_t r = 0; r < sc.render_vertices.size(); ++r) {
            const uint32_t v = sc.render_map[r];
            M4 m = s0;
            if (rest[v].position[0] > 0)
                for (int k = 0; k < 16; ++k) m.m[k] = 0.5 * s0.m[k] + 0.5 * s1.m[k];
            double nb[3], len = 0;
            for (int k = 0; k < 3; ++k) {
                nb[k] = 0;
                for (int row = 0; row < 3; ++row) nb[k] += m.m[k * 4 + row] * sc.render_vertices[r].normal[row];
                len += nb[k] * nb[k];
            }
            a.render_bind.push_back({{float(nb[0] / std::sqrt(len)), float(nb[1] / std::sqrt(len)), float(nb[2] / std::sqrt(len))}});
        }
        a.render_deltas.assign(sc.render_vertices.size(), emesh::Vec3{});
    }
    a.keys = {0, 1, 0, 0, 0, 1, 0, s, 0, s,  // sampler 0: rotation, LINEAR
              0, 0.5f, 0, 1};                // sampler 1: weights, STEP
    a.samplers = {{uint32_t(emesh::Interpolation::linear), 2, 0, 4}, {uint32_t(emesh::Interpolation::step), 2, 10, 1}};
    a.channels = {{1, uint32_t(emesh::ChannelPath::rotation), 0, 0}, {1, uint32_t(emesh::ChannelPath::weights), 1, 0}};
    a.clips = {{0, 2, 1.0f, 0}};
    return a;
}

std::vector<emesh::Error> validate_cube(const AnimatedCube& a) { return format_test::validate_bytes(a.bytes()); }

bool has_code(const std::vector<emesh::Error>& problems, ErrorCode code) {
    for (const emesh::Error& e : problems)
        if (e.code == code) return true;
    return false;
}

// The payload of the section `tag` in a written file.
uint8_t* payload_of(std::vector<uint8_t>& bytes, uint32_t tag, emesh::SectionEntry** entry_out = nullptr) {
    emesh::Header h;
    std::memcpy(&h, bytes.data(), sizeof h);
    for (uint32_t i = 0; i < h.section_count; ++i) {
        auto* e = reinterpret_cast<emesh::SectionEntry*>(bytes.data() + h.table_offset + uint64_t(i) * h.entry_size);
        if (e->tag != tag) continue;
        if (entry_out) *entry_out = e;
        return bytes.data() + e->offset;
    }
    return nullptr;
}

TEST(AnimationSections, TheCubeOpensValidatesCleanAndFillsTheView) {
    for (bool split : {false, true}) {
        const AnimatedCube a = animated_cube(split);
        const std::vector<uint8_t> bytes = a.bytes();
        EXPECT_EQ(reinterpret_cast<const emesh::Header*>(bytes.data())->minor, 4);
        const std::vector<emesh::Error> problems = format_test::validate_bytes(bytes);
        EXPECT_TRUE(problems.empty()) << "split " << split << "\n" << listing(problems);
        format_test::AlignedBytes aligned(bytes);
        emesh::View view;
        ASSERT_FALSE(emesh::open(aligned.data(), aligned.size, view)) << emesh::open(aligned.data(), aligned.size, view).message;
        EXPECT_TRUE(view.animated());
        EXPECT_EQ(view.nodes.size, 2u);
        EXPECT_EQ(view.joints.size, 2u);
        EXPECT_EQ(view.influences_per_vertex, 2u);
        EXPECT_EQ(view.skin.size, 16u);
        EXPECT_EQ(view.skin[3].joint, 1u);
        EXPECT_EQ(view.bind.size, 8u);
        EXPECT_EQ(view.render_bind_normals.size, split ? 24u : 0u);
        EXPECT_EQ(view.morph_targets.size, 1u);
        EXPECT_EQ(view.morph_deltas.size, 8u);
        EXPECT_EQ(view.render_morph_deltas.size, split ? 24u : 0u);
        EXPECT_EQ(view.clips.size, 1u);
        EXPECT_FLOAT_EQ(view.clips[0].duration, 1.0f);
        EXPECT_EQ(view.channels.size, 2u);
        EXPECT_EQ(view.samplers.size, 2u);
        EXPECT_EQ(view.keys.size, 14u);
        EXPECT_EQ(view.keys[11], 0.5f);
    }
    EXPECT_EQ(emesh::minor_version_of_tag(emesh::kTagSkin), 4);
    EXPECT_EQ(emesh::minor_version_of_tag(emesh::kTagKeys), 4);
    EXPECT_EQ(emesh::kMinorVersion, 4);
}

TEST(AnimationSections, EverySkinStrideFrom8To64OpensAndOthersAreBadStride) {
    for (uint32_t k = 1; k <= 8; ++k) {
        AnimatedCube a = animated_cube();
        std::vector<emesh::Influence> wide;
        for (uint32_t v = 0; v < 8; ++v)
            for (uint32_t i = 0; i < k; ++i) wide.push_back(i < 2 ? a.skin[2 * v + i] : emesh::Influence{0, 0.0f});
        a.skin = wide;
        a.influences = k;
        const std::vector<emesh::Error> problems = validate_cube(a);
        EXPECT_FALSE(format_test::open_bytes(a.bytes())) << k;
        // With K = 1 a blended vertex keeps only its first half.
        if (k > 1) EXPECT_TRUE(problems.empty()) << k << "\n" << listing(problems);
        else EXPECT_TRUE(has_code(problems, ErrorCode::bad_skin_weights)) << listing(problems);
    }
    // The writer refuses another stride; a file that has one is refused by the reader.
    AnimatedCube a = animated_cube();
    std::vector<uint8_t> bytes = a.bytes();
    emesh::SectionEntry* skin = nullptr;
    payload_of(bytes, emesh::kTagSkin, &skin);
    skin->stride = 12, skin->count = 128 / 12, skin->size = skin->count * 12;
    format_test::rehash_all(bytes);
    EXPECT_EQ(format_test::open_bytes(bytes).code, ErrorCode::bad_stride) << format_test::open_bytes(bytes).message;
    skin->stride = 72, skin->count = 1, skin->size = 72;
    format_test::rehash_all(bytes);
    EXPECT_EQ(format_test::open_bytes(bytes).code, ErrorCode::bad_stride);
    emesh::WriteInput in = a.input();
    for (emesh::SectionSource& s : in.sections)
        if (s.tag == emesh::kTagSkin) s.stride = 12, s.count = 0;
    EXPECT_THROW(emesh::serialize(in), std::invalid_argument);
}

// A section renamed to an unknown tag after writing: the file then lacks it.
ErrorCode open_without(uint32_t tag, bool split = false) {
    std::vector<uint8_t> bytes = animated_cube(split).bytes();
    emesh::SectionEntry* e = nullptr;
    payload_of(bytes, tag, &e);
    e->tag = emesh::make_tag('X', 'X', 'X', 'X');
    format_test::rehash_all(bytes);
    return format_test::open_bytes(bytes).code;
}

TEST(AnimationSections, SectionsThatComeTogetherAreRefusedApart) {
    for (uint32_t tag : {emesh::kTagSkin, emesh::kTagBind, emesh::kTagNodes, emesh::kTagJoints, emesh::kTagMorphTargets,
                         emesh::kTagMorphDeltas, emesh::kTagClips, emesh::kTagChannels, emesh::kTagSamplers, emesh::kTagKeys})
        EXPECT_EQ(open_without(tag), ErrorCode::missing_section) << emesh::tag_name(tag);
    EXPECT_EQ(open_without(emesh::kTagRenderBind, true), ErrorCode::missing_section);
    EXPECT_EQ(open_without(emesh::kTagRenderMorphDeltas, true), ErrorCode::missing_section);
    // The render sections gone but RBND kept: RBND without RVTX.
    std::vector<uint8_t> bytes = animated_cube(true).bytes();
    for (uint32_t tag : {emesh::kTagRenderVertices, emesh::kTagRenderMap, emesh::kTagRenderTriangles}) {
        emesh::SectionEntry* e = nullptr;
        payload_of(bytes, tag, &e);
        e->tag = emesh::make_tag('X', 'X', 'X', char('0' + (tag & 7)));
    }
    format_test::rehash_all(bytes);
    EXPECT_EQ(format_test::open_bytes(bytes).code, ErrorCode::missing_section);
    // Morphs and clips without the skin sections.
    AnimatedCube a = animated_cube();
    a.omit = {emesh::kTagSkin, emesh::kTagBind, emesh::kTagNodes, emesh::kTagJoints};
    EXPECT_THROW(a.bytes(), std::invalid_argument);
    // The writer refuses each of these too.
    for (uint32_t tag : {emesh::kTagBind, emesh::kTagMorphDeltas, emesh::kTagKeys}) {
        AnimatedCube b = animated_cube();
        b.omit = {tag};
        EXPECT_THROW(b.bytes(), std::invalid_argument) << emesh::tag_name(tag);
    }
    AnimatedCube c = animated_cube(true);
    c.omit = {emesh::kTagRenderBind};
    EXPECT_THROW(c.bytes(), std::invalid_argument);
}

// A section's count cut by one after writing (the size with it).
ErrorCode open_shortened(uint32_t tag, bool split = false) {
    std::vector<uint8_t> bytes = animated_cube(split).bytes();
    emesh::SectionEntry* e = nullptr;
    payload_of(bytes, tag, &e);
    e->count -= 1;
    e->size -= e->stride;
    format_test::rehash_all(bytes);
    return format_test::open_bytes(bytes).code;
}

TEST(AnimationSections, CountsAgainstTheVerticesAndTargets) {
    for (uint32_t tag : {emesh::kTagSkin, emesh::kTagBind, emesh::kTagMorphDeltas})
        EXPECT_EQ(open_shortened(tag), ErrorCode::size_mismatch) << emesh::tag_name(tag);
    EXPECT_EQ(open_shortened(emesh::kTagRenderBind, true), ErrorCode::size_mismatch);
    EXPECT_EQ(open_shortened(emesh::kTagRenderMorphDeltas, true), ErrorCode::size_mismatch);
    AnimatedCube a = animated_cube();
    a.bind.pop_back();
    EXPECT_THROW(a.bytes(), std::invalid_argument);
    AnimatedCube b = animated_cube();
    b.targets.push_back({0, 1, 1});  // two targets, deltas for one
    EXPECT_THROW(b.bytes(), std::invalid_argument);
}

// open()'s code for the cube after `edit`.
ErrorCode open_edited(const std::function<void(AnimatedCube&)>& edit, std::string* message = nullptr) {
    AnimatedCube a = animated_cube();
    edit(a);
    const emesh::Error e = format_test::open_bytes(a.bytes());
    if (message) *message = e.message;
    return e.code;
}

TEST(AnimationSections, EveryIndexIsCheckedByOpen) {
    const struct {
        const char* what;
        std::function<void(AnimatedCube&)> edit;
        ErrorCode code;
    } cases[] = {
        {"a parent after its child", [](AnimatedCube& a) { a.nodes[0].parent = 1; }, ErrorCode::index_out_of_range},
        {"a node its own parent", [](AnimatedCube& a) { a.nodes[1].parent = 1; }, ErrorCode::index_out_of_range},
        {"a joint's node", [](AnimatedCube& a) { a.joints[1].node = 2; }, ErrorCode::index_out_of_range},
        {"a skin joint", [](AnimatedCube& a) { a.skin[5].joint = 2; }, ErrorCode::index_out_of_range},
        {"a target's node", [](AnimatedCube& a) { a.targets[0].node = 7; }, ErrorCode::index_out_of_range},
        {"a target's slot", [](AnimatedCube& a) { a.targets[0].slot = 1; }, ErrorCode::index_out_of_range},
        {"a channel's node", [](AnimatedCube& a) { a.channels[0].node = 2; }, ErrorCode::index_out_of_range},
        {"a channel's sampler", [](AnimatedCube& a) { a.channels[1].sampler = 2; }, ErrorCode::index_out_of_range},
        {"a clip's channels", [](AnimatedCube& a) { a.clips[0].channel_count = 3; }, ErrorCode::index_out_of_range},
        {"a clip's first channel", [](AnimatedCube& a) { a.clips[0].first_channel = 0xFFFFFFFFu; }, ErrorCode::index_out_of_range},
        {"a sampler's floats", [](AnimatedCube& a) { a.samplers[1].first_float = 11; }, ErrorCode::index_out_of_range},
        {"a sampler's keys", [](AnimatedCube& a) { a.samplers[0].key_count = 0x80000000u; }, ErrorCode::index_out_of_range},
        {"cubic floats", [](AnimatedCube& a) { a.samplers[1].interpolation = 2; }, ErrorCode::index_out_of_range},
        {"an interpolation", [](AnimatedCube& a) { a.samplers[0].interpolation = 3; }, ErrorCode::bad_animation},
        {"no keys", [](AnimatedCube& a) { a.samplers[0].key_count = 0; }, ErrorCode::bad_animation},
        {"a path", [](AnimatedCube& a) { a.channels[0].path = 4; }, ErrorCode::bad_animation},
        {"rotation components", [](AnimatedCube& a) { a.samplers[0].components = 3; }, ErrorCode::bad_animation},
        {"translation components", [](AnimatedCube& a) { a.channels[0].path = 0; }, ErrorCode::bad_animation},
        {"weights of a node without targets", [](AnimatedCube& a) { a.channels[1].node = 0; }, ErrorCode::bad_animation},
    };
    for (const auto& c : cases) {
        std::string message;
        EXPECT_EQ(open_edited(c.edit, &message), c.code) << c.what << ": " << message;
        AnimatedCube a = animated_cube();
        c.edit(a);
        const std::vector<emesh::Error> problems = validate_cube(a);
        ASSERT_FALSE(problems.empty()) << c.what;
        EXPECT_EQ(problems.front().code, c.code) << c.what;
    }
}

// validate()'s problems for the cube after `edit` (open() must accept it).
std::vector<emesh::Error> validate_edited(const std::function<void(AnimatedCube&)>& edit, bool split = false) {
    AnimatedCube a = animated_cube(split);
    edit(a);
    EXPECT_FALSE(format_test::open_bytes(a.bytes())) << format_test::open_bytes(a.bytes()).message;
    return validate_cube(a);
}

TEST(AnimationSections, EveryValueRuleHasItsCode) {
    const float nan = std::nanf("");
    const struct {
        const char* what;
        std::function<void(AnimatedCube&)> edit;
        ErrorCode code;
        bool split;
    } cases[] = {
        {"NaN key", [nan](AnimatedCube& a) { a.keys[12] = nan; }, ErrorCode::non_finite, false},
        {"NaN weight", [nan](AnimatedCube& a) { a.skin[1].weight = nan; }, ErrorCode::non_finite, false},
        {"NaN bind position", [nan](AnimatedCube& a) { a.bind[2].position[1] = nan; }, ErrorCode::non_finite, false},
        {"infinite inverse bind", [](AnimatedCube& a) { a.joints[0].inverse_bind[3] = INFINITY; }, ErrorCode::non_finite, false},
        {"NaN rest translation", [nan](AnimatedCube& a) { a.nodes[1].translation[0] = nan; }, ErrorCode::non_finite, false},
        {"NaN default weight", [nan](AnimatedCube& a) { a.targets[0].default_weight = nan; }, ErrorCode::non_finite, false},
        {"NaN morph delta", [nan](AnimatedCube& a) { a.deltas[3].normal[0] = nan; }, ErrorCode::non_finite, false},
        {"NaN duration", [nan](AnimatedCube& a) { a.clips[0].duration = nan; }, ErrorCode::non_finite, false},
        {"NaN render bind normal", [nan](AnimatedCube& a) { a.render_bind[4].xyz[0] = nan; }, ErrorCode::non_finite, true},
        {"rest rotation not unit", [](AnimatedCube& a) { a.nodes[1].rotation[3] = 0.9f; }, ErrorCode::bad_normal, false},
        {"bind normal not unit", [](AnimatedCube& a) { a.bind[0].normal[0] *= 1.1f; }, ErrorCode::bad_normal, false},
        {"render bind normal not unit", [](AnimatedCube& a) { a.render_bind[0].xyz[1] = 3; }, ErrorCode::bad_normal, true},
        {"rotation key not unit", [](AnimatedCube& a) { a.keys[9] = 0.5f; }, ErrorCode::bad_normal, false},
        {"node reserved", [](AnimatedCube& a) { a.nodes[0].reserved = 1; }, ErrorCode::reserved_not_zero, false},
        {"clip reserved", [](AnimatedCube& a) { a.clips[0].reserved = 1; }, ErrorCode::reserved_not_zero, false},
        {"channel reserved", [](AnimatedCube& a) { a.channels[0].reserved = 1; }, ErrorCode::reserved_not_zero, false},
        {"weights increasing", [](AnimatedCube& a) { a.skin[2] = {0, 0.4f}, a.skin[3] = {1, 0.6f}; }, ErrorCode::bad_skin_weights, false},
        {"weights summing to 0.9", [](AnimatedCube& a) { a.skin[0].weight = 0.9f; }, ErrorCode::bad_skin_weights, false},
        {"a negative weight", [](AnimatedCube& a) { a.skin[0] = {0, 1.5f}, a.skin[1] = {1, -0.5f}; }, ErrorCode::bad_skin_weights, false},
        {"an unused pair not (0, 0)", [](AnimatedCube& a) { a.skin[1].joint = 1; }, ErrorCode::bad_skin_weights, false},
        {"times decreasing", [](AnimatedCube& a) { a.keys[10] = 0.7f, a.keys[11] = 0.5f; }, ErrorCode::bad_animation, false},
        {"times repeated", [](AnimatedCube& a) { a.keys[0] = 1; }, ErrorCode::bad_animation, false},
        {"a negative time", [](AnimatedCube& a) { a.keys[10] = -0.25f; }, ErrorCode::bad_animation, false},
        {"a duration not the last key", [](AnimatedCube& a) { a.clips[0].duration = 2; }, ErrorCode::bad_animation, false},
        {"channels not covered", [](AnimatedCube& a) { a.clips[0].channel_count = 1, a.clips[0].duration = 1; }, ErrorCode::bad_animation, false},
        {"clips out of order", [](AnimatedCube& a) { a.clips[0] = {1, 1, 0.5f, 0}; }, ErrorCode::bad_animation, false},
        {"a channel repeated",
         [](AnimatedCube& a) {
             a.channels.push_back(a.channels[0]);
             a.clips[0].channel_count = 3;
         },
         ErrorCode::bad_animation, false},
        {"a (node, slot) repeated",
         [](AnimatedCube& a) {
             a.targets.push_back({0, 1, 0});
             a.deltas.resize(16, emesh::Vertex{});
             a.samplers[1].components = 2;
             a.keys = {0, 1, 0, 0, 0, 1, 0, float(std::sqrt(0.5)), 0, float(std::sqrt(0.5)), 0, 0.5f, 0, 0, 1, 1};
         },
         ErrorCode::bad_morph_targets, false},
        {"two clip names for one clip", [](AnimatedCube& a) { a.meta = R"({"clips":["a","b"]})"; }, ErrorCode::metadata_type, false},
        {"a clip name not a string", [](AnimatedCube& a) { a.meta = R"({"clips":[1]})"; }, ErrorCode::metadata_type, false},
        {"a bind position moved", [](AnimatedCube& a) { a.bind[6].position[0] += 0.01f; }, ErrorCode::rest_pose_mismatch, false},
        {"a default weight changed", [](AnimatedCube& a) { a.targets[0].default_weight = 0.6f; }, ErrorCode::rest_pose_mismatch, false},
        {"a rest rotation changed",
         [](AnimatedCube& a) { a.nodes[0].rotation[1] = 0, a.nodes[0].rotation[3] = 1; },
         ErrorCode::rest_pose_mismatch, false},
        {"a bind normal turned",
         [](AnimatedCube& a) { std::swap(a.bind[1].normal[0], a.bind[1].normal[1]); },
         ErrorCode::rest_pose_mismatch, false},
        {"a render bind normal turned",
         [](AnimatedCube& a) { std::swap(a.render_bind[5].xyz[0], a.render_bind[5].xyz[2]); },
         ErrorCode::rest_pose_mismatch, true},
    };
    for (const auto& c : cases) {
        const std::vector<emesh::Error> problems = validate_edited(c.edit, c.split);
        EXPECT_TRUE(has_code(problems, c.code)) << c.what << "\n" << listing(problems);
        for (const emesh::Error& e : problems)
            EXPECT_TRUE(e.code == c.code || (c.code == ErrorCode::non_finite && e.code == ErrorCode::rest_pose_mismatch))
                << c.what << ": also " << listing({e});
    }
}

TEST(AnimationSections, TheMinorIsFourAndAStillFileKeepsItsOwn) {
    std::vector<uint8_t> bytes = animated_cube().bytes();
    reinterpret_cast<emesh::Header*>(bytes.data())->minor = 3;
    format_test::rehash_all(bytes);
    EXPECT_TRUE(has_code(format_test::validate_bytes(bytes), ErrorCode::wrong_minor));
    const std::vector<uint8_t> still = format_test::cube_file();
    EXPECT_EQ(reinterpret_cast<const emesh::Header*>(still.data())->minor, 0);
    format_test::AlignedBytes aligned(still);
    emesh::View view;
    ASSERT_FALSE(emesh::open(aligned.data(), aligned.size, view));
    EXPECT_FALSE(view.animated());
    EXPECT_EQ(view.influences_per_vertex, 0u);
    EXPECT_TRUE(view.nodes.empty() && view.clips.empty() && view.keys.empty());
}

// tests/fuzz/seeds/emesh holds the split animated cube (INKFIN_WRITE_SEEDS=1 rewrites it), so
// the fuzzers start from a file that reaches every animation check.
TEST(AnimationSections, TheFuzzSeedIsThisFileAndValid) {
    const std::vector<uint8_t> bytes = animated_cube(true).bytes();
    const std::string path = std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/animated_cube.emesh";
    if (std::getenv("INKFIN_WRITE_SEEDS"))
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    std::ifstream in_file(path, std::ios::binary);
    const std::string stored{std::istreambuf_iterator<char>(in_file), std::istreambuf_iterator<char>()};
    EXPECT_EQ(stored, std::string(bytes.begin(), bytes.end())) << path << " differs from what the test builds";
    EXPECT_TRUE(format_test::validate_bytes(bytes).empty());
}

}  // namespace
