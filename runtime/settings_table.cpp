#include "settings_table.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "number_check.h"

namespace inkfin {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream stream(text);
    while (std::getline(stream, part, separator)) parts.push_back(part);
    if (!text.empty() && text.back() == separator) parts.emplace_back();
    return parts;
}

// Strict: the whole text, a finite float. Empty optional when it is not one.
std::optional<float> parse_float(const std::string& text) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const float value = std::strtof(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
    return value;
}

// COUNT comma-separated numbers, or the option's message.
std::string parse_floats(const std::string& text, size_t count, const char* option, const char* shape,
                         std::vector<float>& values) {
    const std::vector<std::string> parts = split(text, ',');
    if (parts.size() != count) return std::string(option) + ": expected " + shape + ", got '" + text + "'";
    values.clear();
    for (const std::string& part : parts) {
        const std::optional<float> value = parse_float(part);
        if (!value) return std::string(option) + ": expected a number, got '" + part + "'";
        values.push_back(*value);
    }
    return {};
}

std::string join_floats(std::initializer_list<float> values) {
    std::string text;
    for (float v : values) text += (text.empty() ? "" : ",") + exact_float_text(v);
    return text;
}

// The pass names (docs/conventions.md), in drawing order, with their switches.
struct PassName {
    const char* name;
    bool PassSelection::*on;
};
constexpr PassName kPassNames[] = {
    {"fill", &PassSelection::fill},     {"outline", &PassSelection::outline},
    {"shadow", &PassSelection::shadow}, {"smooth-silhouette", &PassSelection::smooth_silhouette},
    {"marks", &PassSelection::marks},   {"hatch", &PassSelection::hatch},
};

std::string parse_passes(const std::string& text, RenderSettings& s) {
    PassSelection passes;
    for (const PassName& p : kPassNames) passes.*p.on = false;
    for (const std::string& name : split(text, ',')) {
        const PassName* found = nullptr;
        for (const PassName& p : kPassNames)
            if (name == p.name) found = &p;
        if (!found) {
            std::string available;
            for (const PassName& p : kPassNames) available += std::string(available.empty() ? "" : ", ") + p.name;
            return "--passes: unknown pass '" + name + "' (available: " + available + ")";
        }
        passes.*found->on = true;
    }
    if (!passes.fill && !passes.any_line()) return "--passes: name at least one pass";
    s.passes = passes;
    return {};
}

std::string format_passes(const RenderSettings& s) {
    std::string text;
    for (const PassName& p : kPassNames)
        if (s.passes.*p.on) text += (text.empty() ? "" : ",") + std::string(p.name);
    return text;
}

std::string parse_size(const std::string& text, RenderSettings& s) {
    const std::vector<std::string> parts = split(text, 'x');
    if (parts.size() != 2) return "--size: expected WxH (e.g. 1024x768), got '" + text + "'";
    int sides[2];
    for (int i = 0; i < 2; ++i) {
        char* end = nullptr;
        const long value = std::strtol(parts[i].c_str(), &end, 10);
        if (parts[i].empty() || end != parts[i].c_str() + parts[i].size() || value < 1 || value > 16384)
            return "--size: each side must be a whole number from 1 to 16384, got '" + text + "'";
        sides[i] = int(value);
    }
    s.width = sides[0];
    s.height = sides[1];
    return {};
}

std::string parse_background(const std::string& text, RenderSettings& s) {
    std::string hex = text;
    if (!hex.empty() && hex[0] == '#') hex.erase(0, 1);
    bool ok = hex.size() == 6;
    for (char c : hex) ok = ok && std::isxdigit(static_cast<unsigned char>(c));
    if (!ok) return "--background: expected RRGGBB in hex (e.g. ffffff), got '" + text + "'";
    const unsigned long rgb = std::strtoul(hex.c_str(), nullptr, 16);
    s.background = glm::vec3(float((rgb >> 16) & 0xff), float((rgb >> 8) & 0xff), float(rgb & 0xff)) / 255.0f;
    return {};
}

std::string format_background(const RenderSettings& s) {
    // The panel's colour picker sets any float: the text is the nearest 8-bit colour, which is
    // what the option reads (and all an 8-bit picture shows).
    auto byte = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    char text[8];
    std::snprintf(text, sizeof text, "%02x%02x%02x", byte(s.background.r), byte(s.background.g), byte(s.background.b));
    return text;
}

std::string parse_view(const std::string& text, RenderSettings& s) {
    std::vector<float> view;
    if (std::string e = parse_floats(text, 2, "--view", "AZ,EL", view); !e.empty()) return e;
    // Beyond +-90 the camera would be upside down, over the top: refused rather than drawn or
    // clamped without a word (the window's orbit stops at +-90 too).
    if (!(view[1] >= -90.0f && view[1] <= 90.0f))
        return "--view: EL must be from -90 to 90 degrees, got " + exact_float_text(view[1]);
    s.azimuth_deg = view[0];
    s.elevation_deg = view[1];
    return {};
}

std::string parse_pan(const std::string& text, RenderSettings& s) {
    std::vector<float> pan;
    if (std::string e = parse_floats(text, 2, "--pan", "X,Y", pan); !e.empty()) return e;
    s.pan = glm::vec2(pan[0], pan[1]);
    return {};
}

std::string parse_light(const std::string& text, RenderSettings& s) {
    std::vector<float> l;
    if (std::string e = parse_floats(text, 3, "--light", "X,Y,Z", l); !e.empty()) return e;
    if (l[0] == 0 && l[1] == 0 && l[2] == 0) return "--light: the direction must not be 0,0,0";
    s.light = glm::vec3(l[0], l[1], l[2]);
    return {};
}

std::string parse_ragged(const std::string& text, RenderSettings& s) {
    const std::vector<std::string> parts = split(text, ',');
    if (parts.size() < 1 || parts.size() > 2) return "--ragged: expected AMOUNT or AMOUNT,SCALE, got '" + text + "'";
    const std::optional<float> amount = parse_float(parts[0]);
    if (!amount) return "--ragged: expected a number, got '" + parts[0] + "'";
    float scale = s.ragged_scale;
    if (parts.size() == 2) {
        const std::optional<float> given = parse_float(parts[1]);
        if (!given) return "--ragged: expected a number, got '" + parts[1] + "'";
        scale = *given;
    }
    if (!kRaggedAmountRange.contains(*amount))
        return "--ragged: AMOUNT " + kRaggedAmountRange.rule() + ", got " + exact_float_text(*amount);
    if (!kRaggedScaleRange.contains(scale))
        return "--ragged: SCALE " + kRaggedScaleRange.rule() + ", got " + exact_float_text(scale);
    s.ragged_amount = *amount;
    s.ragged_scale = scale;
    return {};
}

std::string parse_fins(const std::string& text, RenderSettings& s) {
    if (text == "paper") s.fins = FinMode::paper;
    else if (text == "pulled") s.fins = FinMode::pulled;
    else if (text == "geometry") s.fins = FinMode::geometry;
    else return "--fins: unknown mode '" + text + "' (paper, pulled or geometry)";
    return {};
}

std::string parse_creases(const std::string& text, RenderSettings& s) {
    if (text != "on" && text != "off") return "--creases: expected on or off, got '" + text + "'";
    s.creases = text == "on";
    return {};
}

std::string parse_strokes(const std::string& text, RenderSettings& s) {
    if (text != "chained" && text != "segments")
        return "--strokes: expected chained or segments, got '" + text + "'";
    s.chained_strokes = text == "chained";
    return {};
}

std::string parse_frame(const std::string& text, RenderSettings& s) {
    if (text != "sphere" && text != "box") return "--frame: expected sphere or box, got '" + text + "'";
    s.framing = text == "box" ? Framing::box : Framing::sphere;
    return {};
}

// A plain float field as a table's get / set.
#define INKFIN_NUMBER_FIELD(field)                                                            \
    [](const RenderSettings& s) -> std::optional<float> { return float(s.field); },          \
        [](RenderSettings& s, std::optional<float> v) { s.field = decltype(s.field)(*v); }

std::vector<Setting> make_table() {
    std::vector<Setting> t;
    auto row = [&t](Setting s) { t.push_back(std::move(s)); return &t.back(); };

    // Output. The window's size and samples are the window's: no widget.
    Setting* r = row({"--size", "WxH", "Output", "size",
                      "Image size in pixels; a window without --size shrinks to fit the screen", SettingKind::text,
                      Widget::none});
    r->format = [](const RenderSettings& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); };
    r->parse = parse_size;
    r = row({"--background", "RRGGBB", "Output", "paper", "Paper color in hex, with or without a leading #", SettingKind::text, Widget::color});
    r->format = format_background;
    r->parse = parse_background;
    r = row({"--msaa", "N", "Output", "samples",
             "Antialiasing samples per pixel: 0 (off: hard-edged, exactly repeatable), 2, 4 or 8 where the GL has "
             "them (llvmpipe: up to 4; more is refused)",
             SettingKind::number, Widget::none, INKFIN_NUMBER_FIELD(msaa)});
    r->whole = true;
    r->allowed = {0, 2, 4, 8};

    // View.
    r = row({"--view", "AZ,EL", "View", "view",
             "Degrees. 0,0 looks from +Z toward -Z; AZ turns toward +X, EL raises toward +Y, from -90 to 90",
             SettingKind::text, Widget::view});
    r->format = [](const RenderSettings& s) { return join_floats({s.azimuth_deg, s.elevation_deg}); };
    r->parse = parse_view;
    r = row({"--pan", "X,Y", "View", "pan",
             "Moves the view's centre X, Y model radii along the picture's right and up, so the model moves the "
             "other way (the window's right drag)",
             SettingKind::text, Widget::pan});
    r->format = [](const RenderSettings& s) { return join_floats({s.pan.x, s.pan.y}); };
    r->parse = parse_pan;
    r = row({"--ortho", "", "View", "orthographic", "Orthographic projection (else perspective)", SettingKind::flag,
             Widget::checkbox, INKFIN_NUMBER_FIELD(ortho)});
    r = row({"--fit", "F", "View", "fit",
             "The model spans F of the picture: its radius F of half the shorter side (--frame sphere), or its "
             "bounding box F of the side it binds (--frame box)",
             SettingKind::number, Widget::slider, INKFIN_NUMBER_FIELD(fit), {0.0, kInfinity, true}});
    r->slider_low = 0.1f, r->slider_high = 10.0f, r->log_slider = true;
    r = row({"--frame", "sphere|box", "View", "framing",
             "sphere: the bounding sphere fits, the same size from every view; box: the bounding box as seen fills "
             "the picture (a wide model fills a wide picture)",
             SettingKind::text, Widget::combo});
    r->format = [](const RenderSettings& s) { return std::string(s.framing == Framing::box ? "box" : "sphere"); };
    r->parse = parse_frame;
    r->choices = {"sphere", "box"};

    // Look.
    r = row({"--light", "X,Y,Z", "Look", "light",
             "Toward the light in camera space: x right, y up, z toward the viewer", SettingKind::text,
             Widget::light});
    r->format = [](const RenderSettings& s) { return join_floats({s.light.x, s.light.y, s.light.z}); };
    r->parse = parse_light;
    r = row({"--alpha", "A", "Look", "shadow cutoff",
             "Black where n.l < A, from -1 (no black) to 1 (all black)", SettingKind::number, Widget::slider,
             INKFIN_NUMBER_FIELD(alpha), {-1.0, 1.0}});
    r->slider_low = -1.0f, r->slider_high = 1.0f, r->key_down = "[", r->key_up = "]", r->key_step = 0.05f;
    r = row({"--passes", "LIST", "Look", "passes",
             "Comma-separated passes: fill, outline, shadow (the stroke on the shadow's edge), smooth-silhouette (the "
             "smooth n.v contour), marks (ink marks at the baked seeds; needs inkbake --field --marks), hatch "
             "(strokes along the baked field in the shadow; needs inkbake --field)",
             SettingKind::text, Widget::passes});
    r->format = format_passes;
    r->parse = parse_passes;
    r = row({"--line-width", "PX", "Look", "line width", "Outline width in pixels, at any distance or size",
             SettingKind::number, Widget::slider, INKFIN_NUMBER_FIELD(line_width_px), {0.0, 256.0, true}});
    r->slider_low = 0.5f, r->slider_high = 32.0f, r->log_slider = true;
    r->key_down = "-", r->key_up = "=", r->key_step = 0.5f;
    r = row({"--line-taper", "T", "Look", "line taper",
             "How much the strokes' width follows a brush: chained, pointed ends and pressure along them; "
             "segments, the shadow and silhouette pressure alone", SettingKind::number,
             Widget::slider, INKFIN_NUMBER_FIELD(line_taper), {0.0, 1.0}});
    r->slider_low = 0.0f, r->slider_high = 1.0f;
    r = row({"--strokes", "chained|segments", "Look", "chained strokes",
             "chained: the outline, shadow and silhouette lines linked on the GPU into brush strokes (texture along "
             "their length in pixels, steady as the picture moves; points at the ends with --line-taper); segments: "
             "each piece on its own and the outline as fins, as the paper draws them",
             SettingKind::text, Widget::checkbox});
    r->format = [](const RenderSettings& s) { return std::string(s.chained_strokes ? "chained" : "segments"); };
    r->parse = parse_strokes;
    r->choices = {"chained", "segments"};
    r = row({"--min-stroke", "PX", "Look", "min stroke",
             "Chained strokes shorter than PX pixels on the screen are left out (short pieces on scans)",
             SettingKind::number, Widget::slider, INKFIN_NUMBER_FIELD(min_stroke_px), {0.0, 4096.0}});
    r->slider_low = 0.0f, r->slider_high = 100.0f;
    r = row({"--fins", "MODE", "Look", "fin mode",
             "With --strokes segments, how outline fins reach the GPU: paper (each edge 4 times, the paper's layout), "
             "pulled (one per edge, vertex pulling), geometry (geometry shader); the same picture",
             SettingKind::text, Widget::combo});
    r->format = [](const RenderSettings& s) { return std::string(fin_mode_name(s.fins)); };
    r->parse = parse_fins;
    r->choices = {"paper", "pulled", "geometry"};
    r->default_text = "geometry on a software renderer such as llvmpipe, where it is fastest, pulled elsewhere";
    r = row({"--creases", "on|off", "Look", "creases",
             "Draw the creases the bake flagged (hard edges, long sharp folds) where one of their faces is lit",
             SettingKind::text, Widget::checkbox});
    r->format = [](const RenderSettings& s) { return std::string(s.creases ? "on" : "off"); };
    r->parse = parse_creases;
    r->choices = {"on", "off"};  // the panel's box: ticked is the first
    r = row({"--crease-angle", "DEG", "Look", "crease angle",
             "Draw as creases the edges whose two face normals differ by more than DEG degrees, instead of the "
             "baked ones (not with --creases off)",
             SettingKind::number, Widget::slider,
             [](const RenderSettings& s) { return s.crease_angle_deg; },
             [](RenderSettings& s, std::optional<float> v) { s.crease_angle_deg = v; }, {0.0, 180.0}});
    r->unset_text = "the baked ones", r->unset_value = 40.0f, r->slider_low = 0.0f, r->slider_high = 180.0f;
    r = row({"--simplify", "S", "Look", "simplify",
             "Shape simplification for files baked with inkbake --simplify: the shading blended toward the "
             "surface's smoothed normals (big, simple black shapes; bumps' outlines on lit surfaces left out), 0 "
             "(the paper's exact shading) to 1 (the coarsest baked scale)",
             SettingKind::number, Widget::slider, [](const RenderSettings& s) { return s.simplify; },
             [](RenderSettings& s, std::optional<float> v) { s.simplify = v; }, {0.0, 1.0}});
    r->unset_text = "0.5 for files baked with --simplify, else 0", r->unset_value = kDefaultSimplify;
    r->slider_low = 0.0f, r->slider_high = 1.0f, r->key_down = ",", r->key_up = ".", r->key_step = 0.1f;
    r = row({"--ragged", "AMOUNT[,SCALE]", "Look", "ragged",
             "A ragged terminator: noise of the surface position, AMOUNT in units of n.l (0: off, to 4), features "
             "SCALE model radii wide, added alike to the fill and the shadow stroke",
             SettingKind::text, Widget::ragged});
    r->format = [](const RenderSettings& s) { return join_floats({s.ragged_amount, s.ragged_scale}); };
    r->parse = parse_ragged;
    r = row({"--mark-size", "PX", "Look", "mark size", "Marks: a mark's size in pixels, at any zoom",
             SettingKind::number, Widget::slider, INKFIN_NUMBER_FIELD(mark_size_px), {1.0, 256.0}});
    r->slider_low = 1.0f, r->slider_high = 64.0f, r->log_slider = true;
    r = row({"--mark-band", "BAND", "Look", "mark band",
             "Marks: shown where 0 < n.l - alpha < BAND, the light next to the terminator", SettingKind::number,
             Widget::slider, INKFIN_NUMBER_FIELD(mark_band), {0.0, 2.0}});
    r->slider_low = 0.0f, r->slider_high = 2.0f;
    r = row({"--mark-curvature", "K", "Look", "mark curvature",
             "Marks: also shown where |k1| x model radius > K, curved regions (0 marks every lit seed)",
             SettingKind::number, Widget::slider, INKFIN_NUMBER_FIELD(mark_curvature), {0.0, kInfinity}});
    r->slider_low = 0.0f, r->slider_high = 20.0f;
    r = row({"--hatch-band", "BAND", "Look", "hatch band",
             "Hatch: also hatched where 0 <= n.l - alpha < BAND, thinning out toward its top", SettingKind::number,
             Widget::slider, INKFIN_NUMBER_FIELD(hatch_band), {0.0, 2.0}});
    r->slider_low = 0.0f, r->slider_high = 2.0f;
    r = row({"--hatch-spacing", "S", "Look", "hatch spacing", "Hatch: stripes this many model radii apart on the surface",
             SettingKind::number, Widget::slider, INKFIN_NUMBER_FIELD(hatch_spacing), {1e-4, 10.0, true}});
    r->slider_low = 0.005f, r->slider_high = 0.2f, r->log_slider = true;

    // Animation (files baked from an animated glTF). The panel's clip widget knows the file's
    // clips, plays and scrubs.
    r = row({"--clip", "NAME|INDEX", "Animation", "clip",
             "The clip to draw, by name or number (emesh info lists them); a file without animation has none",
             SettingKind::text, Widget::clip});
    r->format = [](const RenderSettings& s) { return s.clip_text; };
    r->parse = [](const std::string& text, RenderSettings& s) -> std::string {
        if (text.empty()) return "--clip: name a clip, or give its number";
        s.clip_text = text;
        return {};
    };
    r->default_text = "the rest pose headless, unless --time or --frames asks for clip 0; the window plays clip 0";
    r = row({"--time", "T", "Animation", "time", "Seconds into the clip (with --frames, the first frame's)",
             SettingKind::number, Widget::none,
             [](const RenderSettings& s) -> std::optional<float> { return float(s.time); },
             [](RenderSettings& s, std::optional<float> v) { s.time = double(*v); }, {0.0, 1e6}});
    return t;
}

#undef INKFIN_NUMBER_FIELD

bool needs_quotes(const std::string& word) {
    if (word.empty()) return true;
    for (char c : word)
        if (!std::isalnum(static_cast<unsigned char>(c)) && std::string("_./,:=%+-").find(c) == std::string::npos)
            return true;
    return false;
}

std::string quoted(const std::string& word) {
    if (!needs_quotes(word)) return word;
    std::string text = "'";
    for (char c : word) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return text + "'";
}

}  // namespace

bool NumberRange::contains(double value) const {
    const bool above_low = open_low ? value > low : value >= low;
    const bool below_high = open_high ? value < high : value <= high;
    return above_low && below_high;  // false for NaN
}

std::string NumberRange::rule() const { return cli::range_rule(low, high, open_low, open_high); }

const std::vector<Setting>& settings_table() {
    static const std::vector<Setting> table = make_table();
    return table;
}

const Setting& setting_named(const std::string& flag) {
    for (const Setting& s : settings_table())
        if (flag == s.flag) return s;
    throw std::logic_error("no setting named " + flag);
}

std::string exact_float_text(float value) {
    if (value == 0.0f) return "0";  // -0 too: it draws what 0 draws
    char text[32];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, double(value));
        if (std::strtof(text, nullptr) == value) break;  // 9 digits always read back (IEEE single)
    }
    return text;
}

std::string setting_value(const Setting& setting, const RenderSettings& settings) {
    switch (setting.kind) {
    case SettingKind::number: {
        const std::optional<float> v = setting.get(settings);
        if (!v) return {};
        return setting.whole ? std::to_string(std::lround(*v)) : exact_float_text(*v);
    }
    case SettingKind::flag: return *setting.get(settings) != 0.0f ? "on" : "off";
    case SettingKind::text: return setting.format(settings);
    }
    return {};
}

bool is_default(const Setting& setting, const RenderSettings& settings) {
    return setting_value(setting, settings) == setting_value(setting, RenderSettings{});
}

std::string setting_help(const Setting& setting) {
    std::string help = setting.help;
    if (setting.kind == SettingKind::flag) return help;
    std::string default_text = setting.default_text      ? setting.default_text
                               : setting.unset_text && !setting.get(RenderSettings{}) ? setting.unset_text
                                                                                      : setting_value(setting, RenderSettings{});
    std::string range;
    if (!setting.allowed.empty()) {
        for (size_t i = 0; i < setting.allowed.size(); ++i)
            range += (i == 0 ? "" : i + 1 == setting.allowed.size() ? " or " : ", ") + std::to_string(setting.allowed[i]);
    } else if (setting.kind == SettingKind::number) {
        range = setting.range.rule().substr(std::string("must be ").size());
    } else if (!setting.choices.empty()) {
        for (const char* c : setting.choices) range += (range.empty() ? "" : ", ") + std::string(c);
    }
    return help + " (default: " + default_text + (range.empty() ? "" : "; " + range) + ")";
}

void step_setting(const Setting& setting, RenderSettings& settings, int direction) {
    const float step = setting.key_step;
    const float from = setting.get(settings).value_or(setting.unset_value);
    // The next point of the step's grid in the key's direction, so that stepping back and forth
    // lands on the same values and reaches the range's ends and 0 exactly (not a float's residue
    // beside them); from a value off the grid (a slider's), the nearest grid point that way. A
    // float's rounding (0.35 is 7.0000001 steps) is not a step.
    const double k = double(from) / step;
    double value = (direction > 0 ? std::floor(k + 1e-4) + 1.0 : std::ceil(k - 1e-4) - 1.0) * double(step);
    const NumberRange& r = setting.range;
    // An open bottom (a line's width): the first step above it, unless the value is already
    // below that, where a key that thins must not widen it.
    if (value < r.low || (r.open_low && value <= r.low)) value = r.open_low ? std::min(double(from), r.low + step) : r.low;
    if (value > r.high || (r.open_high && value >= r.high)) value = r.open_high ? std::max(double(from), r.high - step) : r.high;
    setting.set(settings, float(value));
}

std::string print_settings_command(const std::string& input, const std::string& output,
                                   const RenderSettings& settings, bool ignore_hashes) {
    std::string line = "inkview " + quoted(input) + (ignore_hashes ? " --ignore-hashes" : "") + " --headless -o " +
                       quoted(output);
    for (const Setting& s : settings_table()) {
        if (is_default(s, settings)) continue;
        // Creases off draws none, whatever angle the window remembers for C to bring back.
        if (!settings.creases && std::string(s.flag) == "--crease-angle") continue;
        if (s.kind == SettingKind::flag) {
            line += std::string(" ") + s.flag;  // is not its default: on
        } else {
            line += std::string(" ") + s.flag + " " + quoted(setting_value(s, settings));
        }
    }
    return line;
}

}  // namespace inkfin
