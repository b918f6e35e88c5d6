#include "pass_hatch.h"

#include <cstdio>

#include "notes.h"
#include "shader_program.h"

namespace inkfin {

HatchPass::HatchPass() = default;

void HatchPass::attach(const GpuMesh& mesh) {
    vertex_array_ = surface_vertex_array(mesh);
    if (!mesh.vertices || !mesh.triangles || !mesh.field) return;
    // The fill's attributes, plus the field direction from FELD at attribute 2 (binding 1).
    const GLuint vao = vertex_array_.get();
    glVertexArrayVertexBuffer(vao, 1, mesh.field.get(), 0, GpuMesh::kFieldStride);
    glEnableVertexArrayAttrib(vao, 2);
    glVertexArrayAttribFormat(vao, 2, 3, GL_FLOAT, GL_FALSE, 0);  // FieldSample::direction
    glVertexArrayAttribBinding(vao, 2, 1);
}

void HatchPass::draw(const GpuMesh& mesh, const HatchSettings& settings) {
    if (mesh.triangle_count == 0 || !mesh.vertices) return;
    if (!mesh.field) {
        // Not an error: without a baked field there is no direction for the strokes.
        if (!told_no_field_)
            note("hatch: the file has no FELD section; the hatch pass draws nothing (bake with inkbake --field)");
        told_no_field_ = true;
        return;
    }
    if (!program_) program_ = build_program({{GL_VERTEX_SHADER, "hatch.vert"}, {GL_FRAGMENT_SHADER, "hatch.frag"}});
    HatchBlock block;
    block.two_sided = settings.two_sided ? 1 : 0;
    block.band = settings.band;
    block.frequency = 1.0f / settings.spacing;
    uniforms_.upload(block);

    // The fill's own triangles at the fill's offset less one unit: over the fill where it is
    // the front surface, under anything in front of it. Depth is not written, so the lines
    // drawn next test against the fill as before.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(settings.depth_offset_px, 1.0f);
    glUseProgram(program_.get());
    glBindVertexArray(vertex_array_.get());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.triangle_count * 3), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
}

}  // namespace inkfin
