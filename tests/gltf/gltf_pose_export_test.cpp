// `emesh export BAKED OUT.obj --clip N --time T` of the shared test data's skinned and morphing
// samples against the pose worked out independently from the glTF file (independent_gltf_pose.h):
// every exported vertex within 1e-5 of the posed model's bounding-box diagonal, at times before
// the first key, exactly at keys, between keys and after the last key of every clip.
//
// The bake welds vertices by position, so each exported vertex is matched to the source vertices
// by the rest pose (export without --time against the independent rest pose); where several
// source vertices weld into one with different skin data (RiggedSimple's 122), the bake keeps the
// first one's (README, Bake), so the posed vertex is compared against the first matching source
// vertex in source order. inkbake's default (--up y) applies no transform, so none is applied here.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "independent_gltf_pose.h"
#include "run_command.h"

namespace {

using pose_check::GltfPose;
using pose_check::Vec3;

constexpr double kTolerance = 1e-5;  // of the bounding-box diagonal

std::string testdata(const std::string& relative) { return std::string(INKFIN_TESTDATA_DIR) + "/" + relative; }

double distance(const Vec3& a, const Vec3& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double diagonal(const std::vector<Vec3>& points) {
    Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (const Vec3& p : points)
        for (size_t a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
        }
    return distance(lo, hi);
}

// The `v` lines of an OBJ.
std::vector<Vec3> obj_vertices(const std::string& text) {
    std::vector<Vec3> out;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.compare(0, 2, "v ") != 0) continue;
        std::istringstream fields(line.substr(2));
        Vec3 p{};
        fields >> p[0] >> p[1] >> p[2];
        out.push_back(p);
    }
    return out;
}

// A key-representable time: the float it rounds to, written in the shortest form that reads back
// as that float (emesh places --time among the f32 keys as the f32 it rounds to, pose.h), so both
// sides evaluate exactly the same instant, also a STEP sampler exactly at a key.
struct Instant {
    double seconds;
    std::string text;
    std::string what;
};
Instant instant(double seconds, const std::string& what) {
    const float f = float(seconds);
    char digits[32];
    const auto r = std::to_chars(digits, digits + sizeof digits, f);
    return {double(f), std::string(digits, r.ptr), what};
}

// Before the first key, at the first, at a middle key, a third of the way and half-way between
// two keys, at the last key, and after it.
std::vector<Instant> instants_of(const std::vector<double>& keys) {
    const size_t n = keys.size(), mid = n / 2, between = n >= 2 ? (n - 1) / 3 : 0;
    std::vector<Instant> out = {instant(keys.front() - 0.25, "before the first key"),
                                instant(keys.front(), "at the first key"),
                                instant(keys[mid], "at key " + std::to_string(mid))};
    if (n >= 2) {
        out.push_back(instant(keys[between] + (keys[between + 1] - keys[between]) / 3,
                              "a third past key " + std::to_string(between)));
        out.push_back(instant((keys[mid - (mid == n - 1)] + keys[mid + (mid != n - 1)]) / 2, "between keys"));
    }
    out.push_back(instant(keys.back(), "at the last key"));
    out.push_back(instant(keys.back() + 0.5, "after the last key"));
    return out;
}

struct Sample {
    const char* name;  // the test's name
    const char* file;
    size_t clips;  // how many clips the file has (glTF animations)
};

// Bakes `source`, exports its rest pose and every clip at every instant, and compares them.
void check_pose_export(const std::string& source, const Sample& sample) {
    const GltfPose gltf(source);
    ASSERT_EQ(gltf.clip_count(), sample.clips) << sample.file;

    const std::string dir = inkfin_test::fresh_dir("pose_export");
    const std::string baked = dir + "/baked.emesh";
    const auto bake = inkfin_test::run_command({inkfin_test::program("inkbake"), source, "-o", baked});
    ASSERT_EQ(bake.exit_code, 0) << bake.err;

    auto exported = [&](const std::vector<std::string>& extra) {
        std::vector<std::string> argv = {inkfin_test::program("emesh"), "export", baked, dir + "/out.obj"};
        argv.insert(argv.end(), extra.begin(), extra.end());
        const auto r = inkfin_test::run_command(argv);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return obj_vertices(inkfin_test::read_file(dir + "/out.obj"));
    };

    // The rest pose matches each exported vertex to the source vertices that welded into it.
    const std::vector<Vec3> rest = exported({});
    const std::vector<Vec3> source_rest = gltf.pose(-1, 0);
    ASSERT_FALSE(rest.empty());
    const double rest_diagonal = diagonal(source_rest);
    const double match_tolerance = kTolerance * rest_diagonal;
    // The source vertices within the tolerance of each exported vertex's rest position, in source
    // order: the bake welds them into it and gives it the first one's skin (README, Bake).
    // But the bake welds exactly, in float: source vertices whose skins differ can land a float's
    // rounding apart at rest (RiggedSimple's 888 and 889) and stay two exported vertices, which a
    // double evaluation cannot tell apart. Such a vertex (another exported vertex within the
    // tolerance: a "twin") is compared against the nearest of its candidates when posed; every
    // other vertex against the first candidate.
    std::vector<std::vector<size_t>> candidates(rest.size());
    std::vector<bool> twin(rest.size(), false);
    double worst_rest = 0;
    for (size_t v = 0; v < rest.size(); ++v) {
        double nearest = HUGE_VAL;
        for (size_t s = 0; s < source_rest.size(); ++s) {
            const double d = distance(rest[v], source_rest[s]);
            nearest = std::min(nearest, d);
            if (d <= match_tolerance) candidates[v].push_back(s);
        }
        for (size_t w = 0; w < rest.size(); ++w) twin[v] = twin[v] || (w != v && distance(rest[v], rest[w]) <= match_tolerance);
        worst_rest = std::max(worst_rest, nearest / rest_diagonal);
        ASSERT_FALSE(candidates[v].empty())
            << sample.file << ": exported rest vertex " << v << " (" << rest[v][0] << ", " << rest[v][1] << ", "
            << rest[v][2] << ") is " << nearest / rest_diagonal
            << " diagonals from every source vertex's independent rest position";
    }
    const size_t twins = size_t(std::count(twin.begin(), twin.end(), true));
    std::printf("[pose] %s rest: %zu exported vertices from %zu source vertices, worst %.3g diagonal, "
                "%zu twins\n",
                sample.file, rest.size(), source_rest.size(), worst_rest, twins);

    for (size_t clip = 0; clip < sample.clips; ++clip) {
        for (const Instant& at : instants_of(gltf.key_times(clip))) {
            const std::vector<Vec3> posed = exported({"--clip", std::to_string(clip), "--time", at.text});
            ASSERT_EQ(posed.size(), rest.size());
            const std::vector<Vec3> expected = gltf.pose(int(clip), at.seconds);
            const double posed_diagonal = diagonal(expected);
            double worst = 0, worst_nearest = 0;
            size_t worst_vertex = 0, worst_source = 0;
            for (size_t v = 0; v < posed.size(); ++v) {
                size_t nearest = candidates[v].front();
                for (size_t s : candidates[v])
                    if (distance(posed[v], expected[s]) < distance(posed[v], expected[nearest])) nearest = s;
                const size_t compared = twin[v] ? nearest : candidates[v].front();
                const double error = distance(posed[v], expected[compared]) / posed_diagonal;
                if (error > worst) {
                    worst = error;
                    worst_vertex = v;
                    worst_source = compared;
                }
                worst_nearest = std::max(worst_nearest, distance(posed[v], expected[nearest]) / posed_diagonal);
            }
            std::printf("[pose] %s clip %zu t=%s (%s): worst %.3g diagonal (against the nearest candidate %.3g)\n",
                        sample.file, clip, at.text.c_str(), at.what.c_str(), worst, worst_nearest);
            ::testing::Test::RecordProperty(std::string(sample.name) + "_clip" + std::to_string(clip) + "_t" + at.text,
                                            std::to_string(worst));
            const Vec3& got = posed[worst_vertex];
            const Vec3& want = expected[worst_source];
            EXPECT_LE(worst, kTolerance)
                << "FAIL: " << sample.file << " clip " << clip << " at t=" << at.text << " (" << at.what
                << "): exported vertex " << worst_vertex << " is (" << got[0] << ", " << got[1] << ", " << got[2]
                << "), source vertex " << worst_source << " posed independently (" << want[0] << ", " << want[1] << ", " << want[2] << "): "
                << worst << " diagonals apart";
        }
    }
}

class PoseExport : public ::testing::TestWithParam<Sample> {};

TEST_P(PoseExport, MatchesTheIndependentPoseAtEveryTime) {
    const std::string source = testdata(GetParam().file);
    if (!inkfin_test::file_exists(source)) GTEST_SKIP() << "test data not found: " << source;
    check_pose_export(source, GetParam());
}

// No sample at hand has a CUBICSPLINE sampler: simple_skin with its rotation keys made cubic,
// in-tangents and out-tangents that differ from key to key (and a rotation normalized after
// the Hermite step), in an external buffer beside a copy of its JSON.
TEST(PoseExportCubic, ACubicSplineRotationMatchesTheIndependentPose) {
    const std::string source = testdata("gltf/simple_skin.gltf");
    if (!inkfin_test::file_exists(source)) GTEST_SKIP() << "test data not found: " << source;
    nlohmann::json doc = nlohmann::json::parse(inkfin_test::read_file(source));
    nlohmann::json& sampler = doc["animations"][0]["samplers"][0];
    const size_t keys = doc["accessors"][size_t(sampler["input"])]["count"];
    std::vector<float> values;  // per key: in-tangent, value, out-tangent (VEC4 each)
    for (size_t k = 0; k < keys; ++k) {
        const double angle = 0.3 * double(k) - 0.8;  // rotations about z, half angle
        const float in[4] = {0.1f, 0.0f, float(0.4 + 0.05 * double(k)), -0.2f};
        const float value[4] = {0.0f, 0.0f, float(std::sin(angle)), float(std::cos(angle))};
        const float out[4] = {0.0f, -0.1f, float(0.6 - 0.07 * double(k)), 0.15f};
        values.insert(values.end(), in, in + 4);
        values.insert(values.end(), value, value + 4);
        values.insert(values.end(), out, out + 4);
    }
    const std::string dir = inkfin_test::fresh_dir("pose_cubic");
    inkfin_test::write_file(dir + "/cubic.bin", std::string(reinterpret_cast<const char*>(values.data()),
                                                            values.size() * sizeof(float)));
    const size_t buffer = doc["buffers"].size(), view = doc["bufferViews"].size(), accessor = doc["accessors"].size();
    doc["buffers"].push_back({{"uri", "cubic.bin"}, {"byteLength", values.size() * sizeof(float)}});
    doc["bufferViews"].push_back({{"buffer", buffer}, {"byteLength", values.size() * sizeof(float)}});
    doc["accessors"].push_back({{"bufferView", view}, {"componentType", 5126}, {"count", keys * 3}, {"type", "VEC4"}});
    sampler["output"] = accessor;
    sampler["interpolation"] = "CUBICSPLINE";
    inkfin_test::write_file(dir + "/cubic.gltf", doc.dump());
    check_pose_export(dir + "/cubic.gltf", Sample{"CubicSkin", "simple_skin.gltf made CUBICSPLINE", 1});
}

// Issue 14: welding by position stays the rule, so seams do not become false boundaries: every
// source position at rest (within the tolerance) is one exported vertex. The count of such
// positions is taken from the independent rest pose (a source vertex counts when no earlier one
// lies within the tolerance).
TEST_P(PoseExport, WeldsEachRestPositionIntoOneVertex) {
    const Sample sample = GetParam();
    const std::string source = testdata(sample.file);
    if (!inkfin_test::file_exists(source)) GTEST_SKIP() << "test data not found: " << source;
    const std::vector<Vec3> source_rest = GltfPose(source).pose(-1, 0);
    const double tolerance = kTolerance * diagonal(source_rest);
    size_t positions = 0;
    for (size_t s = 0; s < source_rest.size(); ++s) {
        bool seen = false;
        for (size_t e = 0; e < s && !seen; ++e) seen = distance(source_rest[s], source_rest[e]) <= tolerance;
        positions += !seen;
    }
    const std::string dir = inkfin_test::fresh_dir("pose_weld");
    const auto bake = inkfin_test::run_command({inkfin_test::program("inkbake"), source, "-o", dir + "/baked.emesh"});
    ASSERT_EQ(bake.exit_code, 0) << bake.err;
    const auto r = inkfin_test::run_command({inkfin_test::program("emesh"), "export", dir + "/baked.emesh", dir + "/rest.obj"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const size_t exported = obj_vertices(inkfin_test::read_file(dir + "/rest.obj")).size();
    std::printf("[weld] %s: %zu source rest positions, %zu exported vertices\n", sample.file, positions, exported);
    EXPECT_EQ(exported, positions)
        << "FAIL: " << sample.file << ": the bake keeps " << exported - std::min(exported, positions)
        << " more vertices than the source has rest positions: source vertices a float's rounding apart at rest "
           "(skinned with different weights) stay apart, and their seams become boundary edges";
}

// Fox: 3 LINEAR clips, skinned; RiggedSimple: STEP and LINEAR, 122 welded vertices whose skins
// differ; simple_skin: unnormalized rotation keys; AnimatedMorphCube: morph target weights.
const Sample kSamples[] = {{"Fox", "gltf/Fox.glb", 3},
                           {"RiggedSimple", "gltf/RiggedSimple.glb", 1},
                           {"SimpleSkin", "gltf/simple_skin.gltf", 1},
                           {"AnimatedMorphCube", "gltf/AnimatedMorphCube/AnimatedMorphCube.gltf", 1}};

std::string sample_name(const ::testing::TestParamInfo<Sample>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(SharedTestData, PoseExport, ::testing::ValuesIn(kSamples), sample_name);

}  // namespace
