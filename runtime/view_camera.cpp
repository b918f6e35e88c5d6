#include "view_camera.h"

namespace inkfin {

Camera view_camera(const RenderSettings& settings, const ModelInfo& model, int width, int height) {
    CameraInput input = orbit_input(model, settings.azimuth_deg, settings.elevation_deg, width, height,
                                    settings.ortho, settings.fit, settings.framing);
    input.pan = settings.pan;
    return make_camera(input);
}

}  // namespace inkfin
