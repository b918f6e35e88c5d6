// smoothed_normals.h — the drawn vertices' normals smoothed over the surface at a few scales:
// the SNRM section, what inkview --simplify blends the shading toward (large, simple shadow
// shapes on a noisy scan, Mignola's abstraction).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emesh.h"

namespace inkbake {

// The default scales of inkbake --simplify, in model radii, finest first: about a scan's bumps,
// a feature (a nose, a knuckle), and a limb.
inline const std::vector<float> kDefaultSimplifyScales = {0.02f, 0.05f, 0.12f};

// inkbake --simplify-scales: "0.02,0.05,0.12" into `scales`. false with `problem` set ("scale 2
// (0.01) is not above scale 1 (0.02)", ...) unless there are 1 to emesh::kMaxSmoothedLevels
// numbers, each above 0 and at most 10, increasing.
bool parse_simplify_scales(const std::string& text, std::vector<float>& scales, std::string& problem);

// For each scale s (model radii, > 0), the normals diffused over the surface for a time t with
// sqrt(2 t) = s * radius: one implicit heat step (M + t L) X = M N over the cotangent Laplacian L
// (negative cotangents clamped to 0, so the step never overshoots) and the mixed-area mass M,
// then renormalized. The surface is the one given: pass the render vertices and triangles, and
// the diffusion stops at hard edges, whose sides do not share vertices, so a cube's faces stay
// flat. A vertex whose smoothed normal vanishes (both sides of a thin sheet meeting) keeps its
// own. Returns levels * vertices.size() encode_octahedral() words, level by level (SNRM's layout).
std::vector<uint32_t> smoothed_normals(const std::vector<emesh::Vertex>& vertices,
                                       const std::vector<emesh::Triangle>& triangles, const std::vector<float>& scales,
                                       double radius);

}  // namespace inkbake
