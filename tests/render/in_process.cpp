#include "in_process.h"

#include "clip_choice.h"

#include <cstdlib>
#include <memory>

#include <gtest/gtest.h>

#include "context_egl.h"
#include "framebuffer.h"
#include "inkfin/render.h"
#include "options.h"
#include "png_writer.h"
#include "render_internals.h"
#include "segment_dump.h"

namespace inkfin_test {

namespace {

using NoSegments = std::vector<inkfin::ContourSegment>;

}  // namespace

Picture read_bound_picture(int width, int height) {
    inkfin::Image image = inkfin::read_pixels(width, height);
    Picture picture;
    picture.width = image.width;
    picture.height = image.height;
    picture.rgba = std::move(image.rgba);
    return picture;
}

// One context for the whole test process, made on first use and current from then on.
void make_test_context_current() {
    static const std::unique_ptr<inkfin::EglContext> context = std::make_unique<inkfin::EglContext>();
}

namespace {

// inkview's parser on a whole headless command line for `mesh` and `look` (-o is never written);
// a refusal fails the test and leaves exit_code set.
inkfin::ParseResult parse_look(const std::string& mesh, const std::vector<std::string>& look) {
    std::vector<std::string> words = {"inkview", mesh, "--headless", "-o", "unused.png"};
    words.insert(words.end(), look.begin(), look.end());
    std::vector<char*> argv;
    for (std::string& word : words) argv.push_back(word.data());
    inkfin::ParseResult parsed = inkfin::parse_options(int(argv.size()), argv.data());
    if (parsed.exit_code) ADD_FAILURE() << "inkview refuses the words of this picture (exit " << *parsed.exit_code << ")";
    return parsed;
}

}  // namespace

Picture draw_in_process(const std::string& mesh, const std::vector<std::string>& look, const std::string& keep_as) {
    const inkfin::ParseResult parsed = parse_look(mesh, look);
    if (parsed.exit_code) return {};
    inkfin::RenderSettings settings = parsed.options.render;
    try {
        make_test_context_current();
        if (!parsed.options.fins_given) settings.fins = inkfin::default_fin_mode();
        inkfin::Model model = inkfin::Model::open(mesh, !parsed.options.ignore_hashes);
        inkfin::Renderer renderer(model);
        settings.clip = inkfin::choose_clip(parsed.options, renderer.info(), mesh);  // as the headless program does
        renderer.resize(settings.width, settings.height);
        inkfin::OffscreenFramebuffer target(settings.width, settings.height, settings.msaa);
        target.bind();
        renderer.draw(settings, inkfin::orbit_camera(renderer.info(), settings.azimuth_deg, settings.elevation_deg,
                                                     settings.width, settings.height, settings.ortho, settings.fit,
                                                     settings.framing));
        // --dump-segments as the program writes it, from the same frame.
        const std::string& dump = parsed.options.dump_segments;
        if (!dump.empty()) {
            const inkfin::FrameDrawer& drawer = inkfin::RenderInternals::drawer(renderer);
            inkfin::write_segment_dump(dump, settings.passes.shadow ? drawer.shadow_segments() : NoSegments{},
                                       settings.passes.smooth_silhouette ? drawer.silhouette_segments() : NoSegments{});
        }
        target.resolve();
        const Picture picture = read_bound_picture(settings.width, settings.height);
        if (const char* folder = std::getenv("INKFIN_TEST_PICTURES"); folder && !keep_as.empty())
            inkfin::write_png_atomic(std::string(folder) + "/" + keep_as, {picture.width, picture.height, picture.rgba});
        return picture;
    } catch (const inkfin::Failure& failure) {
        ADD_FAILURE() << mesh << ": " << failure.what();
        return {};
    }
}

std::vector<FrameStrokes> draw_frames_in_process(const std::string& mesh, const std::vector<std::string>& look,
                                                 const std::vector<float>& azimuths_deg) {
    const inkfin::ParseResult parsed = parse_look(mesh, look);
    if (parsed.exit_code) return {};
    inkfin::RenderSettings settings = parsed.options.render;
    std::vector<FrameStrokes> frames;
    try {
        make_test_context_current();
        if (!parsed.options.fins_given) settings.fins = inkfin::default_fin_mode();
        inkfin::Model model = inkfin::Model::open(mesh, !parsed.options.ignore_hashes);
        inkfin::Renderer renderer(model);
        renderer.resize(settings.width, settings.height);
        inkfin::OffscreenFramebuffer target(settings.width, settings.height, settings.msaa);
        for (float azimuth : azimuths_deg) {
            target.bind();
            renderer.draw(settings, inkfin::orbit_camera(renderer.info(), azimuth, settings.elevation_deg,
                                                         settings.width, settings.height, settings.ortho,
                                                         settings.fit, settings.framing));
            FrameStrokes frame;
            const inkfin::FrameDrawer& drawer = inkfin::RenderInternals::drawer(renderer);
            if (settings.passes.outline) frame.outline = drawer.outline_strokes();
            if (settings.passes.shadow) frame.shadow = drawer.shadow_strokes();
            if (settings.passes.smooth_silhouette) frame.silhouette = drawer.silhouette_strokes();
            frame.chain_gl_calls = drawer.chain_gl_calls();
            target.resolve();
            frame.picture = read_bound_picture(settings.width, settings.height);
            frames.push_back(std::move(frame));
        }
    } catch (const inkfin::Failure& failure) {
        ADD_FAILURE() << mesh << ": " << failure.what();
        return {};
    }
    return frames;
}

}  // namespace inkfin_test
