#include "turntable.h"

#include "frame_sequence.h"
#include "gl_check.h"
#include "progress.h"
#include "view_camera.h"

namespace inkfin {

float turntable_azimuth(float start_deg, int index, int count) {
    return start_deg + 360.0f * float(index) / float(count);
}

void render_turntable(Renderer& renderer, const OffscreenFramebuffer& framebuffer, const RenderSettings& settings,
                      const Options& options) {
    const int count = options.turntable_frames;
    FrameSequence sequence(options.output, count, settings.width, settings.height, options.fps);
    Progress progress(true);
    for (int i = 0; i < count; ++i) {
        RenderSettings frame = settings;
        frame.azimuth_deg = turntable_azimuth(settings.azimuth_deg, i, count);
        framebuffer.bind();
        renderer.draw(frame, matrices_of(view_camera(frame, renderer.info(), frame.width, frame.height)));
        check_gl("drawing a turntable frame");
        framebuffer.resolve();
        sequence.add(read_pixels(frame.width, frame.height));
        progress.update("turntable", double(i + 1) / count);
    }
    progress.update("writing", 1.0);
    sequence.commit();
    progress.finish();
}

}  // namespace inkfin
