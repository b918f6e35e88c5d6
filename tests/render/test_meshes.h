// Small meshes made in code for the render tests, written as .emesh with the format library
// (no inkbake needed): their images are known from geometry alone.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "emesh.h"
#include "scan_noise.h"

namespace inkfin_test {

struct TestMesh {
    std::vector<emesh::Vertex> vertices;
    std::vector<emesh::Triangle> triangles;  // counter-clockwise seen from outside
    // Empty, or per triangle the normal each corner shades with (hard edges where they differ
    // between triangles at one vertex): the file then holds render vertices (format 1.2).
    std::vector<std::array<std::array<float, 3>, 3>> corner_normals;
};

// The unit sphere about the origin: `segments` around the Y axis, `rings` from pole to pole;
// normals are the positions.
TestMesh make_uv_sphere(int segments, int rings);
// The unit icosphere: the icosahedron with every triangle split into four `levels` times and
// the new vertices pushed out to the sphere (levels 2: 162 vertices, 320 triangles); normals are
// the positions.
TestMesh make_icosphere(int levels);
// The unit sphere as a geodesic polyhedron: every face of the icosahedron cut into
// divisions^2 triangles by a grid of its edges' `divisions` parts, the points pushed out to the
// sphere (10 d^2 + 2 vertices, 20 d^2 triangles, more even than make_icosphere's steps of four);
// normals are the positions.
TestMesh make_geodesic_sphere(int divisions);
// make_geodesic_sphere(divisions) with each vertex moved along its radius by
// noise.amplitude * scan_noise() (scan_noise.h): the bumps of a scanned surface, the same on
// every run. Normals stay radial (not the bumps' normals): write it with write_obj() and let
// inkbake compute them, as it does for a scan.
TestMesh make_noisy_sphere(int divisions, const ScanNoise& noise);
// The sphere of issue 13's shape simplification test: make_noisy_sphere(kScanSphereDivisions,
// ScanNoise{}), about 40k triangles; `noisy` false gives the same mesh with no noise.
constexpr int kScanSphereDivisions = 45;  // 40500 triangles, 20252 vertices
TestMesh make_scan_sphere(bool noisy);
// The cube [-1, 1]^3, 8 shared corners, 12 triangles; normals point out of the corners.
TestMesh make_cube();
// make_cube() with hard edges: every corner shades with its face's normal (24 render vertices).
TestMesh make_flat_cube();
// make_cube() plus a cube half its size centered at (0, 0, -3): seen from +Z it lies wholly
// behind the first, so none of its edges may show.
TestMesh make_cube_hiding_a_cube();

// A Moebius strip about the Y axis: its center line the unit circle in the XZ plane, `segments`
// quads around, `across` quads over its width 2 * half_width, two triangles each. Non-orientable:
// its triangles are wound alike everywhere but at the seam, where the strip meets its own start
// upside down, so the edges there are INCONSISTENT (both triangles run them the same way).
TestMesh make_moebius_strip(int segments, int across, double half_width);
// An open tube of radius 1 about the Y axis from y = -half_length to half_length (`segments`
// around, `rings` along, no caps), then turned by tilt_deg about +Z; normals point outward.
TestMesh make_tilted_tube(int segments, int rings, double half_length, double tilt_deg);
// A torus about the Y axis: its centre circle of radius `major` in the XZ plane, its tube of
// radius `minor`, `around` quads round the axis and `across` round the tube; normals analytic.
TestMesh make_torus(int around, int across, double major, double minor);

// The whole .emesh file, valid as `emesh validate` checks it: the vertices some triangle uses
// (the others dropped), the triangles, the unique edges sorted by (smaller endpoint, larger
// endpoint) with f0 and f1 the two lowest triangles using them and the flags inkbake gives
// (BOUNDARY and NONMANIFOLD with ALWAYS_DRAW, INCONSISTENT, CREASE above crease_angle_deg,
// which META records), and EVOs built the way format/emesh.h describes (boundary and
// non-manifold edges get v3 = v2). Throws std::runtime_error when the result does not validate.
std::vector<uint8_t> to_emesh_bytes(const TestMesh& mesh, float crease_angle_deg = 40.0f);
// Writes to_emesh_bytes() to `path`; throws std::runtime_error on failure.
void write_emesh(const std::string& path, const TestMesh& mesh);
// The meshes as one OBJ model (positions and faces; inkbake makes the normals), for tests that
// need inkbake's own sections (FELD, SEED); throws std::runtime_error on failure.
void write_obj(const std::string& path, const std::vector<TestMesh>& parts);

}  // namespace inkfin_test
