#include "coverage_mask.h"

#include "shader_program.h"

namespace inkfin {

void CoverageMask::attach(const GpuMesh& mesh) { vertex_array_ = surface_vertex_array(mesh); }

void CoverageMask::resize(int width, int height) {
    if (width == width_ && height == height_ && texture_) return;
    GLuint texture = 0, framebuffer = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    texture_ = GlTexture(texture);
    glTextureStorage2D(texture, 1, GL_R8, width, height);
    glCreateFramebuffers(1, &framebuffer);
    framebuffer_ = GlFramebuffer(framebuffer);
    glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
    width_ = width, height_ = height;
}

void CoverageMask::draw(const GpuMesh& mesh, int width, int height) {
    if (!program_)
        program_ = build_program({{GL_VERTEX_SHADER, "coverage.vert"}, {GL_FRAGMENT_SHADER, "coverage.frag"}});
    const int mask_width = (width + 1) / 2, mask_height = (height + 1) / 2;
    resize(mask_width, mask_height);
    GLint previous_framebuffer = 0, previous_viewport[4] = {0, 0, 1, 1};
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_framebuffer);
    glGetIntegerv(GL_VIEWPORT, previous_viewport);
    const GLboolean depth_test = glIsEnabled(GL_DEPTH_TEST);

    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_.get());
    glViewport(0, 0, mask_width, mask_height);
    const GLfloat nothing = 0.0f;
    glClearNamedFramebufferfv(framebuffer_.get(), GL_COLOR, 0, &nothing);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program_.get());
    glBindVertexArray(vertex_array_.get());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.triangle_count) * 3, GL_UNSIGNED_INT, nullptr);

    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous_framebuffer));
    glViewport(previous_viewport[0], previous_viewport[1], previous_viewport[2], previous_viewport[3]);
    if (depth_test) glEnable(GL_DEPTH_TEST);
    // The fins read it as a texture next.
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

}  // namespace inkfin
