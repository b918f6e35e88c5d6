// The runtime's GL-free parts, without a context: the view conventions of make_camera()
// against the tests' own arithmetic, the window's controls, and command-line parsing.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include "camera.h"
#include "file_watch.h"
#include "frame_names.h"
#include "options.h"
#include "view_math.h"
#include "window_controls.h"

namespace inkfin_test {
namespace {

using inkfin::Camera;
using inkfin::CameraInput;
using inkfin::ControlKey;
using inkfin::RenderSettings;
using inkfin::ViewControls;

Pixel project(const Camera& camera, glm::vec3 p, int width, int height) {
    const glm::vec4 clip = camera.view_projection * glm::vec4(p, 1.0f);
    return {width / 2.0 * (1.0 + clip.x / clip.w), height / 2.0 * (1.0 - clip.y / clip.w)};
}

TEST(InkviewCamera, MatchesTheContractsConventions) {
    const std::vector<glm::vec3> points = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3f, -0.7f, 0.5f}, {-1, 1, -1}};
    for (bool ortho : {true, false}) {
        for (float az : {0.0f, 30.0f, -120.0f}) {
            for (float el : {0.0f, 45.0f, -80.0f}) {
                for (auto [w, h] : {std::pair{256, 256}, std::pair{320, 200}, std::pair{200, 320}}) {
                    CameraInput in;
                    in.target = {0.5f, -0.25f, 2.0f};
                    in.radius = 2.0f;
                    in.azimuth_deg = az;
                    in.elevation_deg = el;
                    in.ortho = ortho;
                    in.fit = 0.8f;
                    in.width = w;
                    in.height = h;
                    const Camera camera = inkfin::make_camera(in);
                    const ViewProjector expected{{0.5, -0.25, 2.0}, 2.0, az, el, 0.8, ortho, w, h};
                    for (glm::vec3 p : points) {
                        const glm::vec3 q = p + in.target;
                        const Pixel a = project(camera, q, w, h), b = expected({q.x, q.y, q.z});
                        EXPECT_NEAR(a.x, b.x, 1e-3) << "ortho " << ortho << " view " << az << "," << el;
                        EXPECT_NEAR(a.y, b.y, 1e-3) << "ortho " << ortho << " view " << az << "," << el;
                    }
                }
            }
        }
    }
}

TEST(InkviewCamera, ViewZeroLooksFromPlusZ) {
    CameraInput in;
    const Camera camera = inkfin::make_camera(in);
    EXPECT_NEAR(glm::distance(glm::normalize(camera.eye), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
    in.azimuth_deg = 90;
    EXPECT_GT(inkfin::make_camera(in).eye.x, 0.0f) << "azimuth turns the camera toward +X";
    in.azimuth_deg = 0;
    in.elevation_deg = 30;
    EXPECT_GT(inkfin::make_camera(in).eye.y, 0.0f) << "elevation raises the camera toward +Y";
}

TEST(InkviewWindowControls, KeysChangeWhatTheHelpSays) {
    RenderSettings start;
    start.crease_angle_deg.reset();
    ViewControls c;
    c.settings = start;
    EXPECT_TRUE(inkfin::apply_key(c, ControlKey::toggle_fill, start));
    EXPECT_FALSE(c.settings.passes.fill);
    inkfin::apply_key(c, ControlKey::toggle_outline, start);
    EXPECT_FALSE(c.settings.passes.outline);
    inkfin::apply_key(c, ControlKey::toggle_shadow, start);
    EXPECT_TRUE(c.settings.passes.shadow);
    inkfin::apply_key(c, ControlKey::toggle_smooth_silhouette, start);
    EXPECT_TRUE(c.settings.passes.smooth_silhouette);
    inkfin::apply_key(c, ControlKey::toggle_marks, start);
    EXPECT_TRUE(c.settings.passes.marks);
    inkfin::apply_key(c, ControlKey::toggle_hatch, start);
    EXPECT_TRUE(c.settings.passes.hatch);
    inkfin::apply_key(c, ControlKey::toggle_ragged, start);
    EXPECT_GT(c.settings.ragged_amount, 0.0f);
    inkfin::apply_key(c, ControlKey::toggle_ragged, start);
    EXPECT_EQ(c.settings.ragged_amount, 0.0f);
    inkfin::apply_key(c, ControlKey::alpha_up, start);
    EXPECT_FLOAT_EQ(c.settings.alpha, start.alpha + 0.05f);
    for (int i = 0; i < 100; ++i) inkfin::apply_key(c, ControlKey::alpha_up, start);
    EXPECT_EQ(c.settings.alpha, 1.0f) << "the keys stop where --alpha's range ends";
    for (int i = 0; i < 100; ++i) inkfin::apply_key(c, ControlKey::alpha_down, start);
    EXPECT_EQ(c.settings.alpha, -1.0f);
    c.settings.alpha = start.alpha;
    for (int i = 0; i < 100; ++i) inkfin::apply_key(c, ControlKey::line_thinner, start);
    EXPECT_FLOAT_EQ(c.settings.line_width_px, 0.5f) << "the line never vanishes";
    inkfin::apply_key(c, ControlKey::next_fin_mode, start);
    inkfin::apply_key(c, ControlKey::next_fin_mode, start);
    inkfin::apply_key(c, ControlKey::next_fin_mode, start);
    EXPECT_EQ(c.settings.fins, start.fins) << "three presses cycle through the three modes";
    ASSERT_TRUE(c.settings.creases) << "the baked creases are drawn from the start";
    inkfin::apply_key(c, ControlKey::toggle_creases, start);
    EXPECT_FALSE(c.settings.creases);
    inkfin::apply_key(c, ControlKey::toggle_creases, start);
    EXPECT_TRUE(c.settings.creases);
    EXPECT_EQ(c.settings.crease_angle_deg, start.crease_angle_deg) << "C switches creases, it sets no angle";

    // , and . step the simplification from what is drawn: the default until a key sets it.
    ASSERT_FALSE(c.settings.simplify.has_value());
    inkfin::apply_key(c, ControlKey::simplify_more, start);
    EXPECT_FLOAT_EQ(*c.settings.simplify, inkfin::kDefaultSimplify + 0.1f);
    for (int i = 0; i < 20; ++i) inkfin::apply_key(c, ControlKey::simplify_more, start);
    EXPECT_FLOAT_EQ(*c.settings.simplify, 1.0f) << "stops at --simplify's top";
    for (int i = 0; i < 20; ++i) inkfin::apply_key(c, ControlKey::simplify_less, start);
    EXPECT_FLOAT_EQ(*c.settings.simplify, 0.0f) << "and at the paper's shading";
    c.settings.simplify.reset();
    for (int i = 0; i < 5; ++i) inkfin::apply_key(c, ControlKey::simplify_less, start);
    EXPECT_EQ(*c.settings.simplify, 0.0f) << "five presses from the default are exactly 0: the rule is off";
    EXPECT_EQ(inkfin::control_key_named(","), ControlKey::simplify_less);
    EXPECT_EQ(inkfin::control_key_named("."), ControlKey::simplify_more);

    c.settings.light = {0, 0, 1};
    inkfin::apply_key(c, ControlKey::light_right, start);
    EXPECT_GT(c.settings.light.x, 0.1f);
    c.settings.light = {0, 0, 1};
    inkfin::apply_key(c, ControlKey::light_up, start);
    EXPECT_GT(c.settings.light.y, 0.1f);
    EXPECT_NEAR(glm::length(c.settings.light), 1.0f, 1e-5f);

    EXPECT_FALSE(inkfin::apply_key(c, ControlKey::screenshot, start));
    EXPECT_TRUE(c.screenshot);
    inkfin::apply_key(c, ControlKey::reload, start);
    EXPECT_TRUE(c.reload);
    inkfin::apply_key(c, ControlKey::quit, start);
    EXPECT_TRUE(c.quit);
}

TEST(InkviewFrameNames, NumbersFillTheOnePatternAndOthersAreRefused) {
    EXPECT_EQ(inkfin::numbered_name("spin_%03d.png", 7), "spin_007.png");
    EXPECT_EQ(inkfin::numbered_name("spin_%03d.png", 1234), "spin_1234.png");
    EXPECT_EQ(inkfin::numbered_name("f%d.png", 12), "f12.png");
    EXPECT_EQ(inkfin::numbered_name("100%%/f%4d.png", 5), "100%/f   5.png");
    EXPECT_TRUE(inkfin::has_frame_number("a%d.png"));
    EXPECT_TRUE(inkfin::has_frame_number("a%x.png")) << "a malformed one means one was meant";
    EXPECT_FALSE(inkfin::has_frame_number("a.png"));
    EXPECT_FALSE(inkfin::has_frame_number("100%%.png"));
    EXPECT_EQ(inkfin::frame_number_problem("a.png"), "no frame number in the name");
    EXPECT_EQ(inkfin::frame_number_problem("a%d%d.png"), "more than one frame number in the name");
    EXPECT_EQ(inkfin::frame_number_problem("a%"), "'%' is not a frame number (use %d or %03d; %% for a percent sign)");
    EXPECT_TRUE(inkfin::frame_number_problem("a%05d.png").empty());
    EXPECT_TRUE(inkfin::is_video_name("spin.MP4"));
    EXPECT_TRUE(inkfin::is_video_name("spin.gif"));
    EXPECT_FALSE(inkfin::is_video_name("spin.png"));
}

TEST(InkviewFileWatch, SeesAReplacementAnEditAndAReturnOnceEach) {
    const std::string dir = ::testing::TempDir() + "inkview_watch/";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "model.emesh";
    auto write = [](const std::string& p, const std::string& text) { std::ofstream(p, std::ios::trunc) << text; };
    write(path, "first");
    inkfin::FileWatch watch(path);
    EXPECT_FALSE(watch.changed()) << "nothing has happened";
    write(dir + "new", "second, longer");
    std::filesystem::rename(dir + "new", path);  // as inkbake replaces a file
    EXPECT_TRUE(watch.changed());
    EXPECT_FALSE(watch.changed()) << "one change, told once";
    write(path, "third, longer still");  // an edit in place
    EXPECT_TRUE(watch.changed());
    std::filesystem::remove(path);
    EXPECT_FALSE(watch.changed()) << "a missing file is no change yet";
    write(path, "fourth");
    EXPECT_TRUE(watch.changed()) << "its return is";
    std::filesystem::remove_all(dir);
}

TEST(InkviewWindowControls, OrbitStopsAtThePolesAndHomeReturns) {
    RenderSettings start;
    ViewControls c;
    c.settings = start;
    inkfin::orbit(c, 100, 10000);
    EXPECT_FLOAT_EQ(c.settings.elevation_deg, 90.0f);
    EXPECT_FLOAT_EQ(c.settings.azimuth_deg, -40.0f);
    inkfin::zoom(c, 3);
    inkfin::pan(c, 10, 10, 400, 300);
    inkfin::apply_key(c, ControlKey::reset_view, start);
    EXPECT_FLOAT_EQ(c.settings.elevation_deg, start.elevation_deg);
    EXPECT_FLOAT_EQ(c.settings.fit, start.fit);
    EXPECT_EQ(c.settings.pan, glm::vec2(0.0f));
}

// Panning moves the model with the cursor, pixel for pixel (exact under ortho).
TEST(InkviewWindowControls, PanFollowsTheCursor) {
    ViewControls c;
    c.settings.ortho = true;
    inkfin::pan(c, 30, -20, 400, 300);
    CameraInput in;
    in.ortho = true;
    in.width = 400;
    in.height = 300;
    in.radius = 2.0f;
    const Pixel before = project(inkfin::make_camera(in), {0, 0, 0}, 400, 300);
    in.pan = c.settings.pan;
    const Pixel after = project(inkfin::make_camera(in), {0, 0, 0}, 400, 300);
    EXPECT_NEAR(after.x - before.x, 30.0, 1e-3);
    EXPECT_NEAR(after.y - before.y, -20.0, 1e-3);
}

inkfin::ParseResult parse(std::vector<std::string> args) {
    args.insert(args.begin(), "inkview");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    return inkfin::parse_options(int(argv.size()), argv.data());
}

TEST(InkviewCommandLine, DefaultsAreTheContracts) {
    const inkfin::ParseResult r = parse({"model.emesh", "--headless", "-o", "out.png"});
    ASSERT_FALSE(r.exit_code);
    const RenderSettings& s = r.options.render;
    EXPECT_EQ(s.width, 1024);
    EXPECT_EQ(s.height, 1024);
    EXPECT_FLOAT_EQ(s.fit, 0.9f);
    EXPECT_FALSE(s.ortho);
    EXPECT_TRUE(s.passes.fill);
    EXPECT_TRUE(s.passes.outline);
    EXPECT_TRUE(s.creases);
    EXPECT_FALSE(s.crease_angle_deg);
}

TEST(InkviewCommandLine, EveryContractFlagParses) {
    const inkfin::ParseResult r =
        parse({"m.emesh", "--headless", "-o", "o.png", "--size", "640x480", "--view", "30,-15.5", "--ortho", "--fit",
               "0.5", "--light", "1,0,0", "--alpha", "0.25", "--passes", "outline", "--line-width", "2.5",
               "--background", "ff8000", "--fins", "geometry", "--crease-angle", "40"});
    ASSERT_FALSE(r.exit_code);
    const RenderSettings& s = r.options.render;
    EXPECT_EQ(s.width, 640);
    EXPECT_EQ(s.height, 480);
    EXPECT_FLOAT_EQ(s.azimuth_deg, 30.0f);
    EXPECT_FLOAT_EQ(s.elevation_deg, -15.5f);
    EXPECT_TRUE(s.ortho);
    EXPECT_FLOAT_EQ(s.fit, 0.5f);
    EXPECT_EQ(s.light, glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(s.alpha, 0.25f);
    EXPECT_FALSE(s.passes.fill);
    EXPECT_TRUE(s.passes.outline);
    EXPECT_FLOAT_EQ(s.line_width_px, 2.5f);
    EXPECT_NEAR(s.background.r, 1.0f, 1e-6f);
    EXPECT_NEAR(s.background.g, 128.0f / 255.0f, 1e-6f);
    EXPECT_EQ(s.fins, inkfin::FinMode::geometry);
    ASSERT_TRUE(s.crease_angle_deg);
    EXPECT_FLOAT_EQ(*s.crease_angle_deg, 40.0f);
}

TEST(InkviewCommandLine, MarkAndHatchOptionsParseAndAreChecked) {
    const inkfin::ParseResult r =
        parse({"m.emesh", "--headless", "-o", "o.png", "--passes", "fill,marks,hatch", "--mark-size", "14",
               "--mark-band", "0.5", "--mark-curvature", "2", "--hatch-band", "0.2", "--hatch-spacing", "0.05"});
    ASSERT_FALSE(r.exit_code);
    const RenderSettings& s = r.options.render;
    EXPECT_TRUE(s.passes.marks);
    EXPECT_TRUE(s.passes.hatch);
    EXPECT_FALSE(s.passes.outline);
    EXPECT_FLOAT_EQ(s.mark_size_px, 14.0f);
    EXPECT_FLOAT_EQ(s.mark_band, 0.5f);
    EXPECT_FLOAT_EQ(s.mark_curvature, 2.0f);
    EXPECT_FLOAT_EQ(s.hatch_band, 0.2f);
    EXPECT_FLOAT_EQ(s.hatch_spacing, 0.05f);
    for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
             {"--mark-size", "0"}, {"--mark-size", "300"}, {"--mark-band", "-1"}, {"--mark-curvature", "-1"},
             {"--hatch-band", "3"}, {"--hatch-spacing", "0"}}) {
        std::vector<std::string> args = {"m.emesh", "--headless", "-o", "o.png"};
        args.insert(args.end(), bad.begin(), bad.end());
        EXPECT_EQ(parse(args).exit_code, 1) << bad[0] << " " << bad[1];
    }
}

TEST(InkviewCommandLine, HeadlessNeedsAnOutputAndWindowOptionsStayInTheWindow) {
    EXPECT_EQ(parse({"m.emesh", "--headless"}).exit_code, 1);
    EXPECT_EQ(parse({"m.emesh", "-o", "x.png"}).exit_code, 1);
    EXPECT_EQ(parse({"m.emesh", "--headless", "-o", "x.png", "--frames", "3"}).exit_code, 1);
    const inkfin::ParseResult shot = parse({"m.emesh", "--screenshot", "x.png"});
    ASSERT_FALSE(shot.exit_code);
    EXPECT_EQ(shot.options.frames, 1) << "a screenshot alone draws one frame and quits";
    EXPECT_EQ(parse({"--help"}).exit_code, 0);
}

// What parse_options() prints to stderr for `args`, with its exit code.
std::pair<std::optional<int>, std::string> parse_and_capture(const std::vector<std::string>& args) {
    ::testing::internal::CaptureStderr();
    const inkfin::ParseResult r = parse(args);
    return {r.exit_code, ::testing::internal::GetCapturedStderr()};
}

// Values that cannot make a sensible picture are usage errors with one short line, and the
// numbers' messages say what was wanted and what came.
TEST(InkviewCommandLine, ValuesThatCannotMakeAPictureAreRefusedInOneLine) {
    const std::pair<std::vector<std::string>, const char*> cases[] = {
        {{"--alpha", "1.5"}, "--alpha: must be from -1 to 1, got 1.5 (see --help)"},
        {{"--alpha", "-1.01"}, "--alpha: must be from -1 to 1, got -1.01 (see --help)"},
        {{"--alpha", "nan"}, "--alpha: expected a number, got 'nan' (see --help)"},
        {{"--view", "0,91"}, "--view: EL must be from -90 to 90 degrees, got 91"},
        {{"--view", "10,-90.5"}, "--view: EL must be from -90 to 90 degrees, got -90.5"},
        {{"--view", "a,0"}, "--view: expected a number, got 'a'"},
        {{"--crease-angle", "abc"}, "--crease-angle: expected a number, got 'abc' (see --help)"},
        {{"--crease-angle", "200"}, "--crease-angle: must be from 0 to 180, got 200 (see --help)"},
        {{"--fit", "0"}, "--fit: must be > 0, got 0 (see --help)"},
        {{"--fit", "1e-50"}, "--fit: must be > 0, got 1e-50 (see --help)"},  // 0 as a float
        {{"--line-width", "0"}, "--line-width: must be > 0 and <= 256, got 0 (see --help)"},
        {{"--msaa", "3"}, "--msaa: must be 0, 2, 4 or 8, got 3 (see --help)"},
        {{"--msaa", "four"}, "--msaa: expected a whole number, got 'four' (see --help)"},
        {{"--bench", "-1"}, "--bench: must be from 0 to 100000, got -1 (see --help)"},
        {{"--line-taper", "2"}, "--line-taper: must be from 0 to 1, got 2 (see --help)"},
        {{"--mark-curvature", "inf"}, "--mark-curvature: expected a number, got 'inf' (see --help)"},
        {{"--hatch-spacing", "0"}, "--hatch-spacing: must be > 0.0001 and <= 10, got 0 (see --help)"},
        {{"--ragged", "5"}, "--ragged: AMOUNT must be from 0 to 4, got 5"},
        {{"--ragged", "1,0"}, "--ragged: SCALE must be > 0, got 0"},
    };
    for (const auto& [extra, message] : cases) {
        std::vector<std::string> args = {"m.emesh", "--headless", "-o", "o.png"};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto [code, err] = parse_and_capture(args);
        EXPECT_EQ(code, 1) << extra[0] << " " << extra[1];
        EXPECT_EQ(err, std::string("inkview: error: ") + message + "\n");
    }
    // The limits themselves make pictures.
    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {"--alpha", "-1"}, {"--alpha", "1"}, {"--view", "0,90"}, {"--view", "-720,-90"}, {"--msaa", "8"}}) {
        std::vector<std::string> args = {"m.emesh", "--headless", "-o", "o.png"};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto [code, err] = parse_and_capture(args);
        EXPECT_FALSE(code) << extra[0] << " " << extra[1] << ": " << err;
    }
}

// The GL's sample limit is checked right after the context exists (msaa_limit.cpp); this is
// its rule and message.
TEST(InkviewCommandLine, MsaaAboveTheGlsLimitIsNamedWithTheLimit) {
    EXPECT_EQ(inkfin::msaa_problem(8, 4), "this GL has at most 4 samples per pixel, got 8 (use --msaa 4)");
    EXPECT_EQ(inkfin::msaa_problem(2, 1), "this GL has at most 1 samples per pixel, got 2 (use --msaa 0)");
    EXPECT_EQ(inkfin::msaa_problem(4, 4), "");
    EXPECT_EQ(inkfin::msaa_problem(8, 16), "");
    EXPECT_EQ(inkfin::msaa_problem(0, 0), "");  // 0: no multisampling at all, always possible
}

TEST(InkviewCommandLine, VersionSaysProgramFormatAndRevision) {
    ::testing::internal::CaptureStdout();
    const inkfin::ParseResult r = parse({"--version"});
    const std::string out = ::testing::internal::GetCapturedStdout();
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(std::regex_match(out, std::regex(R"(inkview [0-9]+\.[0-9]+\.[0-9]+ \(revision [^ ()]+\)\n)"
                                                 R"(\.emesh format: reads 1\.x \(1\.4 and older in full\)\n)")))
        << out;
}

}  // namespace
}  // namespace inkfin_test
