// The command line of inkview (DESIGN.md's contract, plus window and profiling options) as
// plain values. Parsing checks every value, so nothing downstream sees an out-of-range number.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace inkfin {

enum class FinMode { paper, pulled, geometry };
const char* fin_mode_name(FinMode mode);

struct PassSelection {
    bool fill = true;
    bool outline = true;
};

// What the picture depends on; the window changes these live.
struct RenderSettings {
    int width = 1024;
    int height = 1024;
    float azimuth_deg = 0.0f;
    float elevation_deg = 0.0f;
    bool ortho = false;
    float fit = 0.9f;
    glm::vec3 light{-1.0f, 1.0f, 1.0f};  // toward the light, camera space; normalized when used
    float alpha = 0.35f;
    PassSelection passes;
    float line_width_px = 4.0f;
    glm::vec3 background{1.0f, 1.0f, 1.0f};
    FinMode fins = FinMode::pulled;
    std::optional<float> crease_angle_deg;  // unset: creases are not drawn
    // Samples per pixel; 0: one sample, hard-edged ink, the same pixels on every run (tests).
    // With 2 or more, strokes and the shadow line get soft edges (alpha to coverage).
    int msaa = 0;
};

struct Options {
    std::string input;
    bool headless = false;
    std::string output;            // headless PNG
    std::string screenshot;        // window: save the last frame here, then quit
    int frames = 0;                // window: quit after this many frames (0: run until closed)
    bool profile = false;          // print load and draw timings to stderr
    int bench_frames = 0;          // headless: also time this many frames of each pass
    RenderSettings render;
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

}  // namespace inkfin
