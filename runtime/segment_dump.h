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
// Throws Failure (kExitIo) when the file cannot be written.
void write_segment_dump(const std::string& path, const std::vector<ContourSegment>& shadow,
                        const std::vector<ContourSegment>& silhouette);

}  // namespace inkfin
