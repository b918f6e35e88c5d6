// inkview's camera: the library's orbit camera (inkfin/render.h) for the settings' view and
// framing, with the window's panning added.
#pragma once

#include <glm/vec2.hpp>

#include "camera.h"
#include "options.h"

namespace inkfin {

Camera view_camera(const RenderSettings& settings, const ModelInfo& model, int width, int height);

inline CameraMatrices matrices_of(const Camera& camera) { return {camera.view, camera.projection}; }

}  // namespace inkfin
