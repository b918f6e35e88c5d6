// docs/conventions.md's view as matrices. World is right-handed, +Y up. The camera looks at
// the bounding-box center; at azimuth 0, elevation 0 it sits on +Z looking toward -Z; azimuth
// turns it about +Y toward +X, elevation raises it toward +Y. The model's radius spans `fit` of
// half the shorter image side: exactly under ortho; under perspective the sphere of radius
// radius/fit touches the frustum's shorter sides.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "inkfin/render.h"

namespace inkfin {

struct CameraInput {
    glm::vec3 target{0.0f};  // the bounding-box center
    float radius = 1.0f;
    float azimuth_deg = 0.0f;
    float elevation_deg = 0.0f;
    bool ortho = false;
    float fit = 0.9f;
    int width = 1;
    int height = 1;
    glm::vec2 pan{0.0f};     // window panning, in model radii along the camera's right and up
    // Framing::box: fit the bounding box (target +- box_half) instead of the sphere of `radius`.
    Framing framing = Framing::sphere;
    glm::vec3 box_half{0.0f};
};

struct Camera {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 view_projection{1.0f};
    glm::mat3 world_to_camera_rotation{1.0f};  // for normals (the model matrix is the identity)
    glm::vec3 eye{0.0f};                       // world position (perspective fins)
    glm::vec3 toward_viewer{0.0f, 0.0f, 1.0f}; // world direction (orthographic fins)
    bool ortho = false;
};

constexpr float kPerspectiveShorterSideFovDeg = 30.0f;

Camera make_camera(const CameraInput& input);

// The orbit around a model that inkfin::orbit_camera() and inkview's view share (no panning).
CameraInput orbit_input(const ModelInfo& model, float azimuth_deg, float elevation_deg, int width, int height,
                        bool ortho, float fit, Framing framing);

// The camera the passes need from a view and a projection matrix alone (what a program embedding
// the renderer gives): the eye and the direction toward the viewer come out of the inverse view,
// orthographic is a projection whose last row is (0, 0, 0, 1). make_camera() ends here too, so
// inkview and an embedding program draw the same pixels from the same matrices.
Camera camera_from_matrices(const glm::mat4& view, const glm::mat4& projection);

}  // namespace inkfin
