// pose_mesh(): SPEC.md's pose formulas on meshes built by hand, against positions and normals
// worked out by hand: a two-bone bend, a morph cube, normals under a non-uniform scale, the rest
// pose against the VERT it must give, render vertices through RMAP.
#include <gtest/gtest.h>

#include <stdexcept>

#include "hand_rig.h"

namespace {

using namespace anim_test;
using emesh::ChannelPath;
using emesh::Interpolation;
using inkfin::anim::evaluate;
using inkfin::anim::Pose;
using inkfin::anim::pose_mesh;
using inkfin::anim::PosedMesh;

void expect_vec(const float got[3], std::array<double, 3> want, double tolerance, const std::string& what) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[size_t(i)], tolerance) << what << " component " << i;
}

// The two bones of two_bone_rig(), bound where they rest (VERT = BIND): vertex 0 half way up bone
// 1's first half, (0, 1.5, 0), weighted 0.5 / 0.5; vertex 1 at bone 1's tip, (0, 2, 0), on bone 1
// alone. Both normals +x. Render vertices: two of vertex 0 (normals +x and +z), one of vertex 1.
HandMesh two_bone_mesh() {
    HandMesh m;
    m.vertices = {vertex({0, 1.5f, 0}, {1, 0, 0}), vertex({0, 2, 0}, {1, 0, 0})};
    m.bind = m.vertices;
    m.influences_per_vertex = 2;
    m.skin = {{0, 0.5f}, {1, 0.5f}, {1, 1.0f}, {0, 0.0f}};
    m.render_vertices = {vertex({0, 1.5f, 0}, {1, 0, 0}), vertex({0, 1.5f, 0}, {0, 0, 1}), vertex({0, 2, 0}, {1, 0, 0})};
    m.render_map = {0, 0, 1};
    m.render_bind_normals = {{{1, 0, 0}}, {{0, 0, 1}}, {{1, 0, 0}}};
    return m;
}

// Bone 1 turned 90° about z at 1 s: S0 = I, S1 maps p to (0, 1, 0) + Rz(90°)(p − (0, 1, 0)).
// Vertex 0: S0 p = (0, 1.5, 0), S1 p = (0, 1, 0) + (−0.5, 0, 0); the blend is (−0.25, 1.25, 0).
// Its normal: the blended 3x3 is 0.5 (I + Rz(90°)), columns a = (0.5, 0.5, 0), b = (−0.5, 0.5, 0),
// c = (0, 0, 1); cof · (1, 0, 0) = b × c = (0.5, 0.5, 0), so (√½, √½, 0); cof · (0, 0, 1) = a × b
// = (0, 0, 0.5), so +z. Vertex 1 turns with bone 1: (−1, 1, 0), normal +y.
TEST(PoseMesh, TwoBoneBend) {
    const Rig rig = two_bone_rig();
    const HandMesh mesh = two_bone_mesh();
    const PosedMesh posed = pose_mesh(mesh.view(rig), evaluate(rig, 0, 1.0));
    ASSERT_EQ(posed.vertices.size(), 2u);
    const double h = std::sqrt(0.5);
    expect_vec(posed.vertices[0].position, {-0.25, 1.25, 0}, 1e-6, "vertex 0");
    expect_vec(posed.vertices[0].normal, {h, h, 0}, 1e-6, "vertex 0 normal");
    expect_vec(posed.vertices[1].position, {-1, 1, 0}, 1e-6, "vertex 1");
    expect_vec(posed.vertices[1].normal, {0, 1, 0}, 1e-6, "vertex 1 normal");

    ASSERT_EQ(posed.render_vertices.size(), 3u);
    expect_vec(posed.render_vertices[0].normal, {h, h, 0}, 1e-6, "render vertex 0 normal");
    expect_vec(posed.render_vertices[1].normal, {0, 0, 1}, 1e-6, "render vertex 1 normal");
    expect_vec(posed.render_vertices[2].normal, {0, 1, 0}, 1e-6, "render vertex 2 normal");
    for (size_t r = 0; r < 3; ++r) {  // bit for bit the welded vertex's position, as RVTX is VERT's
        for (int i = 0; i < 3; ++i)
            EXPECT_EQ(posed.render_vertices[r].position[i], posed.vertices[mesh.render_map[r]].position[i]) << r;
    }
}

TEST(PoseMesh, TheTwoBonesAtRestAreTheirVert) {
    const Rig rig = two_bone_rig();
    const HandMesh mesh = two_bone_mesh();
    const PosedMesh posed = pose_mesh(mesh.view(rig), evaluate(rig, -1, 0.0));
    for (size_t v = 0; v < 2; ++v) {
        expect_vec(posed.vertices[v].position, {mesh.vertices[v].position[0], mesh.vertices[v].position[1], mesh.vertices[v].position[2]}, 1e-7, "position");
        expect_vec(posed.vertices[v].normal, {1, 0, 0}, 1e-7, "normal");
    }
}

// The cube (±1, ±1, ±1) on one joint that does not move, normals p / √3. Target 0 stretches x:
// position delta (x, 0, 0), normal delta (x / √3, 0, 0); target 1 lifts the top: (0, 0, 1) where
// z > 0. A STEP weights channel sets 0.5 and 0.25. So p = (1.5 x, y, z + 0.25 [z > 0]) and
// n = normalize((1.5 x, y, z) / √3) = (1.5 x, y, z) / √4.25.
TEST(PoseMesh, MorphCubeAtKnownWeights) {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex)};
    rig.joints = {joint(0)};
    rig.morph_targets = {{0.0f, 0, 0}, {0.0f, 0, 1}};
    const uint32_t w = add_sampler(rig, Interpolation::step, {0.0f}, {0.5f, 0.25f}, 2);
    begin_clip(rig, "morph");
    add_channel(rig, 0, ChannelPath::weights, w);

    HandMesh mesh;
    const float r3 = float(1 / std::sqrt(3.0));
    for (int i = 0; i < 8; ++i) {
        const float x = (i & 1) ? 1.0f : -1.0f, y = (i & 2) ? 1.0f : -1.0f, z = (i & 4) ? 1.0f : -1.0f;
        mesh.vertices.push_back(vertex({x, y, z}, {x * r3, y * r3, z * r3}));
        mesh.skin.push_back({0, 1.0f});
    }
    mesh.bind = mesh.vertices;
    mesh.morph_deltas.resize(16);
    for (int i = 0; i < 8; ++i) {
        const emesh::Vertex& p = mesh.vertices[size_t(i)];
        mesh.morph_deltas[size_t(i)] = vertex({p.position[0], 0, 0}, {p.position[0] * r3, 0, 0});
        mesh.morph_deltas[size_t(8 + i)] = vertex({0, 0, p.position[2] > 0 ? 1.0f : 0.0f}, {0, 0, 0});
    }
    const emesh::View view = mesh.view(rig);
    const PosedMesh posed = pose_mesh(view, evaluate(rig, 0, 3.0));
    ASSERT_EQ(posed.vertices.size(), 8u);
    for (int i = 0; i < 8; ++i) {
        const double x = (i & 1) ? 1 : -1, y = (i & 2) ? 1 : -1, z = (i & 4) ? 1 : -1;
        const std::string what = "corner " + std::to_string(i);
        expect_vec(posed.vertices[size_t(i)].position, {1.5 * x, y, z + (z > 0 ? 0.25 : 0.0)}, 1e-6, what);
        const double l = std::sqrt(4.25);
        expect_vec(posed.vertices[size_t(i)].normal, {1.5 * x / l, y / l, z / l}, 1e-6, what + " normal");
    }
    // At rest (default weights 0) the cube is its VERT.
    const PosedMesh rest = pose_mesh(view, evaluate(rig, -1, 0.0));
    for (int i = 0; i < 8; ++i)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(rest.vertices[size_t(i)].position[c], mesh.vertices[size_t(i)].position[c], 1e-7);
}

// A joint scaled (2, 1, 1): the plane x + y = c becomes X / 2 + Y = c, whose normal is
// (1/2, 1, 0) ∝ (1, 2, 0) / √5. Scaling the normal like a position would give (2, 1, 0) / √5.
TEST(PoseMesh, NormalsUnderANonUniformScaleStayPerpendicular) {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex)};
    rig.joints = {joint(0)};
    const uint32_t s = add_sampler(rig, Interpolation::step, {0.0f}, {2, 1, 1}, 3);
    begin_clip(rig, "stretch");
    add_channel(rig, 0, ChannelPath::scale, s);
    HandMesh mesh;
    const float h = float(std::sqrt(0.5));
    mesh.vertices = {vertex({1, 0, 0}, {h, h, 0})};
    mesh.bind = mesh.vertices;
    mesh.skin = {{0, 1.0f}};
    const PosedMesh posed = pose_mesh(mesh.view(rig), evaluate(rig, 0, 0.0));
    const double r5 = std::sqrt(5.0);
    expect_vec(posed.vertices[0].position, {2, 0, 0}, 1e-6, "position");
    expect_vec(posed.vertices[0].normal, {1 / r5, 2 / r5, 0}, 1e-6, "normal");
    // The posed normal is perpendicular to the posed plane's direction (1, −1, 0) -> (2, −1, 0).
    EXPECT_NEAR(2 * posed.vertices[0].normal[0] - posed.vertices[0].normal[1], 0, 1e-6);
}

// VERT differs from BIND: node 0 rests turned 90° about z and moved (5, 0, 0), and target 0
// rests at weight 0.5. Bind (0, 0, 1) + 0.5 · (0, 2, 0) = (0, 1, 1), turned (−1, 0, 1), moved
// (4, 0, 1); normal +x turns to +y. Render vertex 1: bind normal +z + 0.5 · (2, 0, −1) = (1, 0, 0.5),
// turned (0, 1, 0.5), over √1.25.
TEST(PoseMesh, TheRestPoseIsTheVertItWasBakedFrom) {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex, {5, 0, 0}, turn(0, 0, 1, 90))};
    rig.joints = {joint(0)};
    rig.morph_targets = {{0.5f, 0, 0}};
    HandMesh mesh;
    mesh.bind = {vertex({0, 0, 1}, {1, 0, 0})};
    mesh.vertices = {vertex({4, 0, 1}, {0, 1, 0})};  // VERT, worked out above
    mesh.skin = {{0, 1.0f}};
    mesh.morph_deltas = {vertex({0, 2, 0}, {0, 0, 0})};
    const double l = std::sqrt(1.25);
    mesh.render_vertices = {vertex({4, 0, 1}, {0, 1, 0}), vertex({4, 0, 1}, {0, float(1 / l), float(0.5 / l)})};
    mesh.render_map = {0, 0};
    mesh.render_bind_normals = {{{1, 0, 0}}, {{0, 0, 1}}};
    mesh.render_morph_deltas = {{{0, 0, 0}}, {{2, 0, -1}}};
    const PosedMesh posed = pose_mesh(mesh.view(rig), evaluate(rig, -1, 0.0));
    expect_vec(posed.vertices[0].position, {4, 0, 1}, 1e-6, "VERT position");
    expect_vec(posed.vertices[0].normal, {0, 1, 0}, 1e-6, "VERT normal");
    for (size_t r = 0; r < 2; ++r) {
        const emesh::Vertex& want = mesh.render_vertices[r];
        expect_vec(posed.render_vertices[r].position, {want.position[0], want.position[1], want.position[2]}, 1e-6, "RVTX position");
        expect_vec(posed.render_vertices[r].normal, {want.normal[0], want.normal[1], want.normal[2]}, 1e-6, "RVTX normal");
    }
}

TEST(PoseMesh, AStillFileIsItsVertAndRvtx) {
    HandMesh mesh;
    mesh.vertices = {vertex({1, 2, 3}, {0, 1, 0})};
    mesh.render_vertices = {vertex({1, 2, 3}, {1, 0, 0})};
    mesh.render_map = {0};
    const PosedMesh posed = pose_mesh(mesh.view(Rig{}), Pose{});
    ASSERT_EQ(posed.vertices.size(), 1u);
    ASSERT_EQ(posed.render_vertices.size(), 1u);
    expect_vec(posed.vertices[0].position, {1, 2, 3}, 0, "VERT");
    expect_vec(posed.render_vertices[0].normal, {1, 0, 0}, 0, "RVTX");
}

// Spans of the wrong length (which emesh::open() refuses in a file) are refused, not read past.
TEST(PoseMesh, CountsThatDisagreeAreRefused) {
    const Rig rig = two_bone_rig();
    const Pose pose = evaluate(rig, 0, 1.0);
    HandMesh short_bind = two_bone_mesh();
    short_bind.bind.pop_back();
    EXPECT_THROW(pose_mesh(short_bind.view(rig), pose), std::invalid_argument);
    HandMesh short_skin = two_bone_mesh();
    short_skin.skin.pop_back();
    EXPECT_THROW(pose_mesh(short_skin.view(rig), pose), std::invalid_argument);
    HandMesh bad_map = two_bone_mesh();
    bad_map.render_map[2] = 2;
    EXPECT_THROW(pose_mesh(bad_map.view(rig), pose), std::invalid_argument);
    HandMesh bad_joint = two_bone_mesh();
    bad_joint.skin[2].joint = 2;
    EXPECT_THROW(pose_mesh(bad_joint.view(rig), pose), std::invalid_argument);
    Pose too_many_weights = pose;
    too_many_weights.morph_weights.push_back(1.0f);
    EXPECT_THROW(pose_mesh(two_bone_mesh().view(rig), too_many_weights), std::invalid_argument);
}

}  // namespace
