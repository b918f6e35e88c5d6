// The GPU side of a loaded mesh: immutable buffers made straight from the mapped file's
// sections. This is the one bridge from file data to GL; passes take a GpuMesh, never the file.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "gl_objects.h"

namespace inkfin {

struct LoadedMesh;

struct GpuMesh {
    // The byte layouts of the buffers (they are the file's, see format/emesh.h). Passes use
    // these to describe vertex formats and shader storage without including the format header.
    static constexpr GLsizei kVertexStride = 24;       // position xyz, normal xyz
    static constexpr GLuint kVertexNormalOffset = 12;
    static constexpr GLsizei kEvoStride = 72;          // v0, v1, v2, v3, n0, n1 (vec3 each)
    static constexpr int kEvoFloats = 18;
    static constexpr GLsizei kFieldStride = 32;        // direction xyz, k1, principal xyz, k2
    static constexpr GLsizei kSeedStride = 24;         // face, id, barycentric xyz, phase

    GlBuffer vertices;   // 0 when the mesh has none
    GlBuffer triangles;  // uint32 indices, 3 per triangle
    GlBuffer evos;       // one Edge Vertex Object per unique edge
    // Per triangle, a uint whose bit k says its edge (v[k], v[k+1]) is a boundary (one triangle
    // uses it) or a hard edge (its two triangles use different render vertices there): where the
    // surface strokes end freely. Derived from the EDGE section (and RTRI) at load, and only made
    // when the mesh has such edges (0 otherwise). `two_sided` shading asks for boundaries only,
    // so it reads has_boundary.
    GlBuffer triangle_boundary_edges;
    bool has_boundary = false;     // some edge has one triangle: the surface is open, both sides show
    // Per triangle corner k (3 uints a triangle), the triangle across its edge (v[k], v[k+1]), or
    // 0xffffffff at a boundary, a hard edge or an edge of more than two triangles: where the
    // surface strokes' pieces are linked into chains (contour_link.comp). From EDGE at load.
    GlBuffer triangle_neighbours;
    uint32_t hard_edge_count = 0;  // edges where the render vertices split
    // One bit per edge (bit e % 32 of word e / 32): the bake flagged edge e CREASE. From the EDGE
    // section at load, in files of minor 2 or later (where CREASE is the bake's decision); 0 when
    // no edge is a crease or the file is older.
    GlBuffer crease_bits;
    // Per edge its two welded vertices (a uvec2: EDGE's v0, v1), what the outline's segments are
    // keyed and linked by (outline_segments.h). Made at load for a still file; an animated file
    // has EDGE itself on the GPU (animation.edges, 8 words an edge) and gets none.
    GlBuffer edge_vertices;
    // Some edge is INCONSISTENT (its two triangles run it the same way: inkbake
    // --keep-orientation, a non-orientable surface): the windings do not say which side of the
    // surface faces out. From the EDGE section at load.
    bool inconsistent_windings = false;
    // The bake's surface analysis (FELD, one per vertex) and mark seeds (SEED): 0 when the file
    // has none; the marks pass needs both.
    GlBuffer field;
    GlBuffer seeds;
    // Shape simplification, from SNRM (0 without): the drawn vertices' smoothed normals and the
    // edges' (edge_smoothed_normals.h), smoothed_levels levels of octahedral words each. With
    // them `vertices` is a GPU-side copy of `file_vertices`, whose normals NormalBlend rewrites
    // for the amount of simplification drawn (simplify_applied; 0: the file's own normals).
    GlBuffer smoothed_normals;
    GlBuffer edge_smoothed_normals;
    GlBuffer file_vertices;
    uint32_t smoothed_levels = 0;
    float simplify_applied = 0.0f;
    uint32_t seed_count = 0;
    // The surface area each seed stands for (total area / seed count, world units squared): what
    // the marks pass turns into a seed density on screen. 0 without seeds.
    float area_per_seed = 0.0f;
    // Animation (format 1.4; pose_stage.h): the pose stage's inputs, made only for an animated
    // file. With them `vertices`, `evos` and `field` are GPU-side copies the pose stage rewrites
    // for each posed frame (and puts back from `file_vertices`, `file_evos`, `file_field` for the
    // rest pose), and a file with render vertices gets `welded_vertices`, the posed welded
    // vertices the fins are built from.
    struct Animation {
        GlBuffer bind;                 // BIND: 24 bytes per welded vertex
        GlBuffer render_bind_normals;  // RBND: 12 per render vertex (files with render vertices)
        GlBuffer influences;           // SKIN: 8 * influences_per_vertex per welded vertex
        GlBuffer morph_deltas;         // MRPH, 0 without morph targets
        GlBuffer render_morph_deltas;  // RMPH
        GlBuffer render_map;           // RMAP (files with render vertices)
        GlBuffer edges;                // EDGE: what the EVOs are built again from
        GlBuffer skin_matrices;        // this frame's: a mat4 per joint
        GlBuffer morph_weights;        // this frame's: a float per target
        uint32_t welded_count = 0;
        uint32_t influences_per_vertex = 0;
        uint32_t joint_count = 0;
        uint32_t target_count = 0;
        bool posed = false;            // the buffers hold a pose, not the file's rest pose
        bool evos_stale = false;       // posed, but `evos` still the last pose's (PoseStage::build_evos)
        uint64_t evos_serial = 0;      // changes whenever `evos` are written (paper fins expand them again)
    } animation;
    bool animated() const { return bool(animation.bind); }
    GlBuffer welded_vertices;  // animated, with render vertices: the posed welded vertices
    GlBuffer file_evos;        // animated: the file's EVOS (the rest pose's)
    GlBuffer file_field;       // animated, with a field: the file's, per drawn vertex
    uint32_t vertex_count = 0;  // of `vertices`: the render vertices when the file has them
    uint32_t welded_vertex_count = 0;  // VERT's: the vertices EDGE and EVOS are made of
    uint32_t triangle_count = 0;
    uint32_t edge_count = 0;
    glm::vec3 center{0.0f};
    float radius = 1.0f;

    size_t bytes() const {
        return size_t(vertex_count) * kVertexStride + size_t(triangle_count) * 12 +
               size_t(edge_count) * kEvoStride + (field ? size_t(vertex_count) * kFieldStride : 0) +
               size_t(seed_count) * kSeedStride + (crease_bits ? (size_t(edge_count) + 31) / 32 * 4 : 0) +
               (edge_vertices ? size_t(edge_count) * 8 : 0) +
               (file_vertices ? size_t(vertex_count) * kVertexStride : 0) +
               size_t(smoothed_levels) * (size_t(vertex_count) + size_t(edge_count)) * 4 + animation_bytes();
    }
    // The pose stage's inputs and the copies it rewrites (0 for a still file).
    size_t animation_bytes() const {
        if (!animated()) return 0;
        const Animation& a = animation;
        const size_t welded = a.welded_count, render = welded_vertices ? vertex_count : 0;
        // Per welded vertex BIND, SKIN, MRPH (and the posed copy when split); per render vertex
        // RBND, RMPH, RMAP; per edge EDGE and the file's EVOs beside the posed ones.
        return welded * (24 + 8 * size_t(a.influences_per_vertex) + 24 * size_t(a.target_count) + (render ? 24 : 0)) +
               render * (12 + 12 * size_t(a.target_count) + 4) + size_t(edge_count) * (32 + kEvoStride) +
               size_t(a.joint_count) * 64 + size_t(a.target_count) * 4 + (file_field ? size_t(vertex_count) * kFieldStride : 0);
    }
};

// Hands the mapped sections to glNamedBufferStorage (no copy on our side) while load_mesh()'s
// threads check the hashes, then waits for them: nothing is returned, so nothing is drawn, from a
// file whose hashes fail. The counts were checked by emesh::open(); this adds the limits of GL's
// signed draw counts. Throws Failure: kExitIo when the file was truncated or rewritten while it
// was being read (that comes first: such a file's hashes fail too), kExitInvalidFile when a hash
// differs, kExitInternal when GL cannot hold it (the buffers made so far are freed).
GpuMesh upload_mesh(LoadedMesh& mesh);

// A vertex array over the mesh's triangles with VERT's position at attribute 0 and its normal at
// attribute 1 (binding 0): what every pass that rasterizes the surface starts from. Empty (no
// bindings) when the mesh has no vertices or triangles.
GlVertexArray surface_vertex_array(const GpuMesh& mesh);

}  // namespace inkfin
