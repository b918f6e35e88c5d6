// triangulate.h — polygons to triangles, concave ones included (ear clipping in the polygon's
// plane), remembering which triangle sides were sides of the input polygon.
#pragma once

#include <cstdint>
#include <vector>

#include "polygon_soup.h"

namespace inkbake {

struct SoupTriangle {
    uint32_t v[3];             // welded vertex ids
    uint32_t n[3];             // given normal per corner, or kNoNormal
    uint8_t input_edge_mask;   // bit k: side v[k] -> v[(k+1)%3] is a side of the input polygon
    uint32_t polygon;          // the input polygon it came from (its triangles are consecutive)
};

struct TriangulateScratch {  // reused across polygons so large meshes allocate once
    std::vector<uint32_t> corners, prev, next;
    std::vector<double> u, w;
};

// Appends the triangles of one polygon. Consecutive corners that weld to the same vertex are
// merged first. Polygons are projected onto the plane of their Newell normal; a quad is split along
// its shorter valid diagonal, larger polygons are ear-clipped, which is correct for any simple
// polygon, concave or not; a polygon with no ear left (self-intersecting, or collinear corners)
// is finished as a fan.
void triangulate_polygon(uint32_t polygon, const uint32_t* vertices, const uint32_t* normals, size_t count,
                         const std::vector<Vec3f>& positions, std::vector<SoupTriangle>& out,
                         TriangulateScratch& scratch);

}  // namespace inkbake
