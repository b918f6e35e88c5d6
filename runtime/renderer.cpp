#include "renderer.h"

#include <glm/geometric.hpp>

namespace inkfin {

Renderer::Renderer() = default;

void Renderer::set_mesh(GpuMesh mesh) {
    mesh_ = std::move(mesh);
    fill_.attach(mesh_);
    outline_.attach(mesh_);
}

void Renderer::prepare(const RenderSettings& settings) {
    if (settings.passes.outline) outline_.prepare(mesh_, settings.fins);
}

Camera Renderer::camera_for(const RenderSettings& settings, int width, int height, glm::vec2 pan) const {
    CameraInput input;
    input.target = mesh_.center;
    input.radius = mesh_.radius;
    input.azimuth_deg = settings.azimuth_deg;
    input.elevation_deg = settings.elevation_deg;
    input.ortho = settings.ortho;
    input.fit = settings.fit;
    input.width = width;
    input.height = height;
    input.pan = pan;
    return make_camera(input);
}

void Renderer::draw(const RenderSettings& settings, int width, int height, glm::vec2 pan) {
    const Camera camera = camera_for(settings, width, height, pan);
    glViewport(0, 0, width, height);
    glDisable(GL_CULL_FACE);  // open meshes show their inside; fins have either winding
    glDisable(GL_BLEND);
    glClearColor(settings.background.r, settings.background.g, settings.background.b, 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const PassSelection& passes = settings.passes;
    if (passes.fill || passes.outline) {
        FillSettings fill;
        fill.light_camera = glm::normalize(settings.light);
        fill.alpha = settings.alpha;
        // A fin reaches half its width inside the silhouette; one more pixel for rounding.
        fill.depth_offset_px = passes.outline ? 0.5f * settings.line_width_px + 1.0f : 0.0f;
        fill.soft_edges = settings.msaa > 1;
        // Without the fill, lines still need the surface's depth to hide what it hides.
        fill_.draw(mesh_, camera, fill, /*depth_only=*/!passes.fill);
    }
    if (passes.outline) {
        OutlineSettings outline;
        outline.mode = settings.fins;
        outline.line_width_px = settings.line_width_px;
        outline.crease_angle_deg = settings.crease_angle_deg;
        outline.ink = glm::vec3(0.0f);
        outline.viewport_width = width;
        outline.viewport_height = height;
        outline.soft_edges = settings.msaa > 1;
        outline_.draw(mesh_, camera, outline);
    }
}

}  // namespace inkfin
