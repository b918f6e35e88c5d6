// --dump-segments: the GPU's extracted stroke segments as text, so a test can check on the CPU
// that chains meet exactly. Floats are written as their bit patterns (hex), so "the same point"
// means bit-identical, not close.
#pragma once

#include <string>
#include <vector>

#include "pass_contour.h"

namespace inkfin {

// One line per segment:
//   PASS a_lo a_hi b_lo b_hi ax ay az au bx by bz bu FREE
// PASS is `shadow` or `smooth-silhouette`; a_lo a_hi (b_lo b_hi) are the vertex indices of the
// edge the first (second) crossing lies on, smaller first (a joint inside a triangle, on the
// curved silhouette, is `key 4294967295`); then float bits in hex; FREE: bit 0 a, bit 1 b ends
// on a boundary edge.
// The dump's name under the rules every output follows (README.md, "Where outputs go"): a
// `.txt` file that is none of `inputs` (the mesh, the PNG), nor a device, FIFO or folder; "-" is
// standard output. Throws Failure (exit 1 or 2) before any work is done.
void check_segment_dump_output(const std::string& path, const std::vector<std::string>& inputs);

// Replaces the file atomically (or writes standard output for "-"). Throws Failure (kExitIo)
// when it cannot be written.
void write_segment_dump(const std::string& path, const std::vector<ContourSegment>& shadow,
                        const std::vector<ContourSegment>& silhouette);

}  // namespace inkfin
