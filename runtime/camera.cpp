#include "camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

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

    Camera camera;
    camera.ortho = in.ortho;
    camera.toward_viewer = toward_viewer;
    float distance;
    if (in.ortho) {
        // Half the shorter side covers radius / fit world units.
        const float half_short = r / in.fit;
        const float half_h = in.width >= in.height ? half_short : half_short / aspect;
        const float half_w = half_h * aspect;
        distance = 3.0f * r;
        camera.projection = glm::ortho(-half_w, half_w, -half_h, half_h, distance - 1.5f * r,
                                       distance + 1.5f * r);
    } else {
        const float half_fov_short = glm::radians(kPerspectiveShorterSideFovDeg) * 0.5f;
        const float tan_half_fovy =
            in.width >= in.height ? std::tan(half_fov_short) : std::tan(half_fov_short) / aspect;
        // Along the shorter side the frustum's half angle is half_fov_short: a sphere of radius
        // r / fit at this distance touches it.
        distance = (r / in.fit) / std::sin(half_fov_short);
        const float near_plane = std::max(distance - 1.01f * r, 0.01f * r);
        camera.projection = glm::perspective(2.0f * std::atan(tan_half_fovy), aspect, near_plane,
                                             distance + 1.01f * r);
    }
    camera.eye = target + distance * toward_viewer;
    camera.view = glm::lookAt(camera.eye, target, up);
    camera.view_projection = camera.projection * camera.view;
    camera.world_to_camera_rotation = glm::mat3(camera.view);
    return camera;
}

}  // namespace inkfin
