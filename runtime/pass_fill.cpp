#include "pass_fill.h"

#include "shader_program.h"

namespace inkfin {

FillPass::FillPass()
    : program_(build_program({{GL_VERTEX_SHADER, "fill.vert"}, {GL_FRAGMENT_SHADER, "fill.frag"}})) {}

void FillPass::attach(const GpuMesh& mesh) { vertex_array_ = surface_vertex_array(mesh); }

void FillPass::draw(const GpuMesh& mesh, const FillSettings& settings, bool depth_only) {
    if (mesh.triangle_count == 0 || !mesh.vertices) return;
    FillBlock block;
    block.two_sided = settings.two_sided ? 1 : 0;
    uniforms_.upload(block);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(settings.depth_offset_px, 2.0f);
    if (depth_only) glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glUseProgram(program_.get());
    glBindVertexArray(vertex_array_.get());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.triangle_count * 3), GL_UNSIGNED_INT, nullptr);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace inkfin
