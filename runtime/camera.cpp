#include "camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace inkfin {

Camera make_camera(const CameraInput& in) {
    const float az = glm::radians(in.azimuth_deg);
    const float el = glm::radians(in.elevation_deg);
    const glm::vec3 toward_viewer(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
    // The derivative of toward_viewer by elevation: well defined even looking straight down.
    const glm::vec3 up(-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el));
    const glm::vec3 right = glm::cross(up, toward_viewer);

    const float r = in.radius;
    const float aspect = float(in.width) / float(in.height);
    const glm::vec3 target = in.target + (in.pan.x * right + in.pan.y * up) * r;

    // Framing::box: the bounding box's eight corners, relative to its center, in the camera's
    // axes (right, up, toward the viewer). A box of no size falls back to the sphere.
    glm::vec3 corners[8];
    const bool box = in.framing == Framing::box && glm::length(in.box_half) > 0.0f;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1 ? 1.0f : -1.0f) * in.box_half.x, (i & 2 ? 1.0f : -1.0f) * in.box_half.y,
                          (i & 4 ? 1.0f : -1.0f) * in.box_half.z);
        corners[i] = glm::vec3(glm::dot(c, right), glm::dot(c, up), glm::dot(c, toward_viewer));
    }

    glm::mat4 projection;
    float distance;
    if (in.ortho) {
        // Sphere: half the shorter side covers radius / fit world units. Box: the box's extent
        // on screen is fit of the picture on the side that binds.
        float half_h;
        if (box) {
            float extent_x = 0.0f, extent_y = 0.0f;
            for (const glm::vec3& c : corners) {
                extent_x = std::max(extent_x, std::abs(c.x));
                extent_y = std::max(extent_y, std::abs(c.y));
            }
            half_h = std::max(extent_y, extent_x / aspect) / in.fit;
        } else {
            const float half_short = r / in.fit;
            half_h = in.width >= in.height ? half_short : half_short / aspect;
        }
        const float half_w = half_h * aspect;
        distance = 3.0f * r;
        projection = glm::ortho(-half_w, half_w, -half_h, half_h, distance - 1.5f * r,
                                       distance + 1.5f * r);
    } else {
        const float half_fov_short = glm::radians(kPerspectiveShorterSideFovDeg) * 0.5f;
        const float tan_half_fovy =
            in.width >= in.height ? std::tan(half_fov_short) : std::tan(half_fov_short) / aspect;
        // Along the shorter side the frustum's half angle is half_fov_short: a sphere of radius
        // r / fit at this distance touches it. A box: the nearest distance at which every
        // corner's |x| / (distance - z) is within fit of the frustum's tangent (and |y| too).
        distance = (r / in.fit) / std::sin(half_fov_short);
        if (box) {
            const float tan_x = in.fit * tan_half_fovy * aspect, tan_y = in.fit * tan_half_fovy;
            distance = 0.0f;
            for (const glm::vec3& c : corners)
                distance = std::max({distance, c.z + std::abs(c.x) / tan_x, c.z + std::abs(c.y) / tan_y});
        }
        const float near_plane = std::max(distance - 1.01f * r, 0.01f * r);
        projection = glm::perspective(2.0f * std::atan(tan_half_fovy), aspect, near_plane,
                                             distance + 1.01f * r);
    }
    return camera_from_matrices(glm::lookAt(target + distance * toward_viewer, target, up), projection);
}

CameraInput orbit_input(const ModelInfo& model, float azimuth_deg, float elevation_deg, int width, int height,
                        bool ortho, float fit, Framing framing) {
    CameraInput input;
    input.target = model.center;
    input.radius = model.radius;
    input.azimuth_deg = azimuth_deg;
    input.elevation_deg = elevation_deg;
    input.ortho = ortho;
    input.fit = fit;
    input.width = width;
    input.height = height;
    input.framing = framing;
    input.box_half = model.half_extent;
    return input;
}

CameraMatrices orbit_camera(const ModelInfo& model, float azimuth_deg, float elevation_deg, int width, int height,
                            bool ortho, float fit, Framing framing) {
    const Camera camera =
        make_camera(orbit_input(model, azimuth_deg, elevation_deg, width, height, ortho, fit, framing));
    return {camera.view, camera.projection};
}

Camera camera_from_matrices(const glm::mat4& view, const glm::mat4& projection) {
    Camera camera;
    camera.view = view;
    camera.projection = projection;
    camera.view_projection = projection * view;
    camera.world_to_camera_rotation = glm::mat3(view);
    const glm::mat4 camera_to_world = glm::inverse(view);
    camera.eye = glm::vec3(camera_to_world[3]);
    camera.toward_viewer = glm::normalize(glm::vec3(camera_to_world[2]));  // the camera's +Z
    // A perspective projection has w = -z_camera (row 3 is (0, 0, -1, 0)); an orthographic one
    // has w = 1 (row 3 is (0, 0, 0, 1)).
    camera.ortho = projection[2][3] == 0.0f && projection[3][3] != 0.0f;
    return camera;
}

}  // namespace inkfin
