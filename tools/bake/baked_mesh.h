// baked_mesh.h — the bake pipeline's data: options in, a mesh ready to write out.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "animation_bake.h"
#include "emesh.h"
#include "polygon_soup.h"
#include "uninitialized_allocator.h"

namespace inkbake {

enum class UpAxis { y, z };
enum class SubdivisionScheme { catmark, loop, bilinear };

struct BakeOptions {
    float weld_epsilon = 0.0f;       // 0: weld bit-identical positions only (-0 equals +0)
    UpAxis up = UpAxis::y;           // z: the input is Z-up and is turned to inkfin's Y-up
    // Creases (creases.h): edges above the angle on a run of at least crease_min_run model radii,
    // and hard normal edges. They are also auto smooth's hard edges and the edges subdivision
    // keeps sharp.
    float crease_angle_deg = 40.0f;
    float crease_min_run = 0.2f;     // 0: every edge above the angle (the plain angle rule)
    bool fix_orientation = true;     // make triangle winding consistent (and outward when closed)
    // Uniform subdivision (OpenSubdiv) of the welded polygons before anything else is built.
    int subdivide_levels = 0;
    SubdivisionScheme scheme = SubdivisionScheme::catmark;
    // Curvature and a smooth direction field (FELD section).
    bool field = false;
    int field_symmetry = 2;          // 2: a line field (strokes), 4: a cross field (hatching)
    float field_smoothing = 0.1f;    // smoothing length as a fraction of sqrt(surface area)
    // Blue-noise mark seeds (SEED section); 0: none.
    uint32_t marks = 0;
    // Smoothed normals for shape simplification (SNRM, smoothed_normals.h): one level per scale,
    // in model radii, increasing; empty: none.
    std::vector<float> simplify_scales;
};

// What the bake found and did, for -v, the metadata block and tests.
struct BakeStats {
    uint64_t input_positions = 0, input_polygons = 0;
    uint64_t welded_positions = 0;          // distinct positions after welding (used or not)
    uint64_t degenerate_dropped = 0;        // triangles that repeat a welded vertex
    uint64_t nonfinite_positions = 0;       // positions with NaN/inf, dropped with their faces
    uint64_t nonfinite_faces_dropped = 0;
    uint64_t given_normals_used = 0, computed_normals = 0, fallback_normals = 0;
    uint64_t unusable_given_normals = 0;    // corners whose given normal is zero, NaN or infinite
    uint64_t boundary_edges = 0, nonmanifold_edges = 0, crease_edges = 0, diagonal_edges = 0;
    uint64_t angle_crease_edges = 0;        // edges above the crease angle (the plain angle rule)
    uint64_t run_crease_edges = 0;          // of those, on a run of at least crease_min_run radii
    uint64_t hard_normal_edges = 0;         // edges whose faces use different render vertices
    uint64_t render_vertices = 0;           // 0 when the mesh needs none (every vertex one normal)
    uint64_t split_vertices = 0;            // welded vertices with two or more render vertices
    uint64_t inconsistent_edges_found = 0;  // before orientation repair
    uint64_t inconsistent_edges = 0;        // after (non-orientable parts keep some)
    uint64_t flipped_triangles = 0;
    uint64_t resplit_quads = 0;             // quads re-split so their diagonals do not collide
    uint64_t components = 0;
    uint64_t subdivision_input_faces = 0;   // welded polygons handed to OpenSubdiv
    uint64_t subdivision_output_faces = 0;  // faces of the finest level
    uint64_t sharp_edges = 0;               // input edges tagged infinitely sharp (creases, non-manifold)
    uint64_t dropped_given_normals = 0;     // given normals ignored because the surface was subdivided
    uint64_t field_undirected_vertices = 0; // vertices where the field solve gave no direction
    double seed_spacing = 0;                // every two seeds are at least this far apart (3D)
    // Source positions welded into a vertex whose skin or morph data differ from the first
    // one's (which the vertex keeps): SPEC.md's "first in source order" rule.
    uint64_t animation_differing_sources = 0;
};

// Wall-clock milliseconds per bake stage, for -v; never written into the file (bakes must be
// reproducible byte for byte).
struct StageTime {
    const char* stage;
    double ms;
};

// Filled at once in parallel by build_edges (see uninitialized_allocator.h).
using EdgeList = std::vector<emesh::Edge, UninitializedAllocator<emesh::Edge>>;

struct BakedMesh {
    std::vector<emesh::Vertex> vertices;
    std::vector<emesh::Triangle> triangles;
    EdgeList edges;
    // No EVOs: they are derived from edges and vertices as the file is written (evo.h).
    std::vector<emesh::FieldSample> field;  // empty unless BakeOptions::field
    std::vector<emesh::Seed> seeds;         // empty unless BakeOptions::marks
    // Format 1.2's render vertices (corner_normals.h): all three empty for a smooth mesh, whose
    // corners all shade with VERT's normals.
    std::vector<emesh::Vertex> render_vertices;
    std::vector<uint32_t> render_map;
    std::vector<emesh::Triangle> render_triangles;
    // SNRM: the drawn vertices' normals (render_vertices when there are any, else vertices)
    // smoothed at each of BakeOptions::simplify_scales; empty without.
    std::vector<uint32_t> smoothed_normals;
    // Format 1.4's skins, morph targets and clips; empty for a still source.
    BakedAnimation animation;
    BakeStats stats;
    std::vector<StageTime> stage_times;
    std::vector<std::string> warnings;
};

}  // namespace inkbake
