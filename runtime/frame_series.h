// Headless runs of many frames, to -o's numbered PNGs or a video (frame_sequence.h), with a
// progress bar on a terminal:
//   --turntable N   N frames around the model's vertical axis, the first at --view, the camera
//                   stepping 360/N degrees of azimuth each frame (elevation, framing and the
//                   light, which is fixed to the camera, stay);
//   --frames N      N frames of an animated file's clip from --time, 1 / --fps apart.
#pragma once

#include "framebuffer.h"
#include "inkfin/render.h"
#include "options.h"

namespace inkfin {

// The azimuth of frame `index` of `count` starting from `start_deg`.
float turntable_azimuth(float start_deg, int index, int count);

// Draws and writes the frames; throws Failure (nothing written).
void render_turntable(Renderer& renderer, const OffscreenFramebuffer& framebuffer, const RenderSettings& settings,
                      const Options& options);
// `settings.clip` is the clip drawn (clip_choice.h), `settings.time` the first frame's time.
void render_clip_frames(Renderer& renderer, const OffscreenFramebuffer& framebuffer, const RenderSettings& settings,
                        const Options& options);

}  // namespace inkfin
