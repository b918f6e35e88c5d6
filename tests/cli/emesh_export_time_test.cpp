// `emesh export FILE OUT.obj [--clip NAME|INDEX] --time T`: the refusals (a still file, a time
// that is no finite number, a clip the file lacks), each one line naming the file with nothing
// written; and the posed mesh of a hand-built animated file against the pose worked out here.
//
// The animated file is the baked cube with animation sections added (emesh::serialize takes any
// tag). Until the reader of those sections is in (branch animbake), emesh::open() skips them:
// the tests that need them check that it reads them and skip themselves, saying so, otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.h"
#include "emesh.h"
#include "test_meshes_obj.h"

namespace {

using cli_test::emesh;
using inkfin_test::fresh_dir;
using inkfin_test::list_dir;
using inkfin_test::read_file;
using inkfin_test::write_file;

constexpr double kPi = 3.14159265358979323846;

std::string baked_cube(const std::string& dir) {
    write_file(dir + "/cube.obj", inkfin_test::kCubeObj);
    const auto r = cli_test::inkbake({dir + "/cube.obj", "-o", dir + "/cube.emesh"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir + "/cube.emesh";
}

// A refusal: exit 1, exactly one line, which names the file and says `what`; the output that was
// there is untouched and nothing else appeared beside it.
void expect_refused(const std::vector<std::string>& args, const std::string& input, const std::string& output,
                    const std::string& what) {
    const std::string dir = output.substr(0, output.rfind('/'));
    write_file(output, "keep");
    const std::vector<std::string> before = list_dir(dir);
    const auto r = emesh(args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "emesh: error: " + input + ": " + what + "\n");
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(read_file(output), "keep");
    EXPECT_EQ(list_dir(dir), before);
}

TEST(EmeshExportTime, AStillFileHasNoAnimation) {
    const std::string dir = fresh_dir("export_time_still");
    const std::string cube = baked_cube(dir);
    const std::string out = dir + "/out.obj";
    expect_refused({"export", cube, out, "--time", "0.5"}, cube, out, "has no animation (--time poses an animated file's clip)");
    expect_refused({"export", cube, out, "--clip", "0", "--time", "0"}, cube, out,
                   "has no animation (--time poses an animated file's clip)");
    // Without --time, the rest pose as before.
    const auto r = emesh({"export", cube, out});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_file(out), "keep");
}

TEST(EmeshExportTime, ATimeThatIsNoFiniteNumberIsRefused) {
    const std::string dir = fresh_dir("export_time_nan");
    const std::string cube = baked_cube(dir);
    const std::string out = dir + "/out.obj";
    for (const char* t : {"nan", "inf", "-inf", "1e999", "", "1s", " 1", "0x"})
        expect_refused({"export", cube, out, "--time", t}, cube, out,
                       std::string("--time: expected a finite number of seconds, got '") + t + "'");
}

TEST(EmeshExportTime, AClipNeedsATime) {
    const std::string dir = fresh_dir("export_clip_alone");
    const std::string cube = baked_cube(dir);
    write_file(dir + "/out.obj", "keep");
    const auto r = emesh({"export", cube, dir + "/out.obj", "--clip", "0"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "emesh: error: --clip requires --time (see --help)\n");
    EXPECT_EQ(read_file(dir + "/out.obj"), "keep");
}

// The bytes of an array, as a section.
template <class T>
emesh::SectionSource section(uint32_t tag, const std::vector<T>& items, uint32_t stride = sizeof(T)) {
    return {tag, stride, uint64_t(items.size()) * sizeof(T) / stride, items.data()};
}

// The cube with one node (at rest the identity), one joint on it every vertex follows, and two
// clips: "Turn" turns the node from 0° to 90° about z over 1 s (LINEAR), "Lift" moves it from 0
// to (0, 0, 4) over 2 s (LINEAR). BIND is VERT, RBND the render normals: the rest pose is VERT.
struct AnimatedCube {
    std::string path;
    std::vector<emesh::Vertex> rest;  // VERT of the file
};

AnimatedCube animated_cube(const std::string& dir) {
    const std::string still = baked_cube(dir);
    emesh::MappedFile file;
    EXPECT_FALSE(file.map(still));
    emesh::View view;
    EXPECT_FALSE(emesh::open(file.data(), file.size(), view));

    std::vector<emesh::Node> nodes(1);
    nodes[0] = {emesh::kNoIndex, {0, 0, 0}, {0, 0, 0, 1}, {1, 1, 1}, 0};
    std::vector<emesh::Joint> joints(1);
    joints[0].node = 0;
    for (int i = 0; i < 16; ++i) joints[0].inverse_bind[i] = i % 5 == 0 ? 1.0f : 0.0f;
    const std::vector<emesh::Influence> skin(view.vertices.size, emesh::Influence{0, 1.0f});
    const std::vector<emesh::Vertex> bind(view.vertices.begin(), view.vertices.end());
    std::vector<emesh::Vec3> render_bind;
    for (const emesh::Vertex& r : view.render_vertices) render_bind.push_back({{r.normal[0], r.normal[1], r.normal[2]}});
    const float s45 = float(std::sin(kPi / 4)), c45 = float(std::cos(kPi / 4));
    const std::vector<float> keys = {0, 1, 0, 0, 0, 1, 0, 0, s45, c45,  // Turn: times, two quaternions
                                     0, 2, 0, 0, 0, 0, 0, 4};           // Lift: times, two translations
    const std::vector<emesh::Sampler> samplers = {{1, 2, 0, 4}, {1, 2, 10, 3}};
    const std::vector<emesh::Channel> channels = {{0, 1, 0, 0}, {0, 0, 1, 0}};
    const std::vector<emesh::Clip> clips = {{0, 1, 1.0f, 0}, {1, 1, 2.0f, 0}};

    nlohmann::json meta = nlohmann::json::parse(std::string(view.metadata.data, view.metadata.size));
    meta["clips"] = {"Turn", "Lift"};
    const std::string meta_text = meta.dump();

    emesh::WriteInput input{};
    for (const emesh::SectionEntry& e : view.sections) {
        if (e.tag == emesh::kTagMetadata || e.tag == emesh::kTagRenderVertices || e.tag == emesh::kTagRenderMap ||
            e.tag == emesh::kTagRenderTriangles)
            continue;
        input.sections.push_back({e.tag, e.stride, e.count, view.payload(e)});
    }
    input.sections.push_back({emesh::kTagMetadata, 1, meta_text.size(), meta_text.data()});
    input.sections.push_back(section(emesh::kTagNodes, nodes));
    input.sections.push_back(section(emesh::kTagJoints, joints));
    input.sections.push_back(section(emesh::kTagSkin, skin));
    input.sections.push_back(section(emesh::kTagBind, bind));
    if (!render_bind.empty()) input.sections.push_back(section(emesh::kTagRenderBind, render_bind));
    input.sections.push_back(section(emesh::kTagClips, clips));
    input.sections.push_back(section(emesh::kTagChannels, channels));
    input.sections.push_back(section(emesh::kTagSamplers, samplers));
    input.sections.push_back(section(emesh::kTagKeys, keys));
    input.render_vertices = view.render_vertices;
    input.render_map = view.render_map;
    input.render_triangles = view.render_triangles;
    for (int i = 0; i < 3; ++i) {
        input.bbox_min[i] = view.header->bbox_min[i];
        input.bbox_max[i] = view.header->bbox_max[i];
    }
    input.radius = view.header->radius;
    AnimatedCube cube;
    cube.path = dir + "/animated.emesh";
    const std::vector<uint8_t> bytes = emesh::serialize(input);
    write_file(cube.path, std::string(bytes.begin(), bytes.end()));
    cube.rest = bind;
    return cube;
}

// Whether this build's reader reads the animation sections (the other half of issue 14).
bool reader_reads_animation(const std::string& path) {
    emesh::MappedFile file;
    emesh::View view;
    return !file.map(path) && !emesh::open(file.data(), file.size(), view) && view.animated() && !view.clips.empty();
}

#define SKIP_WITHOUT_ANIMATION_READER(path)                                                                 \
    if (!reader_reads_animation(path))                                                                      \
    GTEST_SKIP() << "emesh::open() does not read the 1.4 animation sections yet (the reader is on branch " \
                    "animbake): nothing to pose"

// The "v" and "vn" lines of an OBJ.
void read_obj(const std::string& text, std::vector<std::array<double, 3>>& v, std::vector<std::array<double, 3>>& vn) {
    std::istringstream in(text);
    std::string keyword;
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::array<double, 3> xyz{};
        if (!(words >> keyword) || (keyword != "v" && keyword != "vn")) continue;
        words >> xyz[0] >> xyz[1] >> xyz[2];
        (keyword == "v" ? v : vn).push_back(xyz);
    }
}

TEST(EmeshExportTime, AClipTheFileLacksIsRefusedWithItsClips) {
    const std::string dir = fresh_dir("export_time_clip");
    const AnimatedCube cube = animated_cube(dir);
    SKIP_WITHOUT_ANIMATION_READER(cube.path);
    const std::string out = dir + "/out.obj";
    for (const char* clip : {"Walk", "2", "turn"})
        expect_refused({"export", cube.path, out, "--clip", clip, "--time", "0.5"}, cube.path, out,
                       std::string("has no clip '") + clip + "' (its clips: 0 \"Turn\", 1 \"Lift\")");
}

// Turn at 0.5 s: every vertex and normal turned 45° about z; Lift at 1 s (by name and by index):
// moved (0, 0, 2), normals as they were; before and after the keys, clamped.
TEST(EmeshExportTime, ThePosedMeshIsTheClipAtThatTime) {
    const std::string dir = fresh_dir("export_time_posed");
    const AnimatedCube cube = animated_cube(dir);
    SKIP_WITHOUT_ANIMATION_READER(cube.path);
    struct Case {
        std::vector<std::string> clip;
        const char* time;
        double degrees;
        double lift;
    };
    const Case cases[] = {{{}, "0.5", 45, 0},          {{"--clip", "Turn"}, "7", 90, 0}, {{"--clip", "0"}, "-1", 0, 0},
                          {{"--clip", "Lift"}, "1", 0, 2}, {{"--clip", "1"}, "1.5", 0, 3}};
    for (const Case& c : cases) {
        std::vector<std::string> args = {"export", cube.path, dir + "/posed.obj", "--time", c.time};
        args.insert(args.end(), c.clip.begin(), c.clip.end());
        const auto r = emesh(args);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        std::vector<std::array<double, 3>> v, vn;
        read_obj(read_file(dir + "/posed.obj"), v, vn);
        ASSERT_EQ(v.size(), cube.rest.size());
        ASSERT_EQ(vn.size(), cube.rest.size());
        const double a = c.degrees * kPi / 180, ca = std::cos(a), sa = std::sin(a);
        for (size_t i = 0; i < v.size(); ++i) {
            const float* p = cube.rest[i].position;
            const float* n = cube.rest[i].normal;
            const std::string what = std::string("time ") + c.time + ", vertex " + std::to_string(i);
            EXPECT_NEAR(v[i][0], ca * p[0] - sa * p[1], 1e-6) << what;
            EXPECT_NEAR(v[i][1], sa * p[0] + ca * p[1], 1e-6) << what;
            EXPECT_NEAR(v[i][2], p[2] + c.lift, 1e-6) << what;
            EXPECT_NEAR(vn[i][0], ca * n[0] - sa * n[1], 1e-6) << what;
            EXPECT_NEAR(vn[i][1], sa * n[0] + ca * n[1], 1e-6) << what;
            EXPECT_NEAR(vn[i][2], n[2], 1e-6) << what;
        }
    }
}

// The hand-built file itself: what the writer of this build makes of it (the sections are there
// to be read, whatever the reader does with them).
TEST(EmeshExportTime, TheAnimatedFileHoldsItsSections) {
    const std::string dir = fresh_dir("export_time_sections");
    const AnimatedCube cube = animated_cube(dir);
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(cube.path));
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size(), view));
    for (uint32_t tag : {emesh::kTagNodes, emesh::kTagJoints, emesh::kTagSkin, emesh::kTagBind, emesh::kTagClips,
                         emesh::kTagChannels, emesh::kTagSamplers, emesh::kTagKeys})
        EXPECT_NE(view.find(tag), nullptr) << emesh::tag_name(tag);
}

}  // namespace
