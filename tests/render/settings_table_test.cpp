// The settings table (runtime/settings_table.h) against the contract written out here by hand:
// each number option's range, its error message and its default, what --help says, and the
// command line --print-settings writes, read back by the parser into the same settings bit for
// bit. No GL.
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "options.h"
#include "render_harness.h"
#include "settings_table.h"
#include "window_controls.h"

namespace inkfin_test {
namespace {

using inkfin::RenderSettings;

constexpr double kNone = std::numeric_limits<double>::infinity();

// The contract: docs/conventions.md and the README's option list.
struct NumberContract {
    const char* flag;
    double low, high;
    bool open_low, open_high;
    const char* default_value;  // "" for an optional one that is unset by default
};
const NumberContract kNumbers[] = {
    {"--alpha", -1, 1, false, false, "0.35"},
    {"--fit", 0, kNone, true, false, "0.9"},
    {"--line-width", 0, 256, true, false, "4"},
    {"--line-taper", 0, 1, false, false, "0"},
    {"--min-stroke", 0, 4096, false, false, "12"},
    {"--crease-angle", 0, 180, false, false, ""},
    {"--simplify", 0, 1, false, false, ""},
    {"--mark-size", 1, 256, false, false, "10"},
    {"--mark-band", 0, 2, false, false, "0.3"},
    {"--mark-curvature", 0, kNone, false, false, "4"},
    {"--hatch-band", 0, 2, false, false, "0.15"},
    {"--hatch-spacing", 1e-4, 10, true, false, "0.025"},
    {"--time", 0, 1e6, false, false, "0"},
};

std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", v);
    return text;
}

// What the contract's range says when a value is refused.
std::string rule_of(const NumberContract& c) {
    if (c.high < kNone && !c.open_low && !c.open_high)
        return "must be from " + number_text(c.low) + " to " + number_text(c.high);
    std::string rule = std::string(c.open_low ? "must be > " : "must be >= ") + number_text(c.low);
    if (c.high < kNone) rule += std::string(c.open_high ? " and < " : " and <= ") + number_text(c.high);
    return rule;
}

inkfin::ParseResult parse(std::vector<std::string> args) {
    args.insert(args.begin(), "inkview");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    return inkfin::parse_options(int(argv.size()), argv.data());
}

std::pair<std::optional<int>, std::string> parse_capturing(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"m.emesh", "--headless", "-o", "o.png"};
    args.insert(args.end(), extra.begin(), extra.end());
    ::testing::internal::CaptureStderr();
    const inkfin::ParseResult r = parse(args);
    return {r.exit_code, ::testing::internal::GetCapturedStderr()};
}

TEST(InkviewSettingsTable, EveryNumberIsRefusedJustOutsideItsRangeAndTakesItsEnds) {
    for (const NumberContract& c : kNumbers) {
        SCOPED_TRACE(c.flag);
        const std::string below = number_text(c.open_low ? c.low : c.low - 0.5);
        auto [code, err] = parse_capturing({c.flag, below});
        EXPECT_EQ(code, 1);
        EXPECT_EQ(err, "inkview: error: " + std::string(c.flag) + ": " + rule_of(c) + ", got " + below + " (see --help)\n");
        if (c.high < kNone) {
            const std::string above = number_text(c.open_high ? c.high : c.high + 0.5);
            std::tie(code, err) = parse_capturing({c.flag, above});
            EXPECT_EQ(code, 1);
            EXPECT_EQ(err, "inkview: error: " + std::string(c.flag) + ": " + rule_of(c) + ", got " + above + " (see --help)\n");
        }
        std::tie(code, err) = parse_capturing({c.flag, "x"});
        EXPECT_EQ(err, "inkview: error: " + std::string(c.flag) + ": expected a number, got 'x' (see --help)\n");
        // The closed ends are values.
        for (double end : {c.low, c.high}) {
            const bool closed = end == c.low ? !c.open_low : !c.open_high;
            if (!closed || end == kNone) continue;
            const inkfin::ParseResult r = parse({"m.emesh", "--headless", "-o", "o.png", c.flag, number_text(end)});
            ASSERT_FALSE(r.exit_code) << end;
            EXPECT_EQ(std::stod(inkfin::setting_value(inkfin::setting_named(c.flag), r.options.render)), end);
        }
    }
}

TEST(InkviewSettingsTable, EveryNumberRowHasAContractAndEachDefaultIsTheContracts) {
    const inkfin::ParseResult r = parse({"m.emesh", "--headless", "-o", "o.png"});
    ASSERT_FALSE(r.exit_code);
    size_t numbers = 0;
    for (const inkfin::Setting& row : inkfin::settings_table()) {
        if (row.kind != inkfin::SettingKind::number || !row.allowed.empty()) continue;
        ++numbers;
        const NumberContract* contract = nullptr;
        for (const NumberContract& c : kNumbers)
            if (std::string(c.flag) == row.flag) contract = &c;
        ASSERT_NE(contract, nullptr) << row.flag << " is in the table but not in the contract";
        EXPECT_EQ(inkfin::setting_value(row, r.options.render), contract->default_value) << row.flag;
        EXPECT_EQ(row.range.low, contract->low) << row.flag;
        EXPECT_EQ(row.range.high, contract->high) << row.flag;
        // The panel's slider lies inside the range.
        if (row.widget != inkfin::Widget::slider) continue;
        EXPECT_TRUE(row.range.contains(row.slider_low) || row.range.open_low) << row.flag;
        EXPECT_TRUE(row.range.contains(row.slider_high)) << row.flag;
        EXPECT_LT(row.slider_low, row.slider_high) << row.flag;
    }
    EXPECT_EQ(numbers, std::size(kNumbers));

    // The text settings' defaults, as the options write them.
    const std::pair<const char*, const char*> texts[] = {
        {"--size", "1024x1024"}, {"--background", "ffffff"}, {"--view", "0,0"}, {"--pan", "0,0"},
        {"--frame", "sphere"},   {"--light", "-1,1,1"},      {"--passes", "fill,outline"},
        {"--creases", "on"},     {"--ragged", "0,0.15"},     {"--msaa", "0"},
    };
    for (const auto& [flag, value] : texts)
        EXPECT_EQ(inkfin::setting_value(inkfin::setting_named(flag), r.options.render), value) << flag;
}

TEST(InkviewSettingsTable, HelpShowsEachDefaultAndRange) {
    ::testing::internal::CaptureStdout();
    EXPECT_EQ(parse({"--help"}).exit_code, 0);
    const std::string help = ::testing::internal::GetCapturedStdout();
    for (const NumberContract& c : kNumbers) {
        const std::string rule = rule_of(c).substr(std::strlen("must be "));
        const std::string wanted = *c.default_value ? std::string("(default: ") + c.default_value + "; " + rule + ")"
                                                    : "; " + rule + ")";
        EXPECT_NE(help.find(wanted), std::string::npos) << c.flag << ": " << wanted;
    }
    EXPECT_NE(help.find("--light X,Y,Z"), std::string::npos);
    EXPECT_NE(help.find("(default: -1,1,1)"), std::string::npos);
}

uint32_t bits(float v) {
    uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

// Every field the picture depends on, bit for bit.
void expect_same_settings(const RenderSettings& a, const RenderSettings& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(bits(a.azimuth_deg), bits(b.azimuth_deg));
    EXPECT_EQ(bits(a.elevation_deg), bits(b.elevation_deg));
    EXPECT_EQ(a.ortho, b.ortho);
    EXPECT_EQ(bits(a.fit), bits(b.fit));
    EXPECT_EQ(a.framing, b.framing);
    EXPECT_EQ(bits(a.pan.x), bits(b.pan.x));
    EXPECT_EQ(bits(a.pan.y), bits(b.pan.y));
    EXPECT_EQ(a.msaa, b.msaa);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(bits(a.light[i]), bits(b.light[i])) << i;
        EXPECT_EQ(bits(a.background[i]), bits(b.background[i])) << i;
    }
    EXPECT_EQ(bits(a.alpha), bits(b.alpha));
    EXPECT_EQ(a.passes.fill, b.passes.fill);
    EXPECT_EQ(a.passes.outline, b.passes.outline);
    EXPECT_EQ(a.passes.shadow, b.passes.shadow);
    EXPECT_EQ(a.passes.smooth_silhouette, b.passes.smooth_silhouette);
    EXPECT_EQ(a.passes.marks, b.passes.marks);
    EXPECT_EQ(a.passes.hatch, b.passes.hatch);
    EXPECT_EQ(bits(a.line_width_px), bits(b.line_width_px));
    EXPECT_EQ(a.fins, b.fins);
    EXPECT_EQ(a.creases, b.creases);
    ASSERT_EQ(a.crease_angle_deg.has_value(), b.crease_angle_deg.has_value());
    if (a.crease_angle_deg) {
        EXPECT_EQ(bits(*a.crease_angle_deg), bits(*b.crease_angle_deg));
    }
    ASSERT_EQ(a.simplify.has_value(), b.simplify.has_value());
    if (a.simplify) {
        EXPECT_EQ(bits(*a.simplify), bits(*b.simplify));
    }
    EXPECT_EQ(bits(a.ragged_amount), bits(b.ragged_amount));
    EXPECT_EQ(bits(a.ragged_scale), bits(b.ragged_scale));
    EXPECT_EQ(bits(a.line_taper), bits(b.line_taper));
    EXPECT_EQ(bits(a.mark_size_px), bits(b.mark_size_px));
    EXPECT_EQ(bits(a.mark_band), bits(b.mark_band));
    EXPECT_EQ(bits(a.mark_curvature), bits(b.mark_curvature));
    EXPECT_EQ(bits(a.hatch_band), bits(b.hatch_band));
    EXPECT_EQ(bits(a.hatch_spacing), bits(b.hatch_spacing));
}

RenderSettings read_back(const std::string& command) {
    std::vector<std::string> words = shell_words(command);
    EXPECT_GE(words.size(), 5u);
    EXPECT_EQ(words[0], "inkview");
    words.erase(words.begin());
    const inkfin::ParseResult r = parse(words);
    EXPECT_FALSE(r.exit_code) << command;
    return r.options.render;
}

TEST(InkviewSettingsTable, PrintedCommandReadsBackToTheSameSettingsBitForBit) {
    // Values a panel's sliders and drags make: no short decimal says them.
    RenderSettings s;
    s.width = 777;
    s.height = 333;
    s.azimuth_deg = -123.456789f;
    s.elevation_deg = 1.0f / 3.0f;
    s.ortho = true;
    s.fit = 0.7123457f;
    s.framing = inkfin::Framing::box;
    s.pan = {0.1f + 1e-7f, -2.5f};
    s.msaa = 4;
    s.light = {0.30901699f, -0.80901699f, 0.5f};
    s.background = glm::vec3(18, 52, 86) / 255.0f;
    s.alpha = 0.1f + 0.2f;
    s.passes = {};
    s.passes.fill = false;
    s.passes.shadow = s.passes.hatch = true;
    s.line_width_px = 2.75f;
    s.fins = inkfin::FinMode::paper;
    s.creases = true;
    s.crease_angle_deg = 33.3f;
    s.simplify = 0.3f;
    s.ragged_amount = 0.71f;
    s.ragged_scale = 0.04f;
    s.line_taper = 0.999f;
    s.mark_size_px = 11.5f;
    s.mark_band = 1e-3f;
    s.mark_curvature = 7.25f;
    s.hatch_band = 0.2f;
    s.hatch_spacing = 0.0123f;
    const std::string command = inkfin::print_settings_command("my model's.emesh", "out dir/o.png", s);
    SCOPED_TRACE(command);
    const std::vector<std::string> words = shell_words(command);
    EXPECT_EQ(words[1], "my model's.emesh");
    EXPECT_EQ(words[4], "out dir/o.png");
    expect_same_settings(read_back(command), s);

    // Creases off (no angle), and the rest at the defaults: only what differs is written.
    RenderSettings off;
    off.creases = false;
    off.ortho = true;
    off.alpha = 0.5f;
    EXPECT_EQ(inkfin::print_settings_command("m.emesh", "o.png", off),
              "inkview m.emesh --headless -o o.png --ortho --alpha 0.5 --creases off");
    expect_same_settings(read_back(inkfin::print_settings_command("m.emesh", "o.png", off)), off);
    EXPECT_EQ(inkfin::print_settings_command("m.emesh", "o.png", RenderSettings{}), "inkview m.emesh --headless -o o.png");
    // Creases off with an angle the window keeps for C: the line leaves the angle out (the
    // options refuse the two together), and --ignore-hashes comes along when the run had it.
    RenderSettings angle_off;
    angle_off.creases = false;
    angle_off.crease_angle_deg = 30.0f;
    EXPECT_EQ(inkfin::print_settings_command("m.emesh", "o.png", angle_off, /*ignore_hashes=*/true),
              "inkview m.emesh --ignore-hashes --headless -o o.png --creases off");
    RenderSettings zero;
    zero.azimuth_deg = -0.0f;
    EXPECT_EQ(inkfin::print_settings_command("m.emesh", "o.png", zero), "inkview m.emesh --headless -o o.png")
        << "-0 is 0";
}

TEST(InkviewSettingsTable, KeysStepOnTheGridAndStopAtTheRange) {
    RenderSettings s;
    const inkfin::Setting& alpha = inkfin::setting_named("--alpha");
    s.alpha = 0.35f;  // on the grid: one step each way
    inkfin::step_setting(alpha, s, +1);
    EXPECT_FLOAT_EQ(s.alpha, 0.4f);
    inkfin::step_setting(alpha, s, -1);
    EXPECT_FLOAT_EQ(s.alpha, 0.35f);
    s.alpha = 0.37f;  // a step down from off the grid: the grid point below, not two
    inkfin::step_setting(alpha, s, -1);
    EXPECT_FLOAT_EQ(s.alpha, 0.35f);
    s.alpha = 0.33f;
    inkfin::step_setting(alpha, s, +1);
    EXPECT_FLOAT_EQ(s.alpha, 0.35f);
    const inkfin::Setting& width = inkfin::setting_named("--line-width");
    s.line_width_px = 0.3f;
    inkfin::step_setting(width, s, -1);
    EXPECT_FLOAT_EQ(s.line_width_px, 0.3f) << "thinner never widens a line already below a step";
    s.line_width_px = 255.9f;
    inkfin::step_setting(width, s, +1);
    EXPECT_EQ(s.line_width_px, 256.0f) << "the range's closed top";
    s.line_width_px = 0.5f;
    inkfin::step_setting(width, s, -1);
    EXPECT_EQ(s.line_width_px, 0.5f) << "above the open 0, by a step";
    // Every stepped setting names keys the window knows.
    for (const inkfin::Setting& row : inkfin::settings_table()) {
        if (!row.key_down) continue;
        EXPECT_TRUE(inkfin::control_key_named(row.key_down)) << row.flag;
        EXPECT_TRUE(inkfin::control_key_named(row.key_up)) << row.flag;
        EXPECT_NE(std::string(inkfin::kWindowKeysHelp).find(std::string(row.key_down) + " / " + row.key_up),
                  std::string::npos)
            << row.flag;
    }
}

TEST(InkviewSettingsTable, TextSettingsRefuseWhatTheyCannotRead) {
    const std::pair<std::vector<std::string>, const char*> cases[] = {
        {{"--pan", "1"}, "--pan: expected X,Y, got '1'"},
        {{"--pan", "1,nan"}, "--pan: expected a number, got 'nan'"},
        {{"--creases", "maybe"}, "--creases: expected on or off, got 'maybe'"},
        {{"--frame", "cube"}, "--frame: expected sphere or box, got 'cube'"},
        {{"--fins", "wire"}, "--fins: unknown mode 'wire' (paper, pulled or geometry)"},
        {{"--passes", "fill,ink"}, "--passes: unknown pass 'ink' (available: fill, outline, shadow, smooth-silhouette, marks, hatch)"},
        {{"--light", "0,0,0"}, "--light: the direction must not be 0,0,0"},
        {{"--background", "12345"}, "--background: expected RRGGBB in hex (e.g. ffffff), got '12345'"},
        {{"--size", "0x10"}, "--size: each side must be a whole number from 1 to 16384, got '0x10'"},
    };
    for (const auto& [extra, message] : cases) {
        const auto [code, err] = parse_capturing(extra);
        EXPECT_EQ(code, 1) << extra[0];
        EXPECT_EQ(err, std::string("inkview: error: ") + message + "\n");
    }
}

}  // namespace
}  // namespace inkfin_test
