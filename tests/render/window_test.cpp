// The window path under Xvfb: it opens, draws, saves its frame, and that frame is the headless
// picture of the same view (same renderer, same formats; GLX instead of EGL). Then the viewer
// is driven by the test-only key script (INKFIN_TEST_KEYS, see window_app.cpp) through what
// must not end it: a fin switch beyond the GL's buffer cap, reloads of a damaged, vanished or
// too large file. Each says so in one line and goes on drawing what it had.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <thread>

#include <gtest/gtest.h>

#include "emesh.h"
#include "in_process.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

const char* const kXvfb = "xvfb-run -a -s '-screen 0 640x480x24'";

TEST(InkviewWindow, ScreenshotUnderXvfbMatchesHeadless) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const std::vector<std::string> view = {"--size", "256x256", "--view", "30,20", "--line-width", "4"};

    const std::string headless = scratch_dir() + "window_headless.png";
    std::vector<std::string> args = {sphere_file(), "--headless", "-o", headless};
    args.insert(args.end(), view.begin(), view.end());
    RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;

    const std::string shot = scratch_dir() + "window_shot.png";
    args = {sphere_file(), "--screenshot", shot, "--frames", "3", "--panel", "off"};
    args.insert(args.end(), view.begin(), view.end());
    run = run_program(inkview_path(), args, kXvfb);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;

    const Picture a = read_png(headless), b = read_png(shot);
    ASSERT_EQ(b.width, 256);
    ASSERT_EQ(b.height, 256);
    // Same rasterizer (llvmpipe) behind both, so the same pixels are expected.
    EXPECT_EQ(count_differing(a, b, 0), 0);
}

// --- Driving the window ------------------------------------------------------------------------

const std::vector<std::string> kView = {"--size", "256x256", "--view", "30,20", "--line-width", "4"};

std::vector<uint8_t> read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// Replaces `path` by rename, as inkbake writes.
void replace_file(const std::string& path, const std::vector<uint8_t>& bytes) {
    const std::string temporary = path + ".new";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    ASSERT_EQ(std::rename(temporary.c_str(), path.c_str()), 0);
}

uint64_t edge_count_of(const std::string& path) {
    const std::vector<uint8_t> bytes = read_bytes(path);
    emesh::View view;
    EXPECT_FALSE(emesh::open(bytes.data(), bytes.size(), view));
    return view.evos.size;
}

// The headless picture of `mesh` in kView with `extra`: what the window must show.
Picture headless_picture(const std::string& mesh, const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> look(kView.begin(), kView.end());
    look.insert(look.end(), extra.begin(), extra.end());
    return draw_in_process(mesh, look, name);
}

struct WindowRun {
    RunResult result;
    Picture last_frame;  // the window's frame after the last key
};

// Opens the window on `mesh` under Xvfb with `extra`, presses `keys` (INKFIN_TEST_KEYS), and
// saves the frame after the last. With `change`, the script first waits at a known moment (after
// the first frame) while `change` runs, e.g. to replace the file before an R.
WindowRun drive_window(const std::string& mesh, const std::vector<std::string>& extra, const std::string& keys,
                       const std::string& env, const std::string& name,
                       const std::function<void()>& change = nullptr) {
    const std::string ready = scratch_dir() + name + ".ready", go = scratch_dir() + name + ".go";
    std::remove(ready.c_str());
    std::remove(go.c_str());
    const std::string script = change ? "touch:" + ready + " wait:" + go + " " + keys : keys;
    const std::string shot = scratch_dir() + name + ".png";
    std::remove(shot.c_str());
    std::vector<std::string> args = {mesh, "--screenshot", shot, "--frames", "1000", "--panel", "off"};
    args.insert(args.end(), kView.begin(), kView.end());
    args.insert(args.end(), extra.begin(), extra.end());

    std::atomic<bool> finished{false};
    std::thread changer([&] {
        if (!change) return;
        while (!finished && !file_exists(ready)) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        if (!file_exists(ready)) return;
        change();
        std::ofstream(go).put('\n');
    });
    WindowRun run;
    run.result = run_program(inkview_path(), args, "env INKFIN_TEST_KEYS='" + script + "' " + env + " " + kXvfb);
    finished = true;
    changer.join();
    run.last_frame = read_png(shot);
    return run;
}

// The lines of `text` that are inkview's error lines.
std::vector<std::string> error_lines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        if (line.find("inkview: error: ") != std::string::npos) lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

// Paper fins need 304 bytes per edge in one buffer, capped at 2 GiB; the test cap sits between
// the sphere's EVO section (72 bytes an edge, which must fit) and its paper corners. Before,
// the F key that asked for them ended the viewer with exit 4.
TEST(InkviewWindow, AFinSwitchBeyondTheBufferCapKeepsTheFinModeAndGoesOn) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const uint64_t edges = edge_count_of(sphere_file());
    const std::string cap = "INKFIN_TEST_BUFFER_LIMIT=" + std::to_string(edges * 150);
    // F after geometry is paper; the frame after it must be the geometry one again.
    const WindowRun run = drive_window(sphere_file(), {"--strokes", "segments", "--fins", "geometry"}, "F", cap, "fin_switch");
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    const std::vector<std::string> errors = error_lines(run.result.stderr_text);
    ASSERT_EQ(errors.size(), 1u) << run.result.stderr_text;
    EXPECT_EQ(errors[0].rfind("inkview: error: " + sphere_file() + ": too_large: --fins paper", 0), 0u) << errors[0];
    EXPECT_NE(errors[0].find(std::to_string(edges * 4 * 76) + " bytes"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("; kept geometry fins"), std::string::npos) << errors[0];
    ASSERT_EQ(run.last_frame.width, 256);
    EXPECT_EQ(count_differing(run.last_frame, headless_picture(sphere_file(), {"--strokes", "segments", "--fins", "geometry"}, "fin_geometry.png"), 0), 0);

    // Under the cap the same key does switch: the frame is the paper one (the same pixels, the
    // three modes agree), and nothing is said.
    const WindowRun fits = drive_window(sphere_file(), {"--strokes", "segments", "--fins", "geometry"}, "F", "", "fin_switch_fits");
    ASSERT_EQ(fits.result.exit_code, 0) << fits.result.stderr_text;
    EXPECT_TRUE(error_lines(fits.result.stderr_text).empty()) << fits.result.stderr_text;
    EXPECT_EQ(count_differing(fits.last_frame, headless_picture(sphere_file(), {"--strokes", "segments", "--fins", "paper"}, "fin_paper.png"), 0), 0);
}

// R on a file that was replaced by a damaged one (one payload byte flipped: its hash fails), or
// that vanished: one line, and the window keeps drawing the mesh it had. A replacement that is
// a valid other mesh is drawn: the last frame does follow reloads.
TEST(InkviewWindow, AReloadOfADamagedOrVanishedFileKeepsTheMeshShown) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const std::vector<uint8_t> sphere = read_bytes(sphere_file());
    const Picture sphere_picture = headless_picture(sphere_file(), {}, "reload_sphere.png");
    const std::string input = scratch_dir() + "reloaded.emesh";

    std::vector<uint8_t> damaged = sphere;
    emesh::View view;
    ASSERT_FALSE(emesh::open(damaged.data(), damaged.size(), view));
    damaged[size_t(reinterpret_cast<const uint8_t*>(view.evos.data) - damaged.data()) + 4] ^= 0x01;
    replace_file(input, sphere);
    WindowRun run = drive_window(input, {}, "R", "", "reload_damaged", [&] { replace_file(input, damaged); });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    std::vector<std::string> errors = error_lines(run.result.stderr_text);
    ASSERT_EQ(errors.size(), 1u) << run.result.stderr_text;
    EXPECT_EQ(errors[0].rfind("inkview: error: " + input + ": hash_mismatch: section 3 (EVOS)", 0), 0u) << errors[0];
    EXPECT_NE(errors[0].find("; kept the previous mesh"), std::string::npos) << errors[0];
    EXPECT_EQ(count_differing(run.last_frame, sphere_picture, 0), 0);

    replace_file(input, sphere);
    run = drive_window(input, {}, "R", "", "reload_vanished", [&] { std::remove(input.c_str()); });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    errors = error_lines(run.result.stderr_text);
    ASSERT_EQ(errors.size(), 1u) << run.result.stderr_text;
    EXPECT_EQ(errors[0].rfind("inkview: error: " + input + ": ", 0), 0u) << errors[0];
    EXPECT_NE(errors[0].find("; kept the previous mesh"), std::string::npos) << errors[0];
    EXPECT_EQ(count_differing(run.last_frame, sphere_picture, 0), 0);

    replace_file(input, sphere);
    const std::vector<uint8_t> cube = read_bytes(cube_file());
    run = drive_window(input, {}, "R", "", "reload_valid", [&] { replace_file(input, cube); });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    EXPECT_TRUE(error_lines(run.result.stderr_text).empty()) << run.result.stderr_text;
    EXPECT_EQ(count_differing(run.last_frame, headless_picture(cube_file(), {}, "reload_cube.png"), 0), 0);
}

// --watch: a file replaced on disk (as inkbake replaces it, by a rename) is drawn without a key.
// A file replaced by a broken one keeps the picture, with one line. Without --watch nothing
// reloads.
TEST(InkviewWindow, WatchReloadsAReplacedFileAndKeepsThePictureForABrokenOne) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const std::vector<uint8_t> sphere = read_bytes(sphere_file());
    const std::vector<uint8_t> cube = read_bytes(cube_file());
    const std::string input = scratch_dir() + "watched.emesh";

    replace_file(input, sphere);
    WindowRun run = drive_window(input, {"--watch"}, "", "", "watch_valid", [&] { replace_file(input, cube); });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    EXPECT_TRUE(error_lines(run.result.stderr_text).empty()) << run.result.stderr_text;
    EXPECT_EQ(count_differing(run.last_frame, headless_picture(cube_file(), {}, "watch_cube.png"), 0), 0);

    replace_file(input, sphere);
    run = drive_window(input, {"--watch"}, "", "", "watch_broken", [&] {
        replace_file(input, std::vector<uint8_t>{'n', 'o', 't', ' ', 'a', 'n', ' ', 'e', 'm', 'e', 's', 'h'});
    });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    const std::vector<std::string> errors = error_lines(run.result.stderr_text);
    ASSERT_EQ(errors.size(), 1u) << run.result.stderr_text;
    EXPECT_NE(errors[0].find("; kept the previous mesh"), std::string::npos) << errors[0];
    const Picture sphere_picture = headless_picture(sphere_file(), {}, "watch_sphere.png");
    EXPECT_EQ(count_differing(run.last_frame, sphere_picture, 0), 0);

    replace_file(input, sphere);
    run = drive_window(input, {}, "", "", "watch_off", [&] { replace_file(input, cube); });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    EXPECT_EQ(count_differing(run.last_frame, sphere_picture, 0), 0) << "no --watch: the sphere stays";
}

// The default window fits a 1024x768 display (90% of its height: 691 px square) instead of
// opening 1024 px tall; a --size is what it says, whatever the screen.
TEST(InkviewWindow, TheDefaultWindowFitsTheScreenAndSizeIsKept) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const char* const small_screen = "xvfb-run -a -s '-screen 0 1024x768x24'";
    const std::string fitted = scratch_dir() + "window_fitted.png", sized = scratch_dir() + "window_sized.png";
    RunResult run = run_program(inkview_path(), {cube_file(), "--frames", "2", "--screenshot", fitted}, small_screen);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const Picture a = read_png(fitted);
    EXPECT_EQ(a.width, int(0.9 * 768));
    EXPECT_EQ(a.height, int(0.9 * 768));
    run = run_program(inkview_path(), {cube_file(), "--frames", "2", "--size", "300x200", "--screenshot", sized}, small_screen);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const Picture b = read_png(sized);
    EXPECT_EQ(b.width, 300);
    EXPECT_EQ(b.height, 200);
}

// A model dropped on the window is baked by inkbake into the cache and shown: the last frame is
// the picture of that model baked by hand; a second drop of it takes the cached file without a
// new bake; a broken model gives one line and the window keeps what it showed.
TEST(InkviewWindow, ADroppedModelIsBakedCachedAndShownAndABrokenOneIsSaid) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    if (!file_exists(inkbake_path())) GTEST_SKIP() << "inkbake is not built";
    const std::string cache = scratch_dir() + "drop_cache";
    std::filesystem::remove_all(cache);
    const std::string env = "INKFIN_CACHE_DIR=" + cache;
    const std::string obj = scratch_dir() + "dropped_sphere.obj";
    write_obj(obj, {make_uv_sphere(32, 16)});
    const std::string by_hand = scratch_dir() + "dropped_by_hand.emesh";
    ASSERT_EQ(run_program(inkbake_path(), {obj, "-o", by_hand, "-q"}).exit_code, 0);
    const Picture expected = headless_picture(by_hand, {}, "dropped_expected.png");

    WindowRun run = drive_window(cube_file(), {}, "drop:" + obj, env, "drop_obj");
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    EXPECT_TRUE(error_lines(run.result.stderr_text).empty()) << run.result.stderr_text;
    EXPECT_EQ(count_differing(run.last_frame, expected, 0), 0) << "the dropped model is what the window shows";
    std::vector<std::filesystem::path> cached;
    for (const auto& entry : std::filesystem::directory_iterator(cache)) cached.push_back(entry.path());
    ASSERT_EQ(cached.size(), 1u) << "one baked file, no log or temporary left";
    EXPECT_EQ(cached[0].extension(), ".emesh");
    const auto baked_at = std::filesystem::last_write_time(cached[0]);

    run = drive_window(cube_file(), {}, "drop:" + obj, env, "drop_obj_again");
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    EXPECT_EQ(count_differing(run.last_frame, expected, 0), 0);
    EXPECT_EQ(std::filesystem::last_write_time(cached[0]), baked_at) << "the second drop takes the cached file";

    const std::string broken = scratch_dir() + "dropped_broken.obj";
    write_file(broken, "v 0 0 0\nf 1 2 3\n");
    run = drive_window(cube_file(), {}, "drop:" + broken, env, "drop_broken");
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    const std::vector<std::string> errors = error_lines(run.result.stderr_text);
    ASSERT_EQ(errors.size(), 1u) << run.result.stderr_text;
    EXPECT_EQ(errors[0].rfind("inkview: error: " + broken + ": ", 0), 0u) << errors[0];
    EXPECT_NE(errors[0].find("; kept the mesh shown"), std::string::npos) << errors[0];
    EXPECT_EQ(count_differing(run.last_frame, headless_picture(cube_file(), {}, "drop_cube.png"), 0), 0);
}

// A reload whose buffers the GL refuses (here the test cap below the sphere's EVO section, where
// a real file meets the 2 GiB cap or GL_OUT_OF_MEMORY), and one that uploads but cannot be drawn
// in the fin mode shown (its paper fins beyond the cap): both keep the mesh that drew.
TEST(InkviewWindow, AReloadTheGlCannotHoldOrDrawKeepsTheMeshShown) {
    const SolidBrush solid_brush;  // where the lines are, not the brush\'s phase
    if (!program_on_path("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
    const std::vector<uint8_t> sphere = read_bytes(sphere_file()), cube = read_bytes(cube_file());
    const uint64_t edges = edge_count_of(sphere_file());
    const std::string input = scratch_dir() + "grows.emesh";

    replace_file(input, cube);
    WindowRun run = drive_window(input, {}, "R", "INKFIN_TEST_BUFFER_LIMIT=" + std::to_string(edges * 36),
                                 "reload_too_large", [&] { replace_file(input, sphere); });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    std::vector<std::string> errors = error_lines(run.result.stderr_text);
    ASSERT_EQ(errors.size(), 1u) << run.result.stderr_text;
    EXPECT_EQ(errors[0].rfind("inkview: error: " + input + ": too_large: the EVOS section", 0), 0u) << errors[0];
    EXPECT_NE(errors[0].find("; kept the previous mesh"), std::string::npos) << errors[0];
    EXPECT_EQ(count_differing(run.last_frame, headless_picture(cube_file(), {}, "grows_cube.png"), 0), 0);

    replace_file(input, cube);
    run = drive_window(input, {"--strokes", "segments", "--fins", "paper"}, "R", "INKFIN_TEST_BUFFER_LIMIT=" + std::to_string(edges * 150),
                       "reload_undrawable", [&] { replace_file(input, sphere); });
    ASSERT_EQ(run.result.exit_code, 0) << run.result.stderr_text;
    errors = error_lines(run.result.stderr_text);
    ASSERT_EQ(errors.size(), 1u) << run.result.stderr_text;
    EXPECT_NE(errors[0].find("too_large: --fins paper"), std::string::npos) << errors[0];
    EXPECT_NE(errors[0].find("; kept the previous mesh"), std::string::npos) << errors[0];
    EXPECT_EQ(count_differing(run.last_frame, headless_picture(cube_file(), {"--strokes", "segments", "--fins", "paper"}, "grows_paper.png"), 0), 0);
}

}  // namespace
}  // namespace inkfin_test
