// inkview's command line (docs/conventions.md's contract, plus window and profiling options) as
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
    bool shadow = false;             // the stroke on the boundary of the black region
    bool smooth_silhouette = false;  // the zero set of interpolated n.v
    bool marks = false;              // small ink marks at the baked seeds (needs SEED and FELD)
    bool hatch = false;              // strokes along the baked field in the shadow (needs FELD)
    // Passes drawn over the surface that need its depth (the fill, or a depth-only pre-pass).
    bool any_line() const { return outline || shadow || smooth_silhouette || marks || hatch; }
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
    // --ragged AMOUNT[,SCALE]: noise of the object-space position added to n.l - alpha (fill and
    // shadow stroke alike); SCALE is the noise's feature size in model radii. 0: the clean curve.
    float ragged_amount = 0.0f;
    float ragged_scale = 0.15f;
    float line_taper = 0.0f;  // 0..1: how much the surface strokes' width varies along them
    // Samples per pixel; 0: one sample, hard-edged ink, the same pixels on every run (tests).
    // With 2 or more, strokes and the shadow line get soft edges (alpha to coverage).
    int msaa = 0;
    // The marks pass: a mark's size on screen, and where marks appear. A mark is kept in the lit
    // band 0 < n.l - alpha < mark_band (near the terminator), or where |k1| times the model's
    // radius is above mark_curvature (curved regions; a sphere is 1).
    float mark_size_px = 10.0f;
    float mark_band = 0.3f;
    float mark_curvature = 4.0f;
    // The hatch pass: stripes in the shadow and in the gray band 0 <= n.l - alpha < hatch_band,
    // hatch_spacing model radii apart on the surface.
    float hatch_band = 0.15f;
    float hatch_spacing = 0.025f;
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
    bool profile = false;          // print load and draw timings to stderr
    int bench_frames = 0;          // headless: also time this many frames of each pass
    std::string dump_segments;     // headless: write the surface strokes' segments here (tests)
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
