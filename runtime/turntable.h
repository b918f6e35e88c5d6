// inkview --headless --turntable N: N frames around the model's vertical axis, the first at
// --view, the camera stepping 360/N degrees of azimuth each frame (elevation, framing and the
// light, which is fixed to the camera, stay): numbered PNGs or a video (frame_sequence.h).
#pragma once

#include "framebuffer.h"
#include "inkfin/render.h"
#include "options.h"

namespace inkfin {

// The azimuth of frame `index` of `count` starting from `start_deg`.
float turntable_azimuth(float start_deg, int index, int count);

// Draws and writes the frames; a progress bar on a terminal. Throws Failure (nothing written).
void render_turntable(Renderer& renderer, const OffscreenFramebuffer& framebuffer, const RenderSettings& settings,
                      const Options& options);

}  // namespace inkfin
