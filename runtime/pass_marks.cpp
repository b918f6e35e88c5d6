#include "pass_marks.h"

#include <cstdio>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "notes.h"
#include "shader_program.h"

namespace inkfin {

namespace {

// Uniform locations of marks.vert / marks.frag.
constexpr GLint kViewProjection = 0;
constexpr GLint kViewport = 4;
constexpr GLint kSize = 5;
constexpr GLint kDepthBias = 6;
constexpr GLint kLight = 7;
constexpr GLint kAlpha = 8;
constexpr GLint kBand = 9;
constexpr GLint kCurvature = 10;
constexpr GLint kRadius = 11;
constexpr GLint kEye = 12;
constexpr GLint kTowardViewer = 13;
constexpr GLint kOrtho = 14;
constexpr GLint kAreaPerSeed = 15;
constexpr GLint kCameraRight = 16;
constexpr GLint kInk = 17;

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

void MarksPass::draw(const GpuMesh& mesh, const Camera& camera, const MarkSettings& settings) {
    prepare(mesh);
    if (!has_marks(mesh)) return;

    const GLuint program = program_.get();
    const glm::vec3 right_world = glm::transpose(camera.world_to_camera_rotation)[0];
    glProgramUniformMatrix4fv(program, kViewProjection, 1, GL_FALSE, glm::value_ptr(camera.view_projection));
    glProgramUniform2f(program, kViewport, float(settings.viewport_width), float(settings.viewport_height));
    glProgramUniform1f(program, kSize, settings.size_px);
    glProgramUniform1f(program, kDepthBias, kMarkDepthBias);
    glProgramUniform3fv(program, kLight, 1, glm::value_ptr(settings.light_world));
    glProgramUniform1f(program, kAlpha, settings.alpha);
    glProgramUniform1f(program, kBand, settings.band);
    glProgramUniform1f(program, kCurvature, settings.curvature);
    glProgramUniform1f(program, kRadius, mesh.radius);
    glProgramUniform3fv(program, kEye, 1, glm::value_ptr(camera.eye));
    glProgramUniform3fv(program, kTowardViewer, 1, glm::value_ptr(camera.toward_viewer));
    glProgramUniform1i(program, kOrtho, camera.ortho ? 1 : 0);
    glProgramUniform1f(program, kAreaPerSeed, mesh.area_per_seed);
    glProgramUniform3fv(program, kCameraRight, 1, glm::value_ptr(right_world));
    glProgramUniform3fv(program, kInk, 1, glm::value_ptr(settings.ink));

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);  // marks do not hide each other or later passes
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mesh.vertices.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh.triangles.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, mesh.seeds.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, mesh.field.get());
    glUseProgram(program);
    glBindVertexArray(empty_vertex_array_.get());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(mesh.seed_count) * 6);
    glDepthMask(GL_TRUE);
}

}  // namespace inkfin
