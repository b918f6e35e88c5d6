// polygon_soup.h — what every importer produces: polygons over an unwelded position list.
//
// Importers only parse. They do not weld, triangulate, compute normals or drop degenerate
// faces: the bake pipeline (tools/bake/) does that once, for every format alike, so the
// counting rules of docs/conventions.md hold whatever the input was.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace inkbake {

struct Vec3f {
    float x, y, z;
};

constexpr uint32_t kNoNormal = 0xFFFFFFFFu;

struct SoupAnimation;  // soup_animation.h

struct PolygonSoup {
    std::vector<Vec3f> positions;      // as read (world space for scenes), may hold NaN/inf
    std::vector<Vec3f> normals;        // given normals, indexed by corner_normal
    // Polygon i has corners [face_offsets[i], face_offsets[i+1]) in corner_position.
    // face_offsets starts with 0 and has one more entry than there are polygons.
    std::vector<uint32_t> face_offsets{0};
    std::vector<uint32_t> corner_position;  // indices into positions, checked by the importer
    std::vector<uint32_t> corner_normal;    // empty, or one per corner (kNoNormal where none)
    std::vector<std::string> warnings;      // one line each, no file name, no "warning:" prefix
    // Skins, morph targets and clips (glTF only); null for a still source. Per position, so
    // positions are then the rest pose (soup_animation.h).
    std::shared_ptr<SoupAnimation> animation;

    size_t polygon_count() const { return face_offsets.size() - 1; }
    // Appends one polygon; `normals` may be null (no given normals for it).
    void add_polygon(const uint32_t* positions_idx, const uint32_t* normals_idx, size_t n);
};

// Import failure: `kind` picks the exit code (io -> 2, invalid -> 3); `message` has no file name.
struct ImportError {
    enum Kind { none, io, invalid } kind = none;
    std::string message;
    explicit operator bool() const { return kind != none; }
};

}  // namespace inkbake
