// evaluate(): skin matrices and morph weights of a clip at a time against matrices and weights
// written out by hand.
#include <gtest/gtest.h>

#include <glm/vec4.hpp>

#include "hand_rig.h"

namespace {

using namespace anim_test;
using emesh::ChannelPath;
using emesh::Interpolation;
using inkfin::anim::evaluate;
using inkfin::anim::Pose;

// m · (x, y, z, 1), compared with `want`.
void expect_maps(const glm::mat4& m, glm::vec3 p, glm::vec3 want, const char* what) {
    const glm::vec4 got = m * glm::vec4(p, 1.0f);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-6) << what << " component " << i;
    EXPECT_NEAR(got[3], 1.0f, 1e-7) << what;
}

TEST(Evaluate, RestPoseOfTheTwoBonesIsTheBindPose) {
    const Rig rig = two_bone_rig();
    const Pose pose = evaluate(rig, -1, 0.5);  // the rest pose, whatever the time
    ASSERT_EQ(pose.skin.size(), 2u);
    for (const glm::mat4& m : pose.skin) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], c == r ? 1.0f : 0.0f, 1e-7);
    }
    // A clip past the last is the rest pose too.
    const Pose past = evaluate(rig, 7, 0.5);
    expect_maps(past.skin[1], {0, 2, 0}, {0, 2, 0}, "clip 7");
}

// Node 1 turned 90° about z at 1 s: S1 = T(0,1,0) · Rz(90°) · T(0,−1,0), so (0, 2, 0) (one unit up
// bone 1) goes to (0, 1, 0) + Rz(90°)(0, 1, 0) = (−1, 1, 0); bone 0 does not move.
TEST(Evaluate, TheChildBoneTurnsAboutItsOwnRoot) {
    const Rig rig = two_bone_rig();
    const Pose pose = evaluate(rig, 0, 1.0);
    expect_maps(pose.skin[0], {0, 2, 0}, {0, 2, 0}, "bone 0");
    expect_maps(pose.skin[1], {0, 2, 0}, {-1, 1, 0}, "bone 1, its tip");
    expect_maps(pose.skin[1], {0, 1, 0}, {0, 1, 0}, "bone 1, its root");
    // Half way, 45°: (0, 1, 0) + (−sin 45°, cos 45°, 0).
    const double s = std::sqrt(0.5);
    expect_maps(evaluate(rig, 0, 0.5).skin[1], {0, 2, 0}, {float(-s), float(1 + s), 0}, "at 0.5 s");
}

// T · R · S in glTF's order: scale (2, 3, 4), then 90° about x ((x, y, z) -> (x, −z, y)), then a
// move by (1, 2, 3): (1, 1, 1) -> (2, 3, 4) -> (2, −4, 3) -> (3, −2, 6).
TEST(Evaluate, ALocalTransformIsTranslateRotateScale) {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex, {1, 2, 3}, turn(1, 0, 0, 90), {2, 3, 4})};
    rig.joints = {joint(0)};
    expect_maps(evaluate(rig, -1, 0).skin[0], {1, 1, 1}, {3, -2, 6}, "T R S");
}

// A child's global is its parent's times its own: under a parent scaled by 2 and turned 90°
// about z, a child one unit along x sits at (0, 2, 0); the joint's inverse bind moves by (−5, 0, 0).
TEST(Evaluate, GlobalsComposeParentsFirst) {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex, {0, 0, 0}, turn(0, 0, 1, 90), {2, 2, 2}), node(0, {1, 0, 0})};
    rig.joints = {joint(1, {-5, 0, 0})};
    // (5, 0, 0) -> IBM (0, 0, 0) -> child's local (1, 0, 0) -> parent's (0, 2, 0).
    expect_maps(evaluate(rig, -1, 0).skin[0], {5, 0, 0}, {0, 2, 0}, "chain");
    // (5, 1, 0) -> (0, 1, 0) -> (1, 1, 0) -> scaled (2, 2, 0) -> turned (−2, 2, 0).
    expect_maps(evaluate(rig, -1, 0).skin[0], {5, 1, 0}, {-2, 2, 0}, "chain, off the axis");
}

// Translation and scale channels replace the rest values; a node no channel names keeps its own.
TEST(Evaluate, ChannelsReplaceTheRestValuesOfTheirPath) {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex, {9, 9, 9}, {0, 0, 0, 1}, {1, 1, 1}), node(emesh::kNoIndex, {0, 0, 7})};
    rig.joints = {joint(0), joint(1)};
    const uint32_t t = add_sampler(rig, Interpolation::step, {0.0f}, {1, 2, 3}, 3);
    const uint32_t s = add_sampler(rig, Interpolation::step, {0.0f}, {2, 1, 1}, 3);
    begin_clip(rig, "other");  // clip 0 drives nothing
    begin_clip(rig, "move");
    add_channel(rig, 0, ChannelPath::translation, t);
    add_channel(rig, 0, ChannelPath::scale, s);
    const Pose pose = evaluate(rig, 1, 0.0);
    expect_maps(pose.skin[0], {1, 1, 1}, {3, 3, 4}, "node 0: scaled (2, 1, 1), moved (1, 2, 3)");
    expect_maps(pose.skin[1], {0, 0, 0}, {0, 0, 7}, "node 1 at rest");
    expect_maps(evaluate(rig, 0, 0.0).skin[0], {0, 0, 0}, {9, 9, 9}, "clip 0 leaves node 0 at rest");
}

// Targets name their weights by (node, slot): a weights channel on node 1 with values (0.1, 0.9)
// gives slot 0 (target 1) 0.1 and slot 1 (target 0) 0.9; target 2 is node 0's and keeps its
// default.
TEST(Evaluate, WeightsChannelsDriveTheirNodesTargetsBySlot) {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex), node(0)};
    rig.joints = {joint(0)};
    rig.morph_targets = {{0.25f, 1, 1}, {0.5f, 1, 0}, {0.75f, 0, 0}};
    const uint32_t w = add_sampler(rig, Interpolation::linear, {0.0f, 2.0f}, {0.1f, 0.9f, 0.3f, 0.5f}, 2);
    begin_clip(rig, "weights");
    add_channel(rig, 1, ChannelPath::weights, w);
    const Pose at_rest = evaluate(rig, -1, 0.0);
    ASSERT_EQ(at_rest.morph_weights.size(), 3u);
    EXPECT_EQ(at_rest.morph_weights, (std::vector<float>{0.25f, 0.5f, 0.75f}));
    const Pose start = evaluate(rig, 0, 0.0);
    EXPECT_NEAR(start.morph_weights[0], 0.9f, 1e-7);
    EXPECT_NEAR(start.morph_weights[1], 0.1f, 1e-7);
    EXPECT_EQ(start.morph_weights[2], 0.75f);
    // At 1 s, half way: slot 0 (0.1 + 0.3) / 2, slot 1 (0.9 + 0.5) / 2.
    const Pose half = evaluate(rig, 0, 1.0);
    EXPECT_NEAR(half.morph_weights[0], 0.7f, 1e-6);
    EXPECT_NEAR(half.morph_weights[1], 0.2f, 1e-6);
}

// Indices a hand-built rig gets wrong (which the reader refuses in a file) are passed over.
TEST(Evaluate, ChannelsToMissingNodesOrSamplersAreIgnored) {
    Rig rig = two_bone_rig();
    rig.channels.push_back({5, uint32_t(ChannelPath::translation), 0, 0});
    rig.channels.push_back({0, uint32_t(ChannelPath::translation), 9, 0});
    rig.channels.push_back({0, 17, 0, 0});  // no such path
    rig.clips[0].channel_count += 3;
    const Pose pose = evaluate(rig, 0, 1.0);
    expect_maps(pose.skin[1], {0, 2, 0}, {-1, 1, 0}, "the good channel still applies");
    expect_maps(pose.skin[0], {0, 2, 0}, {0, 2, 0}, "node 0 at rest");
}

}  // namespace
