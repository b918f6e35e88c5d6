// curvature.h — principal curvatures and directions per vertex (Rusinkiewicz 2004).
#pragma once

#include <vector>

#include "emesh.h"
#include "vec3d.h"

namespace inkbake {

struct PrincipalCurvature {
    double k1 = 0, k2 = 0;  // k1 >= k2; positive where the surface bends away from its normal
    Vec3d d1;               // unit, tangent to the vertex normal: the direction of k1
};

// Per face, the second fundamental form that best explains (least squares) how the vertex
// normals change along the three sides; each face's tensor is turned into each corner vertex's
// tangent frame and averaged with mixed Voronoi area weights, then diagonalized. Uses the
// vertices' normals as stored. A vertex with no usable face gets k1 = k2 = 0 and the first axis
// of its tangent frame.
std::vector<PrincipalCurvature> principal_curvatures(const std::vector<emesh::Vertex>& vertices,
                                                     const std::vector<emesh::Triangle>& triangles);

}  // namespace inkbake
