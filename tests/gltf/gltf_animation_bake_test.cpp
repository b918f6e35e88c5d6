// gltf_animation_bake_test.cpp — animated glTF through the whole bake into format 1.4: the test
// data's skinned and morphing samples (joints, targets, clip names and durations against what
// the test reads itself from the glTF JSON; weights normalized; the rest pose VERT, which the
// validator checks), a two-bone bend written here, bad animation data, and still files staying
// what they were (no animation section, their old minor).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "bake.h"
#include "emesh.h"
#include "gltf_test_support.h"
#include "soup_animation.h"

namespace {

using gltf_test::Json;
using gltf_test::TempDir;

// The glTF JSON of a .gltf or a .glb, parsed here on its own.
Json gltf_json(const std::string& path) {
    const std::string bytes = gltf_test::read_file(path);
    if (bytes.compare(0, 4, "glTF") != 0) return Json::parse(bytes);
    uint32_t length;
    std::memcpy(&length, bytes.data() + 12, 4);
    return Json::parse(bytes.substr(20, length));
}

struct Baked {
    std::string error;
    std::vector<std::string> warnings;
    std::vector<uint8_t> bytes;
    emesh::View view;
    std::vector<uint64_t> storage;  // the bytes, 8-byte aligned, that `view` points into
};

// Import, bake and write in memory as inkbake does, then open.
void bake_file(const std::string& path, Baked& out) {
    inkbake::PolygonSoup soup;
    if (inkbake::ImportError e = inkbake::import_any(path, soup)) {
        out.error = e.message;
        return;
    }
    inkbake::BakedMesh mesh;
    if (inkbake::BakeError e = inkbake::bake(std::move(soup), inkbake::BakeOptions(), mesh)) {
        out.error = e.message;
        return;
    }
    out.warnings = mesh.warnings;
    TempDir dir;
    const std::string file = dir.path("out.emesh");
    if (emesh::Error e = inkbake::write_baked(file, mesh, inkbake::bake_metadata("x", inkbake::BakeOptions(), mesh))) {
        out.error = e.message;
        return;
    }
    const std::string text = gltf_test::read_file(file);
    out.bytes.assign(text.begin(), text.end());
    out.storage.assign(out.bytes.size() / 8 + 1, 0);
    std::memcpy(out.storage.data(), out.bytes.data(), out.bytes.size());
    if (emesh::Error e = emesh::open(out.storage.data(), out.bytes.size(), out.view)) out.error = "open: " + e.message;
}

std::string listing(const std::vector<emesh::Error>& problems) {
    std::string text;
    for (const emesh::Error& e : problems) text += std::string(emesh::error_code_name(e.code)) + ": " + e.message + "\n";
    return text;
}

// What the glTF JSON says the file should bake into: joints of the skins its shown mesh nodes
// use plus one per unskinned mesh node, morph targets per mesh node, clips with their names and
// the largest of their input accessors' max (glTF requires min and max on sampler inputs).
struct Expected {
    size_t joints = 0, targets = 0;
    std::vector<std::string> names;
    std::vector<double> durations;
};

Expected expected_from(const Json& doc) {
    Expected e;
    std::set<int> skins;
    for (const Json& node : doc["nodes"]) {
        if (!node.contains("mesh")) continue;
        const Json& mesh = doc["meshes"][node["mesh"].get<size_t>()];
        if (node.contains("skin")) skins.insert(node["skin"].get<int>());
        else ++e.joints;
        const Json& prim = mesh["primitives"][0];
        if (prim.contains("targets")) e.targets += prim["targets"].size();
    }
    for (int s : skins) e.joints += doc["skins"][size_t(s)]["joints"].size();
    if (!doc.contains("animations")) return e;
    for (size_t a = 0; a < doc["animations"].size(); ++a) {
        const Json& anim = doc["animations"][a];
        e.names.push_back(anim.contains("name") ? anim["name"].get<std::string>() : "clip " + std::to_string(a));
        double largest = 0;
        for (const Json& ch : anim["channels"]) {
            const Json& sampler = anim["samplers"][ch["sampler"].get<size_t>()];
            largest = std::max(largest, doc["accessors"][sampler["input"].get<size_t>()]["max"][0].get<double>());
        }
        e.durations.push_back(largest);
    }
    return e;
}

std::vector<std::string> clip_names(const emesh::View& view) {
    const Json meta = Json::parse(view.metadata.begin(), view.metadata.end());
    return meta.contains("clips") ? meta["clips"].get<std::vector<std::string>>() : std::vector<std::string>();
}

TEST(GltfAnimationBake, TheSamplesBakeTheirRigClipsAndTargetsAndValidate) {
    const char* samples[] = {"gltf/Fox.glb", "gltf/RiggedSimple.glb", "gltf/simple_skin.gltf",
                             "gltf/AnimatedMorphCube/AnimatedMorphCube.gltf"};
    int seen = 0;
    for (const char* sample : samples) {
        const std::string path = gltf_test::testdata(sample);
        if (!gltf_test::file_exists(path)) continue;
        ++seen;
        Baked baked;
        bake_file(path, baked);
        ASSERT_TRUE(baked.error.empty()) << sample << ": " << baked.error;
        const emesh::View& v = baked.view;
        const Expected e = expected_from(gltf_json(path));
        EXPECT_EQ(v.header->minor, 4) << sample;
        ASSERT_TRUE(v.animated()) << sample;
        EXPECT_EQ(v.joints.size, e.joints) << sample;
        EXPECT_EQ(v.morph_targets.size, e.targets) << sample;
        ASSERT_EQ(v.clips.size, e.names.size()) << sample;
        EXPECT_EQ(clip_names(v), e.names) << sample;
        for (size_t c = 0; c < v.clips.size; ++c)
            EXPECT_FLOAT_EQ(v.clips[c].duration, float(e.durations[c])) << sample << " clip " << e.names[c];
        // Influences: decreasing, summing to 1.
        const uint32_t k = v.influences_per_vertex;
        for (size_t vert = 0; vert < v.vertices.size; ++vert) {
            double sum = 0;
            for (uint32_t i = 0; i < k; ++i) {
                sum += v.skin[vert * k + i].weight;
                if (i) {
                    ASSERT_LE(v.skin[vert * k + i].weight, v.skin[vert * k + i - 1].weight) << sample << " vertex " << vert;
                }
            }
            ASSERT_NEAR(sum, 1.0, 1e-5) << sample << " vertex " << vert;
        }
        // The rest pose is VERT (and RVTX): validate() poses the bind pose on its own.
        std::vector<uint64_t> copy = baked.storage;
        const std::vector<emesh::Error> problems = emesh::validate(copy.data(), baked.bytes.size());
        EXPECT_TRUE(problems.empty()) << sample << "\n" << listing(problems);
    }
    if (!seen) GTEST_SKIP() << "no animated test data";
}

TEST(GltfAnimationBake, TheFoxHasItsThreeClips) {
    SKIP_WITHOUT_TESTDATA("gltf/Fox.glb");
    Baked baked;
    bake_file(gltf_test::testdata("gltf/Fox.glb"), baked);
    ASSERT_TRUE(baked.error.empty()) << baked.error;
    EXPECT_EQ(clip_names(baked.view), (std::vector<std::string>{"Survey", "Walk", "Run"}));
}

// Still files: no animation section, the minor they had (Box and Duck have no render split or
// later section that would need more than 1.2).
TEST(GltfAnimationBake, StillFilesHaveNoAnimationSections) {
    for (const char* sample : {"gltf/Box.glb", "gltf/Duck.glb", "gltf/Box_Draco.glb", "gltf/monkey.glb"}) {
        const std::string path = gltf_test::testdata(sample);
        if (!gltf_test::file_exists(path)) continue;
        Baked baked;
        bake_file(path, baked);
        ASSERT_TRUE(baked.error.empty()) << sample << ": " << baked.error;
        EXPECT_LE(baked.view.header->minor, 3) << sample;
        EXPECT_FALSE(baked.view.animated()) << sample;
        for (const emesh::SectionEntry& s : baked.view.sections) EXPECT_LT(emesh::minor_version_of_tag(s.tag), 4) << sample;
        EXPECT_EQ(std::string(baked.view.metadata.begin(), baked.view.metadata.end()).find("\"clips\""), std::string::npos);
    }
}

// A strip of 3 x 2 vertices along X, bound to two bones: joint 0 at the origin, joint 1 at x = 1
// (its child). The left column follows joint 0, the middle half and half, the right joint 1.
// The clip bends joint 1 by 90 degrees about Z over one second.
struct TwoBone {
    Json doc;
    std::vector<float> times = {0, 1};
    std::vector<float> rotations = {0, 0, 0, 1, 0, 0, float(std::sqrt(0.5)), float(std::sqrt(0.5))};
    std::vector<uint32_t> joints = {0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
    std::vector<float> weights = {1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0};
    int channel_node = 1;
    std::string interpolation = "LINEAR";

    std::string write(const TempDir& dir) {
        doc = {{"asset", {{"version", "2.0"}}},
               {"scenes", Json::array({{{"nodes", {0, 1}}}})},
               {"nodes", Json::array({{{"mesh", 0}, {"skin", 0}}, {{"children", {2}}}, {{"translation", {1, 0, 0}}}})}};
        gltf_test::BufferBuilder buffer(doc);
        const int position = buffer.add_vec3({0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0});
        const int index = buffer.add_indices({0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4});
        const int joint = buffer.add_accessor(buffer.add_view(gltf_test::raw_u16(joints)), 5123, joints.size() / 4, "VEC4");
        const int weight = buffer.add_accessor(buffer.add_view(gltf_test::raw_floats(weights)), 5126, weights.size() / 4, "VEC4");
        // Inverse bind matrices: joint 0 at the origin (identity), joint 1 at x = 1.
        const std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                                        1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1};
        const int ibms = buffer.add_accessor(buffer.add_view(gltf_test::raw_floats(ibm)), 5126, 2, "MAT4");
        const int input = buffer.add_accessor(buffer.add_view(gltf_test::raw_floats(times)), 5126, times.size(), "SCALAR");
        doc["accessors"][size_t(input)]["min"] = {times.front()};
        doc["accessors"][size_t(input)]["max"] = {times.back()};
        const int output = buffer.add_accessor(buffer.add_view(gltf_test::raw_floats(rotations)), 5126, rotations.size() / 4, "VEC4");
        doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", position}, {"JOINTS_0", joint}, {"WEIGHTS_0", weight}}},
                                                                   {"indices", index}}})}}});
        doc["skins"] = Json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", ibms}}});
        doc["animations"] = Json::array({{{"name", "bend"},
                                          {"samplers", Json::array({{{"input", input}, {"output", output}, {"interpolation", interpolation}}})},
                                          {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", channel_node}, {"path", "rotation"}}}}})}}});
        buffer.finish_embedded();
        return dir.write("bend.gltf", doc.dump());
    }
};

bool has_warning(const Baked& baked, const std::string& part) {
    for (const std::string& w : baked.warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

TEST(GltfAnimationBake, ATwoBoneBendBakesItsRestPoseAndRig) {
    TempDir dir;
    TwoBone bend;
    bend.channel_node = 2;
    Baked baked;
    bake_file(bend.write(dir), baked);
    ASSERT_TRUE(baked.error.empty()) << baked.error;
    const emesh::View& v = baked.view;
    EXPECT_EQ(v.nodes.size, 3u);  // the mesh's node 0 and the joints' nodes 1 and 2
    EXPECT_EQ(v.joints.size, 2u);
    EXPECT_EQ(v.influences_per_vertex, 2u);
    ASSERT_EQ(v.clips.size, 1u);
    EXPECT_EQ(v.clips[0].duration, 1.0f);
    EXPECT_EQ(v.channels[0].path, uint32_t(emesh::ChannelPath::rotation));
    // At rest the joints' globals cancel their inverse bind matrices: VERT is the strip itself.
    EXPECT_EQ(v.vertices.size, 6u);
    for (const emesh::Vertex& vert : v.vertices) {
        EXPECT_EQ(vert.position[2], 0.0f);
        EXPECT_TRUE(vert.position[0] == 0 || vert.position[0] == 1 || vert.position[0] == 2);
    }
    std::vector<uint64_t> copy = baked.storage;
    EXPECT_TRUE(emesh::validate(copy.data(), baked.bytes.size()).empty()) << listing(emesh::validate(copy.data(), baked.bytes.size()));
}

TEST(GltfAnimationBake, BadAnimationDataIsAnErrorOrAWarningNamingWhatWasDropped) {
    TempDir dir;
    {
        TwoBone bend;
        bend.joints[5] = 7;  // vertex 1's second joint: the skin has 2
        Baked baked;
        bake_file(bend.write(dir), baked);
        EXPECT_NE(baked.error.find("vertex 1 names joint 7, its skin has 2"), std::string::npos) << baked.error;
    }
    {
        TwoBone bend;
        bend.weights[4] = std::nanf("");
        Baked baked;
        bake_file(bend.write(dir), baked);
        EXPECT_NE(baked.error.find("vertex 1 has a weight that is not finite"), std::string::npos) << baked.error;
    }
    {
        TwoBone bend;
        bend.channel_node = 2;
        bend.times = {1, 0.5f};
        Baked baked;
        bake_file(bend.write(dir), baked);
        ASSERT_TRUE(baked.error.empty()) << baked.error;
        EXPECT_TRUE(has_warning(baked, "animation \"bend\" channel 0 dropped: its times do not increase at key 1"));
        EXPECT_EQ(baked.view.channels.size, 0u);
    }
    {
        TwoBone bend;
        bend.channel_node = 9;
        Baked baked;
        bake_file(bend.write(dir), baked);
        ASSERT_TRUE(baked.error.empty()) << baked.error;
        EXPECT_TRUE(has_warning(baked, "channel 0 dropped: it names node 9, which does not exist"));
    }
    {
        TwoBone bend;
        bend.channel_node = 2;
        bend.rotations.resize(12, 0.0f);  // three values for two times
        bend.rotations[11] = 1;
        Baked baked;
        bake_file(bend.write(dir), baked);
        ASSERT_TRUE(baked.error.empty()) << baked.error;
        EXPECT_TRUE(has_warning(baked, "channel 0 dropped: 2 times and 12 output floats, 8 expected"));
    }
    {
        TwoBone bend;
        bend.channel_node = 2;
        bend.interpolation = "BOUNCY";
        Baked baked;
        bake_file(bend.write(dir), baked);
        EXPECT_TRUE(has_warning(baked, "interpolation \"BOUNCY\" is not STEP, LINEAR or CUBICSPLINE"));
    }
}

// More than 4 influences (a second set), kept largest first and divided by their sum.
TEST(GltfAnimationBake, EveryInfluenceSetIsReadAndNormalized) {
    TempDir dir;
    TwoBone bend;
    bend.channel_node = 2;
    bend.weights = {2, 0, 0, 0, 1, 3, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 1, 3, 0, 0, 2, 0, 0, 0};  // sums not 1
    Baked baked;
    bake_file(bend.write(dir), baked);
    ASSERT_TRUE(baked.error.empty()) << baked.error;
    const emesh::View& v = baked.view;
    bool found = false;
    for (size_t vert = 0; vert < v.vertices.size; ++vert)
        if (v.vertices[vert].position[0] == 1.0f) {
            // (joint 0, 1) and (joint 1, 3): joint 1 first with 0.75.
            EXPECT_EQ(v.skin[vert * 2].joint, 1u);
            EXPECT_FLOAT_EQ(v.skin[vert * 2].weight, 0.75f);
            EXPECT_FLOAT_EQ(v.skin[vert * 2 + 1].weight, 0.25f);
            found = true;
        }
    EXPECT_TRUE(found);
}

}  // namespace
