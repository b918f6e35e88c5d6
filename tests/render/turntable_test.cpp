// inkview --headless --turntable N (issue 16): N frames around the model, as numbered PNGs or a
// video encoded by ffmpeg. Frame k is the plain render at --view's azimuth plus 360 k / N (drawn
// separately here, so a wrong step or a wrong start shows); the videos are counted by ffprobe;
// refused outputs leave nothing behind and existing files as they were.
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "baked_meshes.h"
#include "render_harness.h"

namespace inkfin_test {
namespace {

std::string fresh_folder(const std::string& name) {
    const std::string dir = scratch_dir() + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}


std::vector<std::string> args_for(const std::string& out, const std::vector<std::string>& extra,
                                  const std::string& size = "160x120") {
    // Spot (the bundled cow): no symmetry, so every frame of a turn differs.
    std::vector<std::string> args = {baked_spot(), "--headless", "-o", out, "--size", size, "--line-width", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

// ffprobe's count of decoded frames and the stream's size: "160,120,12".
std::string probe(const std::string& video) {
    const std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=width,height,nb_read_frames -of csv=p=0 '" + video + "'";
    std::string out;
    if (FILE* pipe = popen(command.c_str(), "r")) {
        char buffer[256];
        while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
        pclose(pipe);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

size_t files_in(const std::string& dir) {
    size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

TEST(Turntable, TwelveNumberedFramesEachTheViewTurnedByThirtyDegrees) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake is not built";
    const std::string dir = fresh_folder("turntable_png");
    const RunResult run = run_inkview(args_for(dir + "/spin_%03d.png", {"--turntable", "12", "--view", "20,15"}));
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    EXPECT_TRUE(run.stderr_text.empty()) << "quiet off a terminal: " << run.stderr_text;
    EXPECT_EQ(files_in(dir), 12u);
    std::vector<Picture> frames;
    for (int k = 0; k < 12; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "/spin_%03d.png", k);
        frames.push_back(read_png(dir + name));
        ASSERT_EQ(frames.back().width, 160) << name;
        ASSERT_EQ(frames.back().height, 120) << name;
    }
    for (int k = 0; k < 12; ++k)
        for (int j = k + 1; j < 12; ++j)
            EXPECT_GT(count_differing(frames[size_t(k)], frames[size_t(j)], 16), 0) << "frames " << k << " and " << j;
    for (int k : {0, 1, 3, 7}) {
        const std::string plain = dir + "/../turntable_plain_" + std::to_string(k) + ".png";
        const std::string view = std::to_string(20 + 30 * k) + ",15";
        const RunResult single = run_inkview(args_for(plain, {"--view", view}));
        ASSERT_EQ(single.exit_code, 0) << single.stderr_text;
        EXPECT_EQ(count_differing(frames[size_t(k)], read_png(plain), 0), 0) << "frame " << k << " is --view " << view;
    }
}

TEST(Turntable, Mp4AndGifAreTwelveFramesOfThePicturesSize) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake is not built";
    const std::string dir = fresh_folder("turntable_video");
    for (const char* name : {"/spin.mp4", "/spin.gif"}) {
        const RunResult run = run_inkview(args_for(dir + name, {"--turntable", "12", "--fps", "12"}));
        ASSERT_EQ(run.exit_code, 0) << name << ": " << run.stderr_text;
        EXPECT_EQ(probe(dir + name), "160,120,12") << name;
    }
    EXPECT_EQ(files_in(dir), 2u) << "no temporary left beside the videos";
}

TEST(Turntable, RefusedOutputsNameTheProblemAndWriteNothing) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake is not built";
    const std::string dir = fresh_folder("turntable_refused");
    const struct {
        std::vector<std::string> extra;
        std::string out, message, size = "160x120";
    } cases[] = {
        {{"--turntable", "3"}, "spin.png", "no frame number in the name"},
        {{"--turntable", "3"}, "spin_%d_%d.png", "more than one frame number"},
        {{"--turntable", "3"}, "spin_%x.png", "'%x' is not a frame number"},
        {{"--turntable", "3"}, "spin_%d.jpg", "must be numbered PNGs (spin_%03d.png) or a video (.mp4, .gif)"},
        {{"--turntable", "3"}, "odd.mp4", "needs an even width and height, got 161x120", "161x120"},
        {{}, "spin_%03d.png", "holds a frame number: that is for --turntable N"},
        {{"--fps", "10"}, "one.png", "--fps is for --turntable"},
        {{"--turntable", "0"}, "spin_%d.png", "--turntable: must be from 1 to 100000, got 0"},
    };
    for (const auto& c : cases) {
        const RunResult run = run_inkview(args_for(dir + "/" + c.out, c.extra, c.size));
        EXPECT_EQ(run.exit_code, 1) << c.out;
        EXPECT_NE(run.stderr_text.find(c.message), std::string::npos) << c.out << ": " << run.stderr_text;
    }
    EXPECT_EQ(files_in(dir), 0u);
}

TEST(Turntable, WithoutFfmpegAVideoIsRefusedNamingThePackage) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (baked_spot().empty()) GTEST_SKIP() << "inkbake is not built";
    const std::string dir = fresh_folder("turntable_no_ffmpeg");
    const std::string empty_path = fresh_folder("turntable_empty_path");
    const RunResult run = run_program(inkview_path(), args_for(dir + "/spin.mp4", {"--turntable", "3"}),
                                      "env PATH=" + empty_path);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.stderr_text.find("ffmpeg is not installed (Debian package ffmpeg)"), std::string::npos) << run.stderr_text;
    EXPECT_EQ(files_in(dir), 0u);
}

TEST(Turntable, AFailedRunLeavesExistingFramesAsTheyWere) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    const std::string dir = fresh_folder("turntable_kept");
    write_file(dir + "/spin_000.png", "an older frame");
    write_file(dir + "/broken.emesh", "not an emesh file");
    const RunResult run = run_program(inkview_path(), {dir + "/broken.emesh", "--headless", "--turntable", "3", "-o",
                                                       dir + "/spin_%03d.png"});
    EXPECT_EQ(run.exit_code, 3) << run.stderr_text;
    EXPECT_EQ(read_file(dir + "/spin_000.png"), "an older frame");
    EXPECT_EQ(files_in(dir), 2u);
}

}  // namespace
}  // namespace inkfin_test
