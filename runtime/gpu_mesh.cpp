#include "gpu_mesh.h"

#include <climits>
#include <string>

#include "errors.h"
#include "gl_check.h"
#include "loaded_mesh.h"

namespace inkfin {

static_assert(sizeof(emesh::Vertex) == GpuMesh::kVertexStride, "vertex layout");
static_assert(offsetof(emesh::Vertex, normal) == GpuMesh::kVertexNormalOffset, "vertex layout");
static_assert(sizeof(emesh::Evo) == GpuMesh::kEvoStride, "EVO layout");
static_assert(sizeof(emesh::Evo) == GpuMesh::kEvoFloats * sizeof(float), "EVO layout");
static_assert(sizeof(emesh::Triangle) == 3 * sizeof(uint32_t), "triangle layout");

namespace {

// Immutable storage initialized from the mapping: the driver reads the pages directly.
template <class T>
GlBuffer buffer_from_section(const emesh::Span<T>& section) {
    if (section.empty()) return {};
    GlBuffer buffer = create_buffer();
    glNamedBufferStorage(buffer.get(), GLsizeiptr(section.size * sizeof(T)), section.data, 0);
    return buffer;
}

}  // namespace

GpuMesh upload_mesh(const LoadedMesh& mesh) {
    const emesh::View& view = mesh.view;
    // Draw calls take GLsizei (int) counts: 3 indices per triangle, 6 fin corners per edge.
    if (view.triangles.size > size_t(INT_MAX / 3) || view.evos.size > size_t(INT_MAX / 6) ||
        view.vertices.size > size_t(UINT32_MAX))
        throw Failure(kExitInternal, mesh.path,
                      "too_large: " + std::to_string(view.triangles.size) + " triangles and " +
                          std::to_string(view.evos.size) + " edges are more than one draw call takes");

    GpuMesh gpu;
    gpu.vertex_count = uint32_t(view.vertices.size);
    gpu.triangle_count = uint32_t(view.triangles.size);
    gpu.edge_count = uint32_t(view.evos.size);
    gpu.center = mesh.bbox_center;
    gpu.radius = mesh.radius;
    gpu.vertices = buffer_from_section(view.vertices);
    gpu.triangles = buffer_from_section(view.triangles);
    gpu.evos = buffer_from_section(view.evos);
    try {
        check_gl("uploading the mesh");
    } catch (Failure& failure) {
        failure.set_subject_if_empty(mesh.path);
        throw;
    }
    return gpu;
}

}  // namespace inkfin
