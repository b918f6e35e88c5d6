// Rig::from() copies a View's animation and names its clips from META; find_clip() by name or
// number.
#include <gtest/gtest.h>

#include "hand_rig.h"

namespace {

using namespace anim_test;

Rig three_clips() {
    Rig rig = two_bone_rig();
    begin_clip(rig, "");
    begin_clip(rig, "");
    rig.clip_names.clear();
    return rig;
}

TEST(Rig, FromCopiesTheViewAndNamesClipsFromMeta) {
    const Rig source = three_clips();
    HandMesh mesh;
    mesh.metadata = R"({"source": "x.gltf", "clips": ["Walk", "Run", "1"]})";
    const Rig rig = Rig::from(mesh.view(source));
    EXPECT_EQ(rig.clip_names, (std::vector<std::string>{"Walk", "Run", "1"}));
    ASSERT_EQ(rig.nodes.size(), 2u);
    EXPECT_EQ(rig.nodes[1].translation[1], 1.0f);
    ASSERT_EQ(rig.joints.size(), 2u);
    EXPECT_EQ(rig.joints[1].inverse_bind[13], -1.0f);
    EXPECT_EQ(rig.clips.size(), 3u);
    EXPECT_EQ(rig.channels.size(), 1u);
    EXPECT_EQ(rig.samplers.size(), 1u);
    EXPECT_EQ(rig.keys, source.keys);
    EXPECT_FALSE(rig.empty());

    EXPECT_EQ(rig.find_clip("Walk"), 0);
    EXPECT_EQ(rig.find_clip("Run"), 1);
    EXPECT_EQ(rig.find_clip("0"), 0);
    EXPECT_EQ(rig.find_clip("2"), 2);
    EXPECT_EQ(rig.find_clip("1"), 2);  // a clip's name wins over a number
    EXPECT_EQ(rig.find_clip("3"), -1);
    EXPECT_EQ(rig.find_clip("walk"), -1);
    EXPECT_EQ(rig.find_clip("-1"), -1);
    EXPECT_EQ(rig.find_clip(" 1"), -1);
    EXPECT_EQ(rig.find_clip(""), -1);
    EXPECT_EQ(rig.find_clip("99999999999999999999"), -1);
}

// Without META's "clips" (or with something else in it) every clip still has a name.
TEST(Rig, ClipsWithoutNamesAreCalledClipN) {
    const Rig source = three_clips();
    HandMesh mesh;
    EXPECT_EQ(Rig::from(mesh.view(source)).clip_names, (std::vector<std::string>{"clip 0", "clip 1", "clip 2"}));
    mesh.metadata = R"({"clips": ["Walk", 7]})";
    EXPECT_EQ(Rig::from(mesh.view(source)).clip_names, (std::vector<std::string>{"Walk", "clip 1", "clip 2"}));
    mesh.metadata = "not json";
    EXPECT_EQ(Rig::from(mesh.view(source)).clip_names, (std::vector<std::string>{"clip 0", "clip 1", "clip 2"}));
}

TEST(Rig, AStillFileHasAnEmptyRig) {
    HandMesh mesh;
    mesh.vertices = {vertex({0, 0, 0})};
    const Rig rig = Rig::from(mesh.view(Rig{}));
    EXPECT_TRUE(rig.empty());
    EXPECT_TRUE(rig.clips.empty());
    EXPECT_EQ(rig.find_clip("0"), -1);
}

}  // namespace
