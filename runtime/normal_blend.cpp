#include "normal_blend.h"

#include <algorithm>

#include "gl_check.h"
#include "shader_program.h"

namespace inkfin {
namespace {

constexpr GLuint kGroupSize = 64;      // blend_normals.comp's local_size_x

}  // namespace

bool NormalBlend::too_large(const GpuMesh& mesh) const {
    const size_t vertices = size_t(mesh.vertex_count) * GpuMesh::kVertexStride;
    const size_t smoothed = size_t(mesh.vertex_count) * mesh.smoothed_levels * 4;
    return max_storage_block_bytes_ >= 0 && std::max(vertices, smoothed) > size_t(max_storage_block_bytes_);
}

float NormalBlend::apply(GpuMesh& mesh, float amount) {
    if (!mesh.smoothed_normals || !mesh.file_vertices || mesh.vertex_count == 0) return 0.0f;
    if (max_storage_block_bytes_ < 0) glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_storage_block_bytes_);
    if (too_large(mesh)) return 0.0f;  // mesh.vertices keep the file's normals
    amount = std::clamp(amount, 0.0f, 1.0f);
    if (amount == mesh.simplify_applied) return amount;
    if (!program_) program_ = build_program({{GL_COMPUTE_SHADER, "blend_normals.comp"}});
    BlendBlock block;
    block.vertex_count = mesh.vertex_count;
    block.simplify = amount;
    block.simplify_levels = mesh.smoothed_levels;
    uniforms_.upload(block);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mesh.file_vertices.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh.vertices.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, mesh.smoothed_normals.get());
    glUseProgram(program_.get());
    glDispatchCompute(compute_groups(mesh.vertex_count, kGroupSize), 1, 1);
    // Read next as vertex attributes (fill, hatch) and as storage (strokes, marks).
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    mesh.simplify_applied = amount;
    return amount;
}

}  // namespace inkfin
