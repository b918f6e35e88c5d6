// --dump-strokes: the chained strokes as drawn, one JSON object a line,
//   {"pass": "outline"|"shadow"|"silhouette", "closed": true|false, "points": [[x, y, s, v], ...]}
// x, y in the picture's pixels (origin top left, y down), s the brush parameter in pixels the
// texture is read at, v 1 where the stroke's centre is seen and 0 where it is hidden. A closed
// stroke's points go once round (the first is not repeated). With --turntable or --frames, one
// file per frame, named from a pattern like -o's (strokes_%03d.jsonl).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "inkfin/render.h"
#include "stroke_chains.h"

namespace inkfin {

using PassStrokes = std::pair<const char*, std::vector<DrawnStroke>>;  // the pass's name, its strokes

// The dump's name under the rules every output follows (README.md, "Where outputs go"): a
// `.jsonl` file that is none of `inputs` nor a device, FIFO or folder; "-" is standard output
// (not for a sequence). `frames` > 0: the name must number its frames (frame_names.h), and each
// frame's name is checked. Throws Failure (exit 1 or 2) before any work is done.
void check_stroke_dump_output(const std::string& path, const std::vector<std::string>& inputs, int frames);

// The strokes `renderer` drew in its last draw, for each chained pass `settings` selected.
std::vector<PassStrokes> drawn_strokes(Renderer& renderer, const InkSettings& settings);

// The dump's text for one frame.
std::string stroke_dump_text(const std::vector<PassStrokes>& passes);

// Replaces the file atomically (or writes standard output for "-"). Throws Failure (kExitIo).
void write_stroke_dump(const std::string& path, const std::string& text);

}  // namespace inkfin
