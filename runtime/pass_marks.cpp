#include "pass_marks.h"

#include <cstdio>

#include "notes.h"
#include "shader_program.h"

namespace inkfin {

namespace {

// As the strokes' (pass_contour.cpp): the fill's polygon offset does the real work.
constexpr float kMarkDepthBias = 1e-4f;

bool has_marks(const GpuMesh& mesh) {
    return mesh.seed_count > 0 && mesh.field && mesh.vertices && mesh.triangles;
}

}  // namespace

MarksPass::MarksPass() : empty_vertex_array_(create_vertex_array()) {}

void MarksPass::prepare(const GpuMesh& mesh) {
    if (!has_marks(mesh)) {
        // Not an error: a file baked without --field --marks simply has nothing to mark.
        if (!told_no_marks_)
            note(std::string("marks: the file has no ") +
                 (mesh.seed_count == 0 && !mesh.field ? "SEED or FELD" : (mesh.seed_count == 0 ? "SEED" : "FELD")) +
                 " section; the marks pass draws nothing (bake with inkbake --field --marks COUNT)");
        told_no_marks_ = true;
        return;
    }
    if (!program_)
        program_ = build_program({{GL_VERTEX_SHADER, "marks.vert"}, {GL_FRAGMENT_SHADER, "marks.frag"}});
}

void MarksPass::draw(const GpuMesh& mesh, const MarkSettings& settings) {
    prepare(mesh);
    if (!has_marks(mesh)) return;

    MarksBlock block;
    block.size_px = settings.size_px;
    block.depth_bias = kMarkDepthBias;
    block.band = settings.band;
    block.curvature = settings.curvature;
    block.radius = mesh.radius;
    block.area_per_seed = mesh.area_per_seed;
    uniforms_.upload(block);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);  // marks do not hide each other or later passes
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mesh.vertices.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh.triangles.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, mesh.seeds.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, mesh.field.get());
    glUseProgram(program_.get());
    glBindVertexArray(empty_vertex_array_.get());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(mesh.seed_count) * 6);
    glDepthMask(GL_TRUE);
}

}  // namespace inkfin
