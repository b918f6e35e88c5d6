#include "pose_stage.h"

#include <algorithm>
#include <string>

#include "inkfin/failure.h"
#include "gl_check.h"
#include "shader_program.h"

namespace inkfin {

namespace {

constexpr unsigned kGroupSize = 64;  // local_size_x of both programs

void copy_buffer(const GlBuffer& from, const GlBuffer& to, size_t bytes) {
    if (from && to && bytes > 0) glCopyNamedBufferSubData(from.get(), to.get(), 0, 0, GLsizeiptr(bytes));
}

}  // namespace

void PoseStage::pose_vertices(GpuMesh& mesh, bool render, const GlBuffer& out) {
    const GpuMesh::Animation& a = mesh.animation;
    PoseBlock block;
    block.vertex_count = render ? mesh.vertex_count : a.welded_count;
    block.welded_count = a.welded_count;
    block.influences = a.influences_per_vertex;
    block.target_count = a.target_count;
    block.render = render ? 1u : 0u;
    // The field belongs to the drawn vertices: turned in the dispatch that writes `vertices`.
    const bool writes_drawn = render || !mesh.welded_vertices;
    block.has_field = writes_drawn && mesh.field ? 1u : 0u;
    uniforms_.upload(block);
    auto bind = [](GLuint index, const GlBuffer& buffer, const GlBuffer& fallback) {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, buffer ? buffer.get() : fallback.get());
    };
    // A section the file does not have is never read (its count is 0 or its branch not taken);
    // a bound buffer stands in so that every binding names one.
    bind(0, a.bind, a.bind);
    bind(1, a.render_bind_normals, a.bind);
    bind(2, a.influences, a.bind);
    bind(3, a.morph_deltas, a.bind);
    bind(4, a.render_morph_deltas, a.bind);
    bind(5, a.render_map, a.bind);
    bind(6, a.skin_matrices, a.bind);
    bind(7, a.morph_weights, a.bind);
    bind(8, out, out);
    bind(9, mesh.file_field, a.bind);
    bind(10, block.has_field ? mesh.field : out, out);
    glUseProgram(vertices_program_.get());
    glDispatchCompute(compute_groups(block.vertex_count, kGroupSize), 1, 1);
}

void PoseStage::apply(GpuMesh& mesh, const anim::Pose& pose) {
    GpuMesh::Animation& a = mesh.animation;
    if (!mesh.animated()) throw Failure(kExitInternal, "", "the pose stage was given a still mesh");
    if (pose.skin.size() != a.joint_count || pose.morph_weights.size() != a.target_count)
        throw Failure(kExitInternal, "", "a pose of " + std::to_string(pose.skin.size()) + " joints and " +
                                             std::to_string(pose.morph_weights.size()) + " targets for a mesh of " +
                                             std::to_string(a.joint_count) + " and " + std::to_string(a.target_count));
    if (!vertices_program_) vertices_program_ = build_program({{GL_COMPUTE_SHADER, "pose_vertices.comp"}});
    if (!pose.skin.empty())
        glNamedBufferSubData(a.skin_matrices.get(), 0, GLsizeiptr(pose.skin.size() * sizeof(glm::mat4)), pose.skin.data());
    if (!pose.morph_weights.empty())
        glNamedBufferSubData(a.morph_weights.get(), 0, GLsizeiptr(pose.morph_weights.size() * sizeof(float)),
                             pose.morph_weights.data());

    // The welded vertices (the topology's): into their own buffer when the file has render
    // vertices, else they are the drawn vertices.
    const GlBuffer& welded = mesh.welded_vertices ? mesh.welded_vertices : mesh.vertices;
    pose_vertices(mesh, /*render=*/false, welded);
    if (mesh.welded_vertices) pose_vertices(mesh, /*render=*/true, mesh.vertices);
    // Read next as vertex attributes (fill, hatch) and as storage (the rest).
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    a.evos_stale = true;
    check_gl("posing the mesh");
    a.posed = true;
    mesh.simplify_applied = -1.0f;  // the drawn normals are the pose's, blended by no amount
}

void PoseStage::build_evos(GpuMesh& mesh) {
    GpuMesh::Animation& a = mesh.animation;
    if (!a.evos_stale) return;
    if (!evos_program_) evos_program_ = build_program({{GL_COMPUTE_SHADER, "pose_evos.comp"}});
    PoseBlock block;
    block.edge_count = mesh.edge_count;
    uniforms_.upload(block);
    // evo_from_edges.glsl's bindings (the fins read the same two there).
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEvoEdgesBinding, a.edges.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEvoVerticesBinding,
                     (mesh.welded_vertices ? mesh.welded_vertices : mesh.vertices).get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, mesh.evos.get());
    glUseProgram(evos_program_.get());
    if (mesh.edge_count > 0) glDispatchCompute(compute_groups(mesh.edge_count, kGroupSize), 1, 1);
    // Read next as vertex attributes (geometry fins) and as storage (pulled fins, paper's expansion).
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    check_gl("building the posed EVOs");
    a.evos_stale = false;
    ++a.evos_serial;
}

void PoseStage::rest(GpuMesh& mesh) {
    GpuMesh::Animation& a = mesh.animation;
    if (!a.posed) return;
    copy_buffer(mesh.file_vertices, mesh.vertices, size_t(mesh.vertex_count) * GpuMesh::kVertexStride);
    copy_buffer(mesh.file_evos, mesh.evos, size_t(mesh.edge_count) * GpuMesh::kEvoStride);
    copy_buffer(mesh.file_field, mesh.field, size_t(mesh.vertex_count) * GpuMesh::kFieldStride);
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    check_gl("putting the rest pose back");
    a.posed = false;
    a.evos_stale = false;  // the file's own again
    ++a.evos_serial;
    mesh.simplify_applied = 0.0f;  // the file's normals again
}

}  // namespace inkfin
