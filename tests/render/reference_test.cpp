// Real meshes against stored pictures (tests/render/reference/), so that an unintended change
// to the look fails. The tolerance is for llvmpipe versions and CPUs: at most 0.1% of the pixels
// (65 of 256x256) may differ by more than 64 levels, a few one-pixel shifts of a stroke or of
// the shadow line. Measured on Spot: --alpha 0.37 instead of 0.35 moves 0.3%, --line-width 2.5
// instead of 2 moves 0.35%, one degree of view 0.9%; the same settings move nothing. To accept a new look on purpose, run the test with
// INKFIN_UPDATE_REFERENCES=1 and look at the pictures before committing them.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "baked_meshes.h"
#include "render_harness.h"

namespace inkfin_test {

namespace {

std::string bake(const std::string& source, const std::string& name) {
    if (!file_exists(inkbake_path()) || !file_exists(source)) return "";
    const std::string out = scratch_dir() + name;
    RunResult run = run_program(inkbake_path(), {source, "-o", out});
    if (run.exit_code != 0) {
        ADD_FAILURE() << "inkbake " << source << ": " << run.stderr_text;
        return "";
    }
    return out;
}

void copy_file(const std::string& from, const std::string& to) {
    std::filesystem::create_directories(std::filesystem::path(to).parent_path());
    std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
}

void expect_matches_reference(const std::string& mesh, const std::vector<std::string>& view,
                              const std::string& reference_name) {
    // The program's own PNG: these pictures are what a user gets from the command line.
    const std::string out = scratch_dir() + reference_name;
    std::vector<std::string> args = {mesh, "--headless", "-o", out, "--size", "256x256"};
    args.insert(args.end(), view.begin(), view.end());
    RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const std::string reference = std::string(INKFIN_RENDER_REFERENCE_DIR) + "/" + reference_name;
    if (std::getenv("INKFIN_UPDATE_REFERENCES")) {
        copy_file(out, reference);
        GTEST_SKIP() << "wrote " << reference;
    }
    const Picture expected = read_png(reference);
    ASSERT_GT(expected.width, 0) << "no reference picture " << reference;
    const Picture actual = read_png(out);
    const long differing = count_differing(expected, actual, 64);
    ASSERT_GE(differing, 0) << "size differs from the reference";
    EXPECT_LE(differing, long(0.001 * expected.width * expected.height))
        << differing << " pixels differ from " << reference << "; this run's picture is " << out;
}

}  // namespace

const std::string& baked_spot() {
    static const std::string path = bake(std::string(INKFIN_TESTS_DIR) + "/../samples/spot.obj", "spot.emesh");
    return path;
}

const std::string& baked_beetle() {
    static const std::string path = bake(std::string(INKFIN_TESTDATA_DIR) + "/real/beetle.obj", "beetle.emesh");
    return path;
}

namespace {

TEST(RenderReference, Spot) {
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake is not built";
    expect_matches_reference(baked_spot(), {"--view", "140,20", "--line-width", "2"}, "spot_256.png");
}

TEST(RenderReference, SpotOutlineAloneWithCreases) {
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake is not built";
    expect_matches_reference(baked_spot(), {"--view", "-60,25", "--passes", "outline", "--crease-angle", "50"},
                             "spot_outline_256.png");
}

// Open and non-manifold: boundary fins are always drawn, the inside is lit as the outside.
TEST(RenderReference, BeetleFromSharedTestdata) {
    if (baked_beetle().empty()) GTEST_SKIP() << "inkbake or ../shared/testdata/real/beetle.obj is missing";
    expect_matches_reference(baked_beetle(), {"--view", "30,30", "--line-width", "2"}, "beetle_256.png");
}

}  // namespace
}  // namespace inkfin_test
