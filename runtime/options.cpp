#include "options.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "frame_names.h"
#include "settings_table.h"

#include "fail.h"
#include "number_check.h"
#include "version.h"

namespace inkfin {

const char* const kWindowKeysHelp =
    "Window controls:\n"
    "  left drag        orbit (azimuth, elevation)\n"
    "  right drag       pan (changes --pan)\n"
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
    "  Space            play / pause the clip (animated files)\n"
    "  ; / '            a frame back / forward (1/30 s; pauses)\n"
    "  K                next clip\n"
    "  Tab              show / hide the settings panel\n"
    "  P                print the command line that draws this view headless\n"
    "  H                print these keys\n"
    "  Esc, Q           quit\n";

namespace {

struct UsageError {
    std::string message;
};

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
    app.add_option("--fps", fps, "Frames per second of a --turntable video, or of --headless --frames (default: 30; 1 to 240)")
        ->check(cli::number_from(1, 240))
        ->group(output_group);
    // The picture's settings: one option per row of the table (settings_table.h), its check
    // made from the row's range.
    const std::vector<Setting>& table = settings_table();
    std::vector<std::string> texts(table.size());
    std::vector<bool> flags(table.size());
    for (size_t i = 0; i < table.size(); ++i) {
        const Setting& row = table[i];
        const std::string name = row.flag;
        if (row.kind == SettingKind::flag) {
            app.add_flag_function(name, [&flags, i](int64_t) { flags[i] = true; }, setting_help(row))->group(row.group);
            continue;
        }
        CLI::Option* option = app.add_option(name, texts[i], setting_help(row))->group(row.group);
        if (row.value_name[0] != '\0') option->type_name(row.value_name);
        if (row.kind != SettingKind::number) continue;
        if (!row.allowed.empty()) option->check(cli::whole_one_of(row.allowed));
        else option->check(number_check(row.whole, row.range.low, row.range.high, row.range.open_low, row.range.open_high));
    }

    auto* window_group = "Window";
    app.add_option("--screenshot", options.screenshot,
                   "Save the window's last frame to this PNG, then quit (with --frames)")
        ->group(window_group);
    app.add_flag("--watch", options.watch,
                 "Reload the file when it changes on disk (a re-bake in another terminal shows at once); "
                 "a file that cannot be loaded keeps the picture shown")
        ->group(window_group);
    app.add_option("--frames", options.frames,
                   "Window: quit after N frames (default: run until closed). Headless: N frames of the clip, from --time, "
                   "--fps apart (a loop wraps), to -o's numbered PNGs or video")
        ->check(cli::whole_from(0, 1e9))
        ->group(window_group);
    std::string panel_text = "on";
    app.add_option("--panel", panel_text, "The settings panel at the start, on or off; Tab shows and hides it (default: on)")
        ->check(CLI::Validator(
            [](std::string& text) { return text == "on" || text == "off" ? std::string() : "expected on or off, got '" + text + "'"; },
            ""))
        ->type_name("on|off")
        ->group(window_group);
    app.add_flag("--print-settings", options.print_settings,
                 "Print the headless command line that draws this view (inkview FILE --headless -o OUT.png and every "
                 "setting that is not its default) on stdout: at once with --headless, when the window closes "
                 "otherwise (P prints it any time)")
        ->group(output_group);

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
    app.add_option("--dump-strokes", options.dump_strokes,
                   "Headless: write the chained strokes as drawn to this .jsonl file, one JSON object a line "
                   "({\"pass\", \"closed\", \"points\": [[x, y, s, v], ...]}: pixels from the top left, the brush "
                   "parameter s in pixels, v 1 where seen); with --turntable or --frames a numbered name "
                   "(strokes_%03d.jsonl), one file per frame")
        ->type_name("FILE")
        ->group(measure_group);

    try {
        app.parse(argc, argv);
        for (size_t i = 0; i < table.size(); ++i) {
            const Setting& row = table[i];
            if (row.kind == SettingKind::flag) {
                if (flags[i]) row.set(render, 1.0f);
                continue;
            }
            if (app.count(row.flag) == 0) continue;
            if (row.kind == SettingKind::number) {
                row.set(render, std::strtof(texts[i].c_str(), nullptr));  // checked by the option
            } else if (std::string problem = row.parse(texts[i], render); !problem.empty()) {
                throw UsageError{problem};
            }
        }
        options.size_given = app.count("--size") > 0;
        options.fins_given = app.count("--fins") > 0;
        options.panel = panel_text == "on";
        if (!options.dump_segments.empty() && !options.headless)
            throw UsageError{"--dump-segments is for --headless"};
        if (!options.dump_strokes.empty() && !options.headless)
            throw UsageError{"--dump-strokes is for --headless"};
        if (!options.dump_strokes.empty() && !render.chained_strokes)
            throw UsageError{"--dump-strokes writes chained strokes: not with --strokes segments"};
        if (!render.creases && render.crease_angle_deg)
            throw UsageError{"--crease-angle draws creases, --creases off draws none: give one of them"};
        if (options.headless && options.output.empty())
            throw UsageError{"--headless needs -o OUT.png"};
        if (!options.headless && !options.output.empty())
            throw UsageError{"-o is for --headless; in the window use --screenshot or the S key"};
        if (options.headless && !options.screenshot.empty())
            throw UsageError{"--screenshot is for the window, not --headless"};
        if (options.headless && options.frames > 0) {  // an animation's frames
            options.clip_frames = options.frames;
            options.frames = 0;
        }
        options.time_given = app.count("--time") > 0;
        if (!options.screenshot.empty() && options.frames == 0) options.frames = 1;
        if (options.bench_frames > 0 && !options.headless)
            throw UsageError{"--bench is for --headless"};
        if (options.watch && options.headless) throw UsageError{"--watch is for the window, not --headless"};
        if (options.turntable_frames > 0 && !options.headless)
            throw UsageError{"--turntable is for --headless (-o spin_%03d.png or -o spin.mp4)"};
        if (options.turntable_frames > 0 && (!options.dump_segments.empty() || options.bench_frames > 0))
            throw UsageError{"--turntable writes pictures only: not with --dump-segments or --bench"};
        if (options.print_settings && options.headless && options.output == "-")
            throw UsageError{"--print-settings prints on standard output: not with -o -"};
        if (options.print_settings && options.turntable_frames > 0)
            throw UsageError{"--print-settings prints one picture's command line: not with --turntable"};
        if (options.clip_frames > 0 && options.turntable_frames > 0)
            throw UsageError{"--frames (a clip's frames) and --turntable (a camera's circle): give one of them"};
        if (options.clip_frames > 0 && (!options.dump_segments.empty() || options.bench_frames > 0))
            throw UsageError{"--frames writes pictures only: not with --dump-segments or --bench"};
        if (options.print_settings && options.clip_frames > 0)
            throw UsageError{"--print-settings prints one picture's command line: not with --frames"};
        if (fps && options.turntable_frames == 0 && options.clip_frames == 0)
            throw UsageError{"--fps is for --turntable or --headless --frames"};
        if (fps) options.fps = *fps;
        if (options.headless && options.turntable_frames == 0 && options.clip_frames == 0 &&
            frame_number_problem(options.output).empty())
            throw UsageError{"-o " + options.output + " holds a frame number: that is for --turntable N or --frames N"};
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
