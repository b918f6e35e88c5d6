// inkview's command line (docs/conventions.md's contract, plus window and profiling options) as
// plain values. Parsing checks every value, so nothing downstream sees an out-of-range number.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "inkfin/render.h"

namespace inkfin {

// What inkview's picture depends on: the library's look (inkfin/render.h) and how inkview frames
// it. The window changes these live.
struct RenderSettings : InkSettings {
    int width = 1024;
    int height = 1024;
    float azimuth_deg = 0.0f;
    float elevation_deg = 0.0f;
    bool ortho = false;
    float fit = 0.9f;
    Framing framing = Framing::sphere;  // --frame sphere|box
    // --clip NAME|INDEX as given ("" for the default: clip 0 where a clip is needed); resolved
    // against the file's clips into InkSettings::clip once it is open (clip_choice.h).
    std::string clip_text;
    glm::vec2 pan{0.0f};  // --pan: the view's centre moved, model radii along the picture's right and up
    // Samples per pixel of inkview's target; 0: one sample, hard-edged ink, the same pixels on
    // every run (tests). With 2 or more, strokes and the shadow line get soft edges.
    int msaa = 0;
};

struct Options {
    std::string input;
    // --ignore-hashes: draw a file whose section or table hashes do not match (its structure and
    // every index are still checked, so it is safe to draw, only maybe not what was baked).
    bool ignore_hashes = false;
    bool headless = false;
    std::string output;            // headless PNG
    std::string screenshot;        // window: save the last frame here, then quit
    int frames = 0;                // window: quit after this many frames (0: run until closed)
    bool watch = false;            // window: reload when the file changes on disk
    bool size_given = false;       // --size was on the command line (else the window fits the screen)
    bool print_settings = false;   // print the headless command line that draws the view (window: at the end)
    bool panel = true;             // window: the settings panel shown at the start (Tab hides it)
    bool profile = false;          // print load and draw timings to stderr
    int bench_frames = 0;          // headless: also time this many frames of each pass
    std::string dump_segments;     // headless: write the surface strokes' segments here (tests)
    std::string dump_strokes;      // headless: write the chained strokes here (chain_dump.h)
    int turntable_frames = 0;      // headless: this many frames around the model (0: one picture)
    int clip_frames = 0;           // headless --frames N: this many frames of the clip from --time, --fps apart
    double fps = 30.0;             // frames a second of a turntable video, of clip frames and their video
    bool time_given = false;       // --time was on the command line
    RenderSettings render;
    bool fins_given = false;       // --fins was on the command line (else the driver picks, see
                                   // default_fin_mode())
};

// The key list, shared by --help and the window's start-up message.
extern const char* const kWindowKeysHelp;

// Parses argv. Returns the options, or an exit code when the program should stop: 0 after
// --help, 1 (usage) after printing `inkview: error: ...` for a bad command line.
struct ParseResult {
    Options options;
    std::optional<int> exit_code;
};
ParseResult parse_options(int argc, char** argv);

// Why --msaa REQUESTED cannot be drawn on a GL whose GL_MAX_SAMPLES is `max_samples` (empty
// when it can). Checked right after the context is made, before anything is uploaded: the
// answer is a usage error (exit 1) naming the maximum, not a clamp (msaa_limit.h).
std::string msaa_problem(int requested, int max_samples);

}  // namespace inkfin
