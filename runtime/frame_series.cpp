#include "frame_series.h"

#include <functional>

#include "chain_dump.h"
#include "clip_choice.h"
#include "frame_names.h"
#include "frame_sequence.h"
#include "gl_check.h"
#include "progress.h"
#include "view_camera.h"

namespace inkfin {

namespace {

// `count` frames, frame i drawn with frame_settings(i), into -o's sequence.
void render_series(Renderer& renderer, const OffscreenFramebuffer& framebuffer, const RenderSettings& settings,
                   const Options& options, int count, const char* label,
                   const std::function<RenderSettings(int)>& frame_settings) {
    FrameSequence sequence(options.output, count, settings.width, settings.height, options.fps);
    Progress progress(true);
    std::vector<std::string> dumps;  // --dump-strokes: written after the pictures, all or none
    for (int i = 0; i < count; ++i) {
        const RenderSettings frame = frame_settings(i);
        framebuffer.bind();
        renderer.draw(frame, matrices_of(view_camera(frame, renderer.info(), frame.width, frame.height)));
        check_gl(label);
        if (!options.dump_strokes.empty()) dumps.push_back(stroke_dump_text(drawn_strokes(renderer, frame)));
        framebuffer.resolve();
        sequence.add(read_pixels(frame.width, frame.height));
        progress.update(label, double(i + 1) / count);
    }
    progress.update("writing", 1.0);
    sequence.commit();
    for (size_t i = 0; i < dumps.size(); ++i) write_stroke_dump(numbered_name(options.dump_strokes, int(i)), dumps[i]);
    progress.finish();
}

}  // namespace

float turntable_azimuth(float start_deg, int index, int count) {
    return start_deg + 360.0f * float(index) / float(count);
}

void render_turntable(Renderer& renderer, const OffscreenFramebuffer& framebuffer, const RenderSettings& settings,
                      const Options& options) {
    const int count = options.turntable_frames;
    render_series(renderer, framebuffer, settings, options, count, "turntable", [&](int i) {
        RenderSettings frame = settings;
        frame.azimuth_deg = turntable_azimuth(settings.azimuth_deg, i, count);
        return frame;
    });
}

void render_clip_frames(Renderer& renderer, const OffscreenFramebuffer& framebuffer, const RenderSettings& settings,
                        const Options& options) {
    const double duration = renderer.info().clips.at(size_t(settings.clip)).duration;
    render_series(renderer, framebuffer, settings, options, options.clip_frames, "clip", [&](int i) {
        RenderSettings frame = settings;
        frame.time = clip_frame_time(settings.time, i, options.fps, duration);
        return frame;
    });
}

}  // namespace inkfin
