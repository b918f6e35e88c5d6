// The render library called in-process (inkfin/render.h), as a program embedding it would: one
// EGL context for the test process, a Model and a Renderer per picture, pixels read straight
// from the framebuffer. The look comes from inkview's own command-line words, parsed by
// inkview's parser, so a test states a picture once and it means the same as on the command
// line (tests/render/program_matches_library_test.cpp checks that the program draws the same).
#pragma once

#include <string>
#include <vector>

#include "render_harness.h"
#include "stroke_chains.h"

namespace inkfin_test {

// Makes the test process's one EGL context current (made on first use).
void make_test_context_current();

// The picture in the framebuffer bound for reading, top row first (as a PNG holds it).
Picture read_bound_picture(int width, int height);

// Draws `mesh` with inkview's words `look` (e.g. {"--size", "256x256", "--passes", "fill"});
// a failure (a bad word, a refused file, GL) fails the test and hands back an empty Picture.
// With INKFIN_TEST_PICTURES=DIR in the environment the picture is also saved as DIR/keep_as (when
// given), to look at what a failing test saw.
Picture draw_in_process(const std::string& mesh, const std::vector<std::string>& look, const std::string& keep_as = "");

// A picture and the chained strokes each surface pass drew for it (--dump-strokes' view).
struct FrameStrokes {
    Picture picture;
    std::vector<inkfin::DrawnStroke> outline, shadow, silhouette;
    int chain_gl_calls = 0;  // the chain stage's, both passes together
};
// Draws `mesh` with `look` once per azimuth in `azimuths_deg` (replacing --view's azimuth), with
// one Renderer, as a turntable does: the strokes carry from frame to frame.
std::vector<FrameStrokes> draw_frames_in_process(const std::string& mesh, const std::vector<std::string>& look,
                                                 const std::vector<float>& azimuths_deg);

}  // namespace inkfin_test
