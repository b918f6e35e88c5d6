// crease_runs.h — which edges above the crease angle are creases: the ones on a long enough line.
//
// A dihedral angle above --crease-angle alone makes creases of scan noise: a scanned surface has
// small triangles whose neighbours tilt at random, and on the Stanford bunny 551 edges exceed 40
// degrees. A designed edge (a box's side, a cylinder's rim, a blade's edge) is different: it runs
// on as a line, one ridge (or one valley) from end to end, for a good part of the model's size.
// So a candidate (an edge above the angle) is a crease only when it lies on such a run:
//
//  - At every vertex, candidates are paired into runs that continue "roughly straight": the
//    direction turns by at most kMaxRunTurnDeg from one edge to the next, and both bend the same
//    way (both ridges or both valleys). Noise edges zigzag and alternate ridge and valley, so they
//    form short runs even where they touch each other in large connected networks; a cylinder rim
//    of n segments turns by 360/n degrees per vertex and stays one run (n >= 8). A vertex where
//    more than four candidates meet (a spike, a cone's tip) is no point of a line and links none.
//  - A run is kept when its total length is at least `min_length` (--crease-min-run model radii).
//  - A short candidate whose two ends both lie on kept runs is kept too: the short side of a thin
//    plate joins its long edges at right angles, so it is no continuation of them, and yet it is
//    the same designed edge network.
//
// The bake uses this for the CREASE flags and the hard edges of auto smooth (on the candidates of
// crease_candidates.h), and for the edges subdivision keeps sharp (subdivide.h), so they agree.
#pragma once

#include <cstdint>
#include <vector>

#include "vec3d.h"

namespace inkbake {

// The largest turn from one edge of a run to the next, in degrees (see above).
constexpr double kMaxRunTurnDeg = 45.0;

// An edge whose two faces meet at more than the crease angle.
struct CreaseCandidate {
    uint32_t v0, v1;  // endpoints
    Vec3d p0, p1;     // their positions
    bool ridge;       // the faces bend away from their normals across it (convex); else a valley
    // Above the angle on its faces alone, not on a wider look (crease_candidates.h): never kept,
    // but it still counts among the candidates meeting at its ends (more than four: a spike), since
    // a spike is a spike however its edges are judged.
    bool noise = false;
};

// Per candidate, 1 when it lies on a kept run (or joins two), else 0; min_length <= 0 keeps every
// candidate that is not noise. Deterministic: the candidates' order matters only where ties are
// broken, by index.
std::vector<uint8_t> select_crease_runs(const std::vector<CreaseCandidate>& candidates, double min_length);

}  // namespace inkbake
