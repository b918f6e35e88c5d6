// The settings panel under Xvfb, and --print-settings end to end: the window with its panel shows
// it (and only where it is), a click on a widget goes through ImGui into the settings and draws
// exactly what the flag draws, and the command line the program prints draws the same PNG again.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render_harness.h"
#include "run_command.h"

namespace inkfin_test {
namespace {

// Tall enough for the panel's Look section to be in sight without scrolling: a click needs its
// widget on the screen.
const char* const kXvfb = "xvfb-run -a -s '-screen 0 800x1000x24'";
const std::vector<std::string> kWindow = {"--size", "640x900", "--view", "30,20"};

// The last line of `text` that starts with "inkview " (the printed command), without its newline.
std::string printed_command(const std::string& text) {
    std::string found;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        if (line.rfind("inkview ", 0) == 0) found = line;
        start = end + 1;
    }
    return found;
}

// The printed command's words without the program's name, -o's file replaced by `output`.
std::vector<std::string> command_args(const std::string& command, const std::string& output) {
    std::vector<std::string> words = shell_words(command);
    EXPECT_FALSE(words.empty());
    if (words.empty()) return words;
    words.erase(words.begin());
    for (size_t i = 0; i + 1 < words.size(); ++i)
        if (words[i] == "-o") words[i + 1] = output;
    return words;
}

std::string read_file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Shot {
    RunResult run;
    Picture picture;
};

// The window on the sphere with `extra`, the key script `keys` (INKFIN_TEST_KEYS), and its
// last frame.
Shot window_shot(const std::vector<std::string>& extra, const std::string& keys, const std::string& name) {
    const std::string shot = scratch_dir() + name + ".png";
    std::remove(shot.c_str());
    std::vector<std::string> args = {sphere_file(), "--screenshot", shot, "--frames", keys.empty() ? "2" : "1000"};
    args.insert(args.end(), kWindow.begin(), kWindow.end());
    args.insert(args.end(), extra.begin(), extra.end());
    Shot result;
    result.run = run_program(inkview_path(), args, keys.empty() ? kXvfb : "env INKFIN_TEST_KEYS='" + keys + "' " + kXvfb);
    if (file_exists(shot)) result.picture = read_png(shot);
    return result;
}

Picture headless(const std::vector<std::string>& extra, const std::string& name) {
    const std::string out = scratch_dir() + name + ".png";
    std::vector<std::string> args = {sphere_file(), "--headless", "-o", out};
    args.insert(args.end(), kWindow.begin(), kWindow.end());
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult run = run_inkview(args);
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    return read_png(out);
}

double luminance(const Picture& p, int x, int y) {
    const uint8_t* px = p.at(x, y);
    return 0.299 * px[0] + 0.587 * px[1] + 0.114 * px[2];
}

// GLX (the window) and EGL (headless) draw the same picture but for a level at a few pixels at
// this size (at 256 x 256 none; window_test.cpp): the window is compared with the window exactly,
// with headless within a level.
constexpr int kGlxToEglLevels = 1;

// The panel is drawn over the picture's top left and nowhere else: the window with it differs
// from the window without it only inside the panel's column, and there it is the panel's dark
// ground (not the paper, not ink shapes).
TEST(InkviewPanel, TheWindowShowsThePanelAndOnlyWhereItIs) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const Shot without = window_shot({"--panel", "off"}, "", "panel_off");
    ASSERT_EQ(without.run.exit_code, 0) << without.run.stderr_text;
    const Picture& expected = without.picture;
    EXPECT_EQ(count_differing(expected, headless({}, "panel_headless"), kGlxToEglLevels), 0);

    const Shot with = window_shot({}, "", "panel_on");
    ASSERT_EQ(with.run.exit_code, 0) << with.run.stderr_text;
    ASSERT_EQ(with.picture.width, 640);
    int min_x = with.picture.width, max_x = -1, min_y = with.picture.height, max_y = -1;
    long differing = 0;
    for (int y = 0; y < with.picture.height; ++y)
        for (int x = 0; x < with.picture.width; ++x) {
            if (std::abs(luminance(with.picture, x, y) - luminance(expected, x, y)) < 1.0) continue;
            ++differing;
            min_x = std::min(min_x, x), max_x = std::max(max_x, x);
            min_y = std::min(min_y, y), max_y = std::max(max_y, y);
        }
    ASSERT_GT(differing, 0) << "the panel is not in the screenshot";
    EXPECT_LE(max_x, 340) << "the panel is 320 px wide at 8 px from the left";
    EXPECT_LE(min_x, 10);
    EXPECT_LE(min_y, 10);
    EXPECT_GT(max_y, 200) << "the panel lists the settings down the window";
    // Its ground: mostly dark gray in its middle, where the paper was white.
    long dark = 0, total = 0;
    for (int y = 40; y < 200; ++y)
        for (int x = 20; x < 300; ++x, ++total) dark += luminance(with.picture, x, y) < 90.0;
    EXPECT_GT(dark, total * 6 / 10) << dark << " of " << total;
}

// Clicks on the panel's widgets (through ImGui: the mouse over three frames) change the picture
// exactly as the flags do in the window: the shadow pass's box, the creases' box, and the shadow
// cutoff's slider at its middle (the middle of -1..1 is 0). Tab hides the panel for the
// comparison. The command line printed when the window closes (--print-settings) draws the same
// picture headless.
TEST(InkviewPanel, ClicksChangeThePictureAsTheFlagsDoAndThePrintedCommandDrawsIt) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const Shot clicked =
        window_shot({"--print-settings"}, "click:--passes:shadow click:--creases click:--alpha Tab", "panel_clicks");
    ASSERT_EQ(clicked.run.exit_code, 0) << clicked.run.stderr_text;
    const std::vector<std::string> as_flags = {"--passes", "fill,outline,shadow", "--creases", "off", "--alpha", "0"};
    std::vector<std::string> window_flags = as_flags;
    window_flags.insert(window_flags.end(), {"--panel", "off"});
    const Shot by_flags = window_shot(window_flags, "", "panel_flags");
    ASSERT_EQ(by_flags.run.exit_code, 0) << by_flags.run.stderr_text;
    const Picture& flags = by_flags.picture;
    const Picture untouched = headless({}, "panel_untouched");
    EXPECT_GT(count_differing(flags, untouched, 0), 1000) << "the clicked settings change the picture";
    EXPECT_EQ(count_differing(clicked.picture, flags, 0), 0);

    const std::string command = printed_command(clicked.run.stdout_text);
    ASSERT_FALSE(command.empty()) << clicked.run.stdout_text;
    EXPECT_NE(command.find("--passes fill,outline,shadow"), std::string::npos) << command;
    EXPECT_NE(command.find("--creases off"), std::string::npos) << command;
    EXPECT_NE(command.find("--size 640x900"), std::string::npos) << command;
    const std::string again = scratch_dir() + "panel_printed.png";
    const RunResult run = run_inkview(command_args(command, again));
    ASSERT_EQ(run.exit_code, 0) << command << "\n" << run.stderr_text;
    EXPECT_EQ(count_differing(read_png(again), headless(as_flags, "panel_flags_headless"), 0), 0) << command;
    EXPECT_EQ(count_differing(read_png(again), clicked.picture, kGlxToEglLevels), 0) << command;
}

// A click on a widget the panel does not show is the script's error, not a silent pass.
TEST(InkviewPanel, AClickOnAMissingWidgetIsRefused) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const Shot run = window_shot({}, "click:--no-such", "panel_missing");
    EXPECT_NE(run.run.exit_code, 0);
    EXPECT_NE(run.run.stderr_text.find("the panel shows no widget '--no-such'"), std::string::npos) << run.run.stderr_text;
    // The View section starts folded: its widgets cannot be clicked until it is opened.
    const Shot folded = window_shot({}, "click:--ortho", "panel_folded");
    EXPECT_NE(folded.run.exit_code, 0);
    EXPECT_NE(folded.run.stderr_text.find("the panel shows no widget '--ortho' (folded"), std::string::npos)
        << folded.run.stderr_text;
}

// Headless --print-settings: the command printed draws the same PNG, byte for byte, from
// settings given in every form (a view, a light, numbers no short decimal says, a pan).
TEST(InkviewPrintSettings, TheHeadlessCommandDrawsTheSamePngAgain) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    const std::string first = scratch_dir() + "print_first.png";
    std::vector<std::string> args = {sphere_file(), "--headless", "-o", first, "--size", "200x160", "--view",
                                     "-33.3,12.5", "--light", "0.3,-0.2,1", "--alpha", "0.123456789",
                                     "--pan", "0.1,-0.05", "--passes", "fill,outline,shadow", "--ragged", "0.4,0.07",
                                     "--line-width", "2.25", "--background", "f0e8d0", "--print-settings"};
    const RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const std::string command = printed_command(run.stdout_text);
    ASSERT_FALSE(command.empty()) << run.stdout_text;
    EXPECT_NE(command.find(" -o " + first), std::string::npos) << command;
    const std::string second = scratch_dir() + "print_second.png";
    const RunResult again = run_inkview(command_args(command, second));
    ASSERT_EQ(again.exit_code, 0) << command << "\n" << again.stderr_text;
    EXPECT_EQ(read_file_bytes(first), read_file_bytes(second)) << command;
    const Picture plain = read_png(first);
    EXPECT_EQ(plain.width, 200);
}

}  // namespace
}  // namespace inkfin_test
