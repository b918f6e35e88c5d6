#include "gpu_mesh.h"

#include <algorithm>
#include <climits>
#include <exception>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "inkfin/failure.h"
#include "edge_smoothed_normals.h"
#include "gl_check.h"
#include "loaded_mesh.h"

namespace inkfin {

static_assert(sizeof(emesh::Vertex) == GpuMesh::kVertexStride, "vertex layout");
static_assert(offsetof(emesh::Vertex, normal) == GpuMesh::kVertexNormalOffset, "vertex layout");
static_assert(sizeof(emesh::Evo) == GpuMesh::kEvoStride, "EVO layout");
static_assert(sizeof(emesh::Evo) == GpuMesh::kEvoFloats * sizeof(float), "EVO layout");
static_assert(sizeof(emesh::Triangle) == 3 * sizeof(uint32_t), "triangle layout");
static_assert(sizeof(emesh::FieldSample) == GpuMesh::kFieldStride, "field layout");
static_assert(sizeof(emesh::Seed) == GpuMesh::kSeedStride, "seed layout");

namespace {

// Immutable storage initialized from the mapping: the driver reads the pages directly.
template <class T>
GlBuffer buffer_from_section(const emesh::Span<T>& section, const char* what) {
    if (section.empty()) return {};
    GlBuffer buffer = create_buffer();
    buffer_storage_checked(buffer.get(), section.size * sizeof(T), section.data, 0, what);
    return buffer;
}

// A GPU-side copy of `source` (its first `bytes`), for the pose stage and the blend to rewrite.
GlBuffer gpu_copy(const GlBuffer& source, size_t bytes, const char* what) {
    GlBuffer copy = create_buffer();
    buffer_storage_checked(copy.get(), bytes, nullptr, 0, what);
    if (bytes > 0) glCopyNamedBufferSubData(source.get(), copy.get(), 0, 0, GLsizeiptr(bytes));
    return copy;
}

// The pose stage's inputs (GpuMesh::Animation) and the copies it rewrites; `vertices` is
// already a copy (file_vertices the file's).
void upload_animation(const emesh::View& view, GpuMesh& gpu) {
    GpuMesh::Animation& a = gpu.animation;
    a.welded_count = uint32_t(view.vertices.size);
    a.influences_per_vertex = view.influences_per_vertex;
    a.joint_count = uint32_t(view.joints.size);
    a.target_count = uint32_t(view.morph_targets.size);
    a.bind = buffer_from_section(view.bind, "the BIND section");
    a.render_bind_normals = buffer_from_section(view.render_bind_normals, "the RBND section");
    a.influences = buffer_from_section(view.skin, "the SKIN section");
    a.morph_deltas = buffer_from_section(view.morph_deltas, "the MRPH section");
    a.render_morph_deltas = buffer_from_section(view.render_morph_deltas, "the RMPH section");
    a.render_map = buffer_from_section(view.render_map, "the RMAP section");
    a.edges = buffer_from_section(view.edges, "the EDGE section");
    a.skin_matrices = create_buffer();
    buffer_storage_checked(a.skin_matrices.get(), std::max<size_t>(1, view.joints.size) * 64, nullptr,
                           GL_DYNAMIC_STORAGE_BIT, "the skin matrices");
    a.morph_weights = create_buffer();
    buffer_storage_checked(a.morph_weights.get(), std::max<size_t>(1, view.morph_targets.size) * 4, nullptr,
                           GL_DYNAMIC_STORAGE_BIT, "the morph weights");
    gpu.file_evos = std::move(gpu.evos);
    gpu.evos = gpu_copy(gpu.file_evos, view.evos.size * sizeof(emesh::Evo), "the posed EVOs");
    if (!view.render_vertices.empty()) {
        gpu.welded_vertices = create_buffer();
        buffer_storage_checked(gpu.welded_vertices.get(), view.vertices.size * sizeof(emesh::Vertex), view.vertices.data,
                               0, "the posed welded vertices");
    }
    if (gpu.field) {
        gpu.file_field = std::move(gpu.field);
        gpu.field = gpu_copy(gpu.file_field, size_t(gpu.vertex_count) * GpuMesh::kFieldStride, "the posed field");
    }
}

// The boundary bits of each triangle (see GpuMesh::triangle_boundary_edges), from the EDGE
// section: a pass over the edges, reading each boundary edge's one face. Empty when there are none.
// The same pass notes whether any edge is INCONSISTENT (GpuMesh::inconsistent_windings).
std::vector<uint32_t> boundary_bits(const emesh::View& view, bool& inconsistent) {
    std::vector<uint32_t> bits;
    inconsistent = false;
    for (size_t e = 0; e < view.edges.size; ++e) {
        const emesh::Edge& edge = view.edges.data[e];
        inconsistent = inconsistent || (edge.flags & emesh::kEdgeInconsistent);
        if (!(edge.flags & emesh::kEdgeBoundary)) continue;
        if (bits.empty()) bits.assign(view.triangles.size, 0);
        const uint32_t* v = view.triangles.data[edge.f0].v;  // f0 < triangle count: emesh::open() checked
        for (uint32_t k = 0; k < 3; ++k) {
            const uint32_t a = v[k], b = v[(k + 1) % 3];
            if ((a == edge.v0 && b == edge.v1) || (a == edge.v1 && b == edge.v0)) bits[edge.f0] |= 1u << k;
        }
    }
    return bits;
}

// The corner of triangle `t` (0, 1 or 2) that is welded vertex `v`; 3 when none is.
uint32_t corner_of(const emesh::Triangle& t, uint32_t v) {
    for (uint32_t k = 0; k < 3; ++k)
        if (t.v[k] == v) return k;
    return 3;
}

// An interior edge as its two triangles hold it: the side slot k (the side (v[k], v[k+1])) it is
// in each, and whether the two draw it with the same render vertices (a hard edge: not).
struct SharedEdge {
    uint32_t slot0 = 0, slot1 = 0;
    bool same_render_vertices = true;
};

// Edge `edge` as its faces f0 and f1 hold it; false for a boundary edge (or one whose faces do
// not hold it: open() checked that EDGE names TRIS, so that is defensive).
bool shared_edge(const emesh::View& view, const emesh::Edge& edge, SharedEdge& shared) {
    if (edge.f1 == emesh::kNoIndex) return false;
    const emesh::Triangle& welded0 = view.triangles.data[edge.f0];
    const emesh::Triangle& welded1 = view.triangles.data[edge.f1];
    const uint32_t a0 = corner_of(welded0, edge.v0), b0 = corner_of(welded0, edge.v1);
    const uint32_t a1 = corner_of(welded1, edge.v0), b1 = corner_of(welded1, edge.v1);
    if (a0 == 3 || b0 == 3 || a1 == 3 || b1 == 3) return false;
    // The side (v[k], v[k+1]) is slot k: the slot whose two corners are the edge's.
    auto slot = [](uint32_t a, uint32_t b) { return (a + 1) % 3 == b ? a : b; };
    shared.slot0 = slot(a0, b0);
    shared.slot1 = slot(a1, b1);
    shared.same_render_vertices = true;
    if (view.render_triangles.size == view.triangles.size && view.render_triangles.size > 0) {
        const emesh::Triangle& render0 = view.render_triangles.data[edge.f0];
        const emesh::Triangle& render1 = view.render_triangles.data[edge.f1];
        shared.same_render_vertices = render0.v[a0] == render1.v[a1] && render0.v[b0] == render1.v[b1];
    }
    return true;
}

// Adds to the boundary bits (see GpuMesh::triangle_boundary_edges) the hard edges of a file with
// render vertices: edges whose two triangles use different render vertices at an end (the normals
// split there). The surface strokes end there instead of running across, as they do at a
// boundary, since the shading on the two sides differs. Returns how many edges are hard.
size_t add_hard_edges(const emesh::View& view, std::vector<uint32_t>& bits) {
    size_t hard = 0;
    for (size_t e = 0; e < view.edges.size; ++e) {
        const emesh::Edge& edge = view.edges.data[e];
        SharedEdge shared;
        if (!shared_edge(view, edge, shared) || shared.same_render_vertices) continue;
        if (bits.empty()) bits.assign(view.triangles.size, 0);
        bits[edge.f0] |= 1u << shared.slot0;
        bits[edge.f1] |= 1u << shared.slot1;
        ++hard;
    }
    return hard;
}

// The triangle across each side of each triangle (see GpuMesh::triangle_neighbours), from the
// EDGE section: a pass over the edges with two faces, where both faces draw the edge with the
// same render vertices (a hard edge stays unlinked, as the strokes end there).
std::vector<uint32_t> triangle_neighbours(const emesh::View& view) {
    std::vector<uint32_t> across(view.triangles.size * 3, emesh::kNoIndex);
    for (size_t e = 0; e < view.edges.size; ++e) {
        const emesh::Edge& edge = view.edges.data[e];
        SharedEdge shared;
        if (!shared_edge(view, edge, shared) || !shared.same_render_vertices) continue;
        across[3 * size_t(edge.f0) + shared.slot0] = edge.f1;
        across[3 * size_t(edge.f1) + shared.slot1] = edge.f0;
    }
    return across;
}

// FELD per render vertex: each takes its welded vertex's sample (the passes index the field by
// the vertex they draw). A copy, made only for files with render vertices and a field.
std::vector<emesh::FieldSample> field_per_render_vertex(const emesh::View& view) {
    std::vector<emesh::FieldSample> field(view.render_map.size);
    for (size_t i = 0; i < view.render_map.size; ++i) field[i] = view.field.data[view.render_map.data[i]];
    return field;
}

// One bit per edge, set where the bake flagged the edge CREASE (what the outline draws by
// default). Empty when no edge is a crease.
std::vector<uint32_t> crease_bits(const emesh::View& view) {
    std::vector<uint32_t> bits;
    for (size_t e = 0; e < view.edges.size; ++e) {
        if (!(view.edges.data[e].flags & emesh::kEdgeCrease)) continue;
        if (bits.empty()) bits.assign((view.edges.size + 31) / 32, 0);
        bits[e / 32] |= 1u << (e % 32);
    }
    return bits;
}

// Per edge its two welded vertices, from the EDGE section (see GpuMesh::edge_vertices).
std::vector<uint32_t> edge_vertex_pairs(const emesh::View& view) {
    std::vector<uint32_t> pairs(view.edges.size * 2);
    for (size_t e = 0; e < view.edges.size; ++e) {
        pairs[2 * e] = view.edges.data[e].v0;
        pairs[2 * e + 1] = view.edges.data[e].v1;
    }
    return pairs;
}

// The mesh's surface area, read from the mapped sections (no copy), for the seeds' density.
double surface_area(const emesh::View& view) {
    double area = 0.0;
    for (size_t t = 0; t < view.triangles.size; ++t) {
        const uint32_t* v = view.triangles.data[t].v;
        const float* a = view.vertices.data[v[0]].position;
        const float* b = view.vertices.data[v[1]].position;
        const float* c = view.vertices.data[v[2]].position;
        const double e1[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
        const double e2[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
        const double x = e1[1] * e2[2] - e1[2] * e2[1], y = e1[2] * e2[0] - e1[0] * e2[2],
                     z = e1[0] * e2[1] - e1[1] * e2[0];
        area += 0.5 * std::sqrt(x * x + y * y + z * z);
    }
    return area;
}

}  // namespace

GpuMesh upload_mesh(LoadedMesh& mesh) {
    const emesh::View& view = mesh.view;
    // Draw calls take GLsizei (int) counts: 3 indices per triangle, 6 fin corners per edge.
    if (view.triangles.size > size_t(INT_MAX / 3) || view.evos.size > size_t(INT_MAX / 6) ||
        view.vertices.size > size_t(UINT32_MAX))
        throw Failure(kExitInternal, mesh.path,
                      "too_large: " + std::to_string(view.triangles.size) + " triangles and " +
                          std::to_string(view.evos.size) + " edges are more than one draw call takes");

    // With render vertices (format 1.2) the surface passes draw those, split where the normals
    // are: the hard edges keep them. Topology (EDGE, EVOS) stays on the welded vertices.
    const bool split = !view.render_vertices.empty();
    GpuMesh gpu;
    gpu.vertex_count = uint32_t(split ? view.render_vertices.size : view.vertices.size);
    gpu.triangle_count = uint32_t(view.triangles.size);
    gpu.edge_count = uint32_t(view.evos.size);
    gpu.welded_vertex_count = uint32_t(view.vertices.size);
    gpu.center = mesh.bbox_center;
    gpu.radius = mesh.radius;
    try {
        gpu.vertices = split ? buffer_from_section(view.render_vertices, "the RVTX section")
                             : buffer_from_section(view.vertices, "the VERT section");
        gpu.triangles = split ? buffer_from_section(view.render_triangles, "the RTRI section")
                              : buffer_from_section(view.triangles, "the TRIS section");
        gpu.evos = buffer_from_section(view.evos, "the EVOS section");
        if (split && !view.field.empty()) {
            const std::vector<emesh::FieldSample> field = field_per_render_vertex(view);
            gpu.field = buffer_from_section(emesh::Span<emesh::FieldSample>{field.data(), field.size()},
                                            "the FELD section per render vertex");
        } else {
            gpu.field = buffer_from_section(view.field, "the FELD section");
        }
        gpu.seeds = buffer_from_section(view.seeds, "the SEED section");
        if (!view.smoothed_normals.empty() || view.animated()) {
            // The passes read `vertices`; the blend and the pose stage rewrite it from the file's copy.
            gpu.file_vertices = std::move(gpu.vertices);
            gpu.vertices = gpu_copy(gpu.file_vertices, size_t(gpu.vertex_count) * GpuMesh::kVertexStride,
                                    "the drawn vertices' copy");
        }
        if (view.animated()) upload_animation(view, gpu);
        if (!view.smoothed_normals.empty()) {
            gpu.smoothed_normals = buffer_from_section(view.smoothed_normals, "the SNRM section");
            const std::vector<uint32_t> edges = edge_smoothed_normals(view);
            gpu.edge_smoothed_normals = buffer_from_section(emesh::Span<uint32_t>{edges.data(), edges.size()},
                                                            "the edges' smoothed normals");
            gpu.smoothed_levels = uint32_t(view.smoothed_levels());
        }
        if (!view.animated()) {
            const std::vector<uint32_t> pairs = edge_vertex_pairs(view);
            gpu.edge_vertices = buffer_from_section(emesh::Span<uint32_t>{pairs.data(), pairs.size()},
                                                    "the edges' vertex pairs");
        }
    } catch (Failure& failure) {
        failure.set_subject_if_empty(mesh.path);
        throw;
    }
    if (view.seeds.size > size_t(INT_MAX / 6))
        throw Failure(kExitInternal, mesh.path,
                      "too_large: " + std::to_string(view.seeds.size) + " seeds are more than one draw call takes");
    gpu.seed_count = uint32_t(view.seeds.size);
    if (gpu.seed_count > 0) gpu.area_per_seed = float(surface_area(view) / double(gpu.seed_count));
    std::vector<uint32_t> boundary = boundary_bits(view, gpu.inconsistent_windings);
    gpu.has_boundary = !boundary.empty();
    if (split) gpu.hard_edge_count = uint32_t(add_hard_edges(view, boundary));
    if (!boundary.empty()) {
        gpu.triangle_boundary_edges = create_buffer();
        glNamedBufferStorage(gpu.triangle_boundary_edges.get(), GLsizeiptr(boundary.size() * sizeof(uint32_t)),
                             boundary.data(), 0);
    }
    {
        const std::vector<uint32_t> across = triangle_neighbours(view);
        gpu.triangle_neighbours = buffer_from_section(emesh::Span<uint32_t>{across.data(), across.size()},
                                                      "the triangles' neighbours");
    }
    // From 1.2 on, CREASE is the bake's decision of what to draw (SPEC.md); in a 1.0 or 1.1 file
    // it only says an edge is sharper than the bake's crease angle, which on a scan flags its
    // noise: those are drawn only when asked for (--crease-angle).
    const std::vector<uint32_t> creases = view.header->minor >= 2 ? crease_bits(view) : std::vector<uint32_t>{};
    if (!creases.empty()) {
        gpu.crease_bits = create_buffer();
        glNamedBufferStorage(gpu.crease_bits.get(), GLsizeiptr(creases.size() * sizeof(uint32_t)), creases.data(), 0);
    }
    try {
        check_gl("uploading the mesh");
    } catch (Failure& failure) {
        failure.set_subject_if_empty(mesh.path);
        throw;
    }
    // Checked after the last read of the mapping, the hash threads' included: a file truncated
    // or rewritten while it was checked and copied (the truncation guard turned any fault into
    // zeros) is not drawn, and is reported as changed rather than as damaged.
    std::exception_ptr hash_failure;  // the HashMismatch itself, not a sliced copy
    try {
        finish_hash_check(mesh);
    } catch (const Failure&) {
        hash_failure = std::current_exception();
    }
    if (emesh::Error error = mesh.file.check_unchanged()) throw Failure(kExitIo, mesh.path, error.message);
    if (hash_failure) std::rethrow_exception(hash_failure);
    return gpu;
}

GlVertexArray surface_vertex_array(const GpuMesh& mesh) {
    GlVertexArray vertex_array = create_vertex_array();
    if (!mesh.vertices || !mesh.triangles) return vertex_array;
    const GLuint vao = vertex_array.get();
    glVertexArrayVertexBuffer(vao, 0, mesh.vertices.get(), 0, GpuMesh::kVertexStride);
    glVertexArrayElementBuffer(vao, mesh.triangles.get());
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, 0, 0);
    glEnableVertexArrayAttrib(vao, 1);
    glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, GpuMesh::kVertexNormalOffset);
    glVertexArrayAttribBinding(vao, 1, 0);
    return vertex_array;
}

}  // namespace inkfin
