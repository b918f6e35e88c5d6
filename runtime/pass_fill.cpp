#include "pass_fill.h"

#include <glm/gtc/type_ptr.hpp>

#include "shader_program.h"

namespace inkfin {

namespace {
// Uniform locations of fill.vert / fill.frag.
constexpr GLint kViewProjection = 0;
constexpr GLint kLightWorld = 8;
constexpr GLint kAlpha = 9;
constexpr GLint kSoftEdges = 10;
constexpr GLint kTwoSided = 11;
constexpr GLint kRaggedAmount = 20;     // surface_functions.glsl
constexpr GLint kRaggedFrequency = 21;
}  // namespace

FillPass::FillPass()
    : program_(build_program({{GL_VERTEX_SHADER, "fill.vert"}, {GL_FRAGMENT_SHADER, "fill.frag"}})) {}

void FillPass::attach(const GpuMesh& mesh) { vertex_array_ = surface_vertex_array(mesh); }

void FillPass::draw(const GpuMesh& mesh, const Camera& camera, const FillSettings& settings,
                    bool depth_only) const {
    if (mesh.triangle_count == 0 || !mesh.vertices) return;
    const GLuint program = program_.get();
    glProgramUniformMatrix4fv(program, kViewProjection, 1, GL_FALSE, glm::value_ptr(camera.view_projection));
    glProgramUniform3fv(program, kLightWorld, 1, glm::value_ptr(settings.light_world));
    glProgramUniform1f(program, kAlpha, settings.alpha);
    glProgramUniform1f(program, kRaggedAmount, settings.ragged_amount);
    glProgramUniform1f(program, kRaggedFrequency, settings.ragged_frequency);
    glProgramUniform1i(program, kSoftEdges, settings.soft_edges ? 1 : 0);
    glProgramUniform1i(program, kTwoSided, settings.two_sided ? 1 : 0);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(settings.depth_offset_px, 2.0f);
    if (depth_only) glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glUseProgram(program);
    glBindVertexArray(vertex_array_.get());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.triangle_count * 3), GL_UNSIGNED_INT, nullptr);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace inkfin
