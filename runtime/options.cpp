#include "options.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "frame_names.h"

#include "fail.h"
#include "number_check.h"
#include "version.h"

namespace inkfin {

const char* const kWindowKeysHelp =
    "Window controls:\n"
    "  left drag        orbit (azimuth, elevation)\n"
    "  right drag       pan\n"
    "  wheel            zoom (changes --fit)\n"
    "  1 / 2            toggle the fill / outline pass\n"
    "  3 / 4            toggle the shadow / smooth-silhouette pass\n"
    "  5 / 6            toggle the marks / hatch pass (files baked with --field --marks)\n"
    "  G                ragged terminator on / off\n"
    "  [ / ]            alpha (shadow cutoff) down / up by 0.05\n"
    "  - / =            line width down / up by 0.5 px\n"
    "  arrow keys       move the light (turn it about the view's axes)\n"
    "  F                next fin mode (paper, pulled, geometry)\n"
    "  C                creases on / off (the baked ones, or those of --crease-angle)\n"
    "  , / .            simplification down / up by 0.1 (files baked with --simplify)\n"
    "  O                orthographic / perspective\n"
    "  Home             back to the start view\n"
    "  S                save a screenshot (inkview-NNN.png in the current directory)\n"
    "  R                reload the file (--watch: whenever it changes)\n"
    "  H                print these keys\n"
    "  Esc, Q           quit\n";

namespace {

// The pass names (docs/conventions.md). The planned ones are named so that asking for one gets "not
// implemented" rather than "unknown".
constexpr const char* kImplementedPasses[] = {"fill", "outline", "shadow", "smooth-silhouette", "marks", "hatch"};

struct UsageError {
    std::string message;
};

// Strict float parse: the whole text, finite.
float parse_float(const std::string& text, const std::string& option) {
    if (text.empty()) throw UsageError{option + ": expected a number, got nothing"};
    char* end = nullptr;
    errno = 0;
    float value = std::strtof(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
        throw UsageError{option + ": expected a number, got '" + text + "'"};
    return value;
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream stream(text);
    while (std::getline(stream, part, separator)) parts.push_back(part);
    if (!text.empty() && text.back() == separator) parts.emplace_back();
    return parts;
}

std::vector<float> parse_floats(const std::string& text, size_t count, const std::string& option,
                                const std::string& shape) {
    std::vector<std::string> parts = split(text, ',');
    if (parts.size() != count)
        throw UsageError{option + ": expected " + shape + ", got '" + text + "'"};
    std::vector<float> values;
    for (const std::string& part : parts) values.push_back(parse_float(part, option));
    return values;
}

void parse_size(const std::string& text, RenderSettings& render) {
    std::vector<std::string> parts = split(text, 'x');
    if (parts.size() != 2) throw UsageError{"--size: expected WxH (e.g. 1024x768), got '" + text + "'"};
    int sides[2];
    for (int i = 0; i < 2; ++i) {
        char* end = nullptr;
        long value = std::strtol(parts[i].c_str(), &end, 10);
        if (parts[i].empty() || end != parts[i].c_str() + parts[i].size() || value < 1 ||
            value > 16384)
            throw UsageError{"--size: each side must be a whole number from 1 to 16384, got '" +
                             text + "'"};
        sides[i] = int(value);
    }
    render.width = sides[0];
    render.height = sides[1];
}

glm::vec3 parse_color(const std::string& text) {
    std::string hex = text;
    if (!hex.empty() && hex[0] == '#') hex.erase(0, 1);
    bool ok = hex.size() == 6;
    for (char c : hex) ok = ok && std::isxdigit(static_cast<unsigned char>(c));
    if (!ok) throw UsageError{"--background: expected RRGGBB in hex (e.g. ffffff), got '" + text + "'"};
    unsigned long rgb = std::strtoul(hex.c_str(), nullptr, 16);
    return glm::vec3(float((rgb >> 16) & 0xff), float((rgb >> 8) & 0xff), float(rgb & 0xff)) /
           255.0f;
}

PassSelection parse_passes(const std::string& text) {
    PassSelection passes;
    passes.fill = passes.outline = false;
    for (const std::string& name : split(text, ',')) {
        if (name == "fill") {
            passes.fill = true;
        } else if (name == "outline") {
            passes.outline = true;
        } else if (name == "shadow") {
            passes.shadow = true;
        } else if (name == "smooth-silhouette") {
            passes.smooth_silhouette = true;
        } else if (name == "marks") {
            passes.marks = true;
        } else if (name == "hatch") {
            passes.hatch = true;
        } else {
            std::string available = "available:";
            for (const char* p : kImplementedPasses) available += std::string(available.back() == ':' ? " " : ", ") + p;
            throw UsageError{"--passes: unknown pass '" + name + "' (" + available + ")"};
        }
    }
    if (!passes.fill && !passes.any_line()) throw UsageError{"--passes: name at least one pass"};
    return passes;
}

std::string shortest(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    return text;
}

}  // namespace

std::string msaa_problem(int requested, int max_samples) {
    if (requested <= 1 || requested <= max_samples) return {};
    return "this GL has at most " + std::to_string(max_samples) + " samples per pixel, got " +
           std::to_string(requested) + " (use --msaa " +
           std::to_string(max_samples >= 2 ? max_samples : 0) + ")";
}

ParseResult parse_options(int argc, char** argv) {
    set_program_name("inkview");  // every error line from here on, the parser's own included
    ParseResult result;
    Options& options = result.options;
    RenderSettings& render = options.render;

    CLI::App app{"inkview: draws a baked .emesh model as an ink drawing (Mike Mignola's style),\n"
                 "in a window, or headless into a PNG.",
                 "inkview"};
    app.footer(std::string("\n") + kWindowKeysHelp +
               "\nExit codes: 0 ok, 1 usage, 2 I/O, 3 invalid file, 4 GL or internal error.");
    app.get_formatter()->column_width(30);
    app.set_version_flag("--version", version_text("inkview", EmeshUse::reads),
                         "Print the version, the .emesh versions read and the build's revision");
    using cli::number_check;

    std::string size_text, view_text, light_text, passes_text, background_text, fins_text, ragged_text,
        creases_text = "on", frame_text = "sphere";
    std::optional<float> crease;
    std::optional<float> simplify;

    app.add_option("file", options.input, "A .emesh file (made by inkbake)")->required();
    app.add_flag("--ignore-hashes", options.ignore_hashes,
                 "Draw the file even when its hashes say it is damaged (exit 3 otherwise); its structure "
                 "and indices are still checked");

    auto* output_group = "Output";
    app.add_flag("--headless", options.headless,
                 "Render one frame without a window (EGL, no display needed); needs -o")
        ->group(output_group);
    app.add_option("-o,--output", options.output,
                   "PNG to write (headless); with --turntable a numbered name (spin_%03d.png) or a video "
                   "(spin.mp4, spin.gif: encoded by ffmpeg)")
        ->group(output_group);
    app.add_option("--turntable", options.turntable_frames,
                   "Headless: N frames around the model's vertical axis from --view (360/N degrees apart), "
                   "to -o's numbered PNGs or video (1 to 100000)")
        ->check(cli::whole_from(1, 100000))
        ->group(output_group);
    std::optional<double> fps;
    app.add_option("--fps", fps, "Frames per second of a --turntable video (default: 30; 1 to 240)")
        ->check(cli::number_from(1, 240))
        ->group(output_group);
    app.add_option("--size", size_text,
                   "Image size WxH in pixels (default: 1024x1024; a window without --size shrinks to fit the screen)")
        ->group(output_group);
    app.add_option("--background", background_text, "Paper color RRGGBB (default: ffffff)")
        ->group(output_group);

    auto* view_group = "View";
    app.add_option("--view", view_text,
                   "AZ,EL in degrees. 0,0 looks from +Z toward -Z; AZ turns toward +X, EL "
                   "raises toward +Y, from -90 to 90 (default: 0,0)")
        ->group(view_group);
    app.add_flag("--ortho", render.ortho, "Orthographic projection (default: perspective)")
        ->group(view_group);
    app.add_option("--fit", render.fit,
                   "The model spans F of the picture: its radius F of half the shorter side (--frame sphere), or its "
                   "bounding box F of the side it binds (--frame box) (default: 0.9; F > 0)")
        ->check(cli::number_above(0))
        ->group(view_group);
    app.add_option("--frame", frame_text,
                   "sphere: the bounding sphere fits, the same size from every view; box: the bounding box as "
                   "seen fills the picture (a wide model fills a wide picture) (default: sphere)")
        ->check(CLI::IsMember({"sphere", "box"}))
        ->group(view_group);

    auto* look_group = "Look";
    app.add_option("--light", light_text,
                   "X,Y,Z toward the light in camera space: x right, y up, z toward the viewer "
                   "(default: -1,1,1)")
        ->group(look_group);
    app.add_option("--alpha", render.alpha,
                   "Shadow cutoff: black where n.l < A, from -1 (no black) to 1 (all black) (default: 0.35)")
        ->check(cli::number_from(-1, 1))
        ->group(look_group);
    app.add_option("--passes", passes_text,
                   "Comma-separated passes: fill, outline, shadow (the stroke on the shadow's edge), "
                   "smooth-silhouette (the smooth n.v contour), marks (ink marks at the baked seeds; needs "
                   "inkbake --field --marks), hatch (strokes along the baked field in the shadow; needs "
                   "inkbake --field) (default: fill,outline)")
        ->group(look_group);
    app.add_option("--line-width", render.line_width_px,
                   "Outline width in pixels, any distance or size (default: 4; 0 < PX <= 256)")
        ->check(number_check(false, 0, 256, true))
        ->group(look_group);
    app.add_option("--fins", fins_text,
                   "How outline fins reach the GPU: paper (each edge 4 times, the paper's "
                   "layout), pulled (one per edge, vertex pulling), geometry (geometry shader); "
                   "same image (default: geometry on a software renderer such as llvmpipe, where it "
                   "is fastest, pulled elsewhere)")
        ->group(look_group);
    app.add_option("--creases", creases_text,
                   "Draw the creases the bake flagged (hard edges, long sharp folds) where one of their faces "
                   "is lit: on or off (default: on)")
        ->check(CLI::IsMember({"on", "off"}))
        ->group(look_group);
    app.add_option("--crease-angle", crease,
                   "Draw as creases the edges whose two face normals differ by more than DEG degrees, "
                   "instead of the baked ones (default: the baked ones; 0..180)")
        ->check(cli::number_from(0, 180))
        ->group(look_group);

    app.add_option("--simplify", simplify,
                   "Shape simplification for files baked with inkbake --simplify: the shading blended toward the "
                   "surface's smoothed normals (big, simple black shapes; bumps' outlines on lit surfaces left out), "
                   "0 (the paper's exact shading) to 1 (the coarsest baked scale) (default: 0.5 for such files)")
        ->check(cli::number_from(0, 1))
        ->group(look_group);
    app.add_option("--ragged", ragged_text,
                   "AMOUNT[,SCALE]: a ragged terminator; noise of the surface position, AMOUNT in units "
                   "of n.l, features SCALE model radii wide, added alike to the fill and the shadow "
                   "stroke (default: off; SCALE default 0.15)")
        ->group(look_group);
    app.add_option("--mark-size", render.mark_size_px,
                   "Marks: a mark's size in pixels, at any zoom (default: 10; 1 <= PX <= 256)")
        ->check(cli::number_from(1, 256))
        ->group(look_group);
    app.add_option("--mark-band", render.mark_band,
                   "Marks: shown where 0 < n.l - alpha < BAND, the light next to the terminator "
                   "(default: 0.3; 0..2)")
        ->check(cli::number_from(0, 2))
        ->group(look_group);
    app.add_option("--mark-curvature", render.mark_curvature,
                   "Marks: also shown where |k1| x model radius > K, curved regions (default: 4; 0 "
                   "marks every lit seed)")
        ->check(cli::number_at_least(0))
        ->group(look_group);
    app.add_option("--hatch-band", render.hatch_band,
                   "Hatch: also hatched where 0 <= n.l - alpha < BAND, thinning out toward its top "
                   "(default: 0.15; 0..2)")
        ->check(cli::number_from(0, 2))
        ->group(look_group);
    app.add_option("--hatch-spacing", render.hatch_spacing,
                   "Hatch: stripes this many model radii apart on the surface (default: 0.025; above 0.0001, "
                   "at most 10)")
        ->check(number_check(false, 1e-4, 10, true))
        ->group(look_group);
    app.add_option("--line-taper", render.line_taper,
                   "How much the shadow and silhouette strokes' width varies along them, 0..1 "
                   "(default: 0)")
        ->check(cli::number_from(0, 1))
        ->group(look_group);

    app.add_option("--msaa", render.msaa,
                   "Antialiasing samples per pixel: 0 (off: hard-edged, exactly repeatable), 2, 4 "
                   "or 8 where the GL has them (llvmpipe: up to 4; more is refused) (default: 0)")
        ->check(cli::whole_one_of({0, 2, 4, 8}))
        ->group(output_group);

    auto* window_group = "Window";
    app.add_option("--screenshot", options.screenshot,
                   "Save the window's last frame to this PNG, then quit (with --frames)")
        ->group(window_group);
    app.add_flag("--watch", options.watch,
                 "Reload the file when it changes on disk (a re-bake in another terminal shows at once); "
                 "a file that cannot be loaded keeps the picture shown")
        ->group(window_group);
    app.add_option("--frames", options.frames, "Quit after N frames (default: run until closed)")
        ->check(cli::whole_from(0, 1e9))
        ->group(window_group);

    auto* measure_group = "Measuring";
    app.add_flag("--profile", options.profile,
                 "Print the time of each step (map, context, upload, first draw, write) to stderr")
        ->group(measure_group);
    app.add_option("--bench", options.bench_frames,
                   "Headless: also time N frames of each pass and fin mode; prints median and fastest "
                   "(0 to 100000)")
        ->check(cli::whole_from(0, 100000))
        ->group(measure_group);
    app.add_option("--dump-segments", options.dump_segments,
                   "Headless: write the shadow / smooth-silhouette segments the GPU extracted to this "
                   "text file (one per line: pass, crossed edges, endpoints as float bits)")
        ->group(measure_group);

    try {
        app.parse(argc, argv);
        if (!size_text.empty()) parse_size(size_text, render);
        options.size_given = !size_text.empty();
        if (!view_text.empty()) {
            std::vector<float> view = parse_floats(view_text, 2, "--view", "AZ,EL");
            // Beyond +-90 the camera would be upside down, over the top: refused rather than
            // drawn or clamped without a word (the window's orbit stops at +-90 too).
            if (!(view[1] >= -90.0f && view[1] <= 90.0f))
                throw UsageError{"--view: EL must be from -90 to 90 degrees, got " + shortest(view[1])};
            render.azimuth_deg = view[0];
            render.elevation_deg = view[1];
        }
        if (!light_text.empty()) {
            std::vector<float> l = parse_floats(light_text, 3, "--light", "X,Y,Z");
            render.light = glm::vec3(l[0], l[1], l[2]);
            if (l[0] == 0 && l[1] == 0 && l[2] == 0)
                throw UsageError{"--light: the direction must not be 0,0,0"};
        }
        if (!background_text.empty()) render.background = parse_color(background_text);
        if (app.count("--passes")) render.passes = parse_passes(passes_text);
        if (!fins_text.empty()) {
            options.fins_given = true;
            if (fins_text == "paper") render.fins = FinMode::paper;
            else if (fins_text == "pulled") render.fins = FinMode::pulled;
            else if (fins_text == "geometry") render.fins = FinMode::geometry;
            else
                throw UsageError{"--fins: unknown mode '" + fins_text +
                                 "' (paper, pulled or geometry)"};
        }
        if (!ragged_text.empty()) {
            std::vector<std::string> parts = split(ragged_text, ',');
            if (parts.size() < 1 || parts.size() > 2)
                throw UsageError{"--ragged: expected AMOUNT or AMOUNT,SCALE, got '" + ragged_text + "'"};
            render.ragged_amount = parse_float(parts[0], "--ragged");
            if (parts.size() == 2) render.ragged_scale = parse_float(parts[1], "--ragged");
            if (!(render.ragged_amount >= 0.0f && render.ragged_amount <= 4.0f))
                throw UsageError{"--ragged: AMOUNT must be from 0 to 4, got " + shortest(render.ragged_amount)};
            if (!(render.ragged_scale > 0.0f))
                throw UsageError{"--ragged: SCALE must be > 0, got " + shortest(render.ragged_scale)};
        }
        if (!options.dump_segments.empty() && !options.headless)
            throw UsageError{"--dump-segments is for --headless"};
        render.crease_angle_deg = crease;
        render.simplify = simplify;
        render.creases = creases_text == "on";
        render.framing = frame_text == "box" ? Framing::box : Framing::sphere;
        if (!render.creases && crease)
            throw UsageError{"--crease-angle draws creases, --creases off draws none: give one of them"};
        if (options.headless && options.output.empty())
            throw UsageError{"--headless needs -o OUT.png"};
        if (!options.headless && !options.output.empty())
            throw UsageError{"-o is for --headless; in the window use --screenshot or the S key"};
        if (options.headless && (!options.screenshot.empty() || options.frames != 0))
            throw UsageError{"--screenshot and --frames are for the window, not --headless"};
        if (!options.screenshot.empty() && options.frames == 0) options.frames = 1;
        if (options.bench_frames > 0 && !options.headless)
            throw UsageError{"--bench is for --headless"};
        if (options.watch && options.headless) throw UsageError{"--watch is for the window, not --headless"};
        if (options.turntable_frames > 0 && !options.headless)
            throw UsageError{"--turntable is for --headless (-o spin_%03d.png or -o spin.mp4)"};
        if (options.turntable_frames > 0 && (!options.dump_segments.empty() || options.bench_frames > 0))
            throw UsageError{"--turntable writes pictures only: not with --dump-segments or --bench"};
        if (fps && options.turntable_frames == 0) throw UsageError{"--fps is for --turntable"};
        if (fps) options.fps = *fps;
        if (options.headless && options.turntable_frames == 0 && frame_number_problem(options.output).empty())
            throw UsageError{"-o " + options.output + " holds a frame number: that is for --turntable N"};
    } catch (const CLI::Success& done) {  // --help, --version
        result.exit_code = app.exit(done);
    } catch (const CLI::ParseError& error) {
        result.exit_code = fail_without_file(kExitUsage, std::string(error.what()) + " (see --help)");
    } catch (const UsageError& error) {
        result.exit_code = fail_without_file(kExitUsage, error.message);
    }
    return result;
}

}  // namespace inkfin
