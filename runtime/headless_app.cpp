// `inkview FILE --headless -o OUT.png`: EGL surfaceless context, offscreen framebuffer, PNG.
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "apps.h"
#include "context_egl.h"
#include "inkfin/failure.h"
#include "framebuffer.h"
#include "gl_check.h"
#include "gpu_mesh.h"
#include "msaa_limit.h"
#include "pass_outline.h"
#include "png_writer.h"
#include "settings_table.h"
#include "frame_drawer.h"
#include "render_internals.h"
#include "view_camera.h"
#include "output_path.h"
#include "segment_dump.h"
#include "frame_sequence.h"
#include "clip_choice.h"
#include "frame_series.h"

namespace inkfin {

namespace {

double milliseconds_since(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// --bench: each pass alone, each fin mode, and all together, N frames of each. The cases take
// turns frame by frame, so a burst of other work on the machine slows all of them alike, and
// each frame is timed alone: the median and the fastest are robust where a mean is not.
// glFinish after every frame: llvmpipe does its work there, and frames must not overlap.
void run_bench(Renderer& renderer, const RenderSettings& base, int frames) {
    const Camera camera = view_camera(base, renderer.info(), base.width, base.height);
    const GpuMesh& mesh = RenderInternals::drawer(renderer).mesh();
    struct Case {
        const char* name;
        bool fill, outline, shadow, silhouette;
        FinMode fins;
        std::vector<double> times;
        bool marks = false, hatch = false;  // drawing nothing (and saying so once) without FELD / SEED
    };
    Case cases[] = {
        {"fill", true, false, false, false, base.fins, {}},
        {"outline (paper, with depth pre-pass)", false, true, false, false, FinMode::paper, {}},
        {"outline (pulled, with depth pre-pass)", false, true, false, false, FinMode::pulled, {}},
        {"outline (geometry, with depth pre-pass)", false, true, false, false, FinMode::geometry, {}},
        {"fill+outline (paper)", true, true, false, false, FinMode::paper, {}},
        {"fill+outline (pulled)", true, true, false, false, FinMode::pulled, {}},
        {"fill+outline (geometry)", true, true, false, false, FinMode::geometry, {}},
        {"shadow (with depth pre-pass)", false, false, true, false, base.fins, {}},
        {"smooth-silhouette (with depth pre-pass)", false, false, false, true, base.fins, {}},
        {"fill+shadow", true, false, true, false, base.fins, {}},
        {"fill+outline+shadow (pulled)", true, true, true, false, FinMode::pulled, {}},
        {"fill+smooth-silhouette+shadow", true, false, true, true, base.fins, {}},
        {"fill+marks", true, false, false, false, base.fins, {}, true, false},
        {"fill+hatch", true, false, false, false, base.fins, {}, false, true},
    };
    auto settings_of = [&](const Case& c) {
        RenderSettings settings = base;
        settings.passes.fill = c.fill;
        settings.passes.outline = c.outline;
        settings.passes.shadow = c.shadow;
        settings.passes.smooth_silhouette = c.silhouette;
        settings.passes.marks = c.marks;
        settings.passes.hatch = c.hatch;
        settings.fins = c.fins;
        return settings;
    };
    // Why a case could not be prepared (e.g. out of memory); empty when it was drawn.
    std::vector<std::string> not_drawn(std::size(cases));
    for (Case& c : cases) {  // warm-up: lazy programs, the paper layout, shader JIT
        try {
            renderer.draw(settings_of(c), matrices_of(camera));
            glFinish();
        } catch (const InternalError& error) {
            // One mode beyond this GL (2.7 GB of paper fins on llvmpipe) must not cost the others.
            not_drawn[size_t(&c - cases)] = error.what();
        }
    }
    for (int i = 0; i < frames; ++i) {
        for (Case& c : cases) {
            if (!not_drawn[size_t(&c - cases)].empty()) continue;
            const RenderSettings settings = settings_of(c);
            const auto start = Clock::now();
            renderer.draw(settings, matrices_of(camera));
            glFinish();
            c.times.push_back(milliseconds_since(start));
        }
    }
    std::fprintf(stderr, "bench: %dx%d, %d frames each, %u triangles, %u edges\n", base.width, base.height,
                 frames, mesh.triangle_count, mesh.edge_count);
    double fill_ms = 0.0;
    for (Case& c : cases) {
        if (const std::string& why = not_drawn[size_t(&c - cases)]; !why.empty()) {
            std::fprintf(stderr, "bench: %-40s not drawn: %s\n", c.name, why.c_str());
            continue;
        }
        std::sort(c.times.begin(), c.times.end());
        const double median = c.times[c.times.size() / 2];
        if (c.fill && !c.outline && !c.shadow && !c.silhouette) fill_ms = c.times.front();
        std::fprintf(stderr, "bench: %-40s median %8.2f ms  fastest %8.2f ms  (fastest %.2fx fill)\n", c.name,
                     median, c.times.front(), fill_ms > 0 ? c.times.front() / fill_ms : 0.0);
    }
    const uint32_t edges = mesh.edge_count;
    std::fprintf(stderr, "bench: GPU memory: mesh buffers %zu bytes (EVO section %zu); fin extra: paper %zu, "
                 "pulled %zu, geometry %zu\n",
                 mesh.bytes(), size_t(edges) * GpuMesh::kEvoStride,
                 OutlinePass::extra_bytes(FinMode::paper, edges), OutlinePass::extra_bytes(FinMode::pulled, edges),
                 OutlinePass::extra_bytes(FinMode::geometry, edges));
}

}  // namespace

int run_headless(const Options& options, Clock::time_point start) {
    RenderSettings settings = options.render;
    // The output first: a name that would destroy the input, or could never be written, is
    // refused before the mesh is mapped or a context exists.
    if (options.turntable_frames > 0 || options.clip_frames > 0)
        check_sequence_output(options.output, std::max(options.turntable_frames, options.clip_frames), settings.width,
                              settings.height, {options.input});
    else
        check_image_output(options.output, {options.input});
    if (!options.dump_segments.empty()) {
        if (emesh::is_standard_output(options.dump_segments) && emesh::is_standard_output(options.output))
            throw Failure(kExitUsage, "-", "-o - and --dump-segments - cannot both be standard output");
        check_segment_dump_output(options.dump_segments, {options.input, options.output});
    }
    if (options.print_settings) {  // the command that draws this again, before the drawing
        std::printf("%s\n", print_settings_command(options.input, options.output, options.render).c_str());
        std::fflush(stdout);
    }
    // The file's structure is checked before there is a context: a malformed file never meets GL.
    // Its hashes are checked on other threads meanwhile; a mismatch stops the run before a draw.
    auto step = Clock::now();
    Model model = Model::open(options.input, !options.ignore_hashes);  // hashes checked beside what follows
    const double map_ms = milliseconds_since(step);
    settings.clip = choose_clip(options, model.info(), options.input);

    step = Clock::now();
    EglContext context;
    require_gl_45();
    require_msaa_supported(settings.msaa);
    if (!options.fins_given) settings.fins = default_fin_mode();
    OffscreenFramebuffer framebuffer(settings.width, settings.height, settings.msaa);
    glFinish();
    const double context_ms = milliseconds_since(step);

    // The fill program, then the upload (timed inside: the library makes both at once). The
    // mapping goes with the upload, so nothing done to the file afterwards can fault us.
    Renderer renderer(model);
    renderer.resize(settings.width, settings.height);
    glFinish();
    const UploadTimings& made = RenderInternals::timings(renderer);
    const double programs_ms = made.programs_ms, upload_ms = made.upload_ms, hash_wait_ms = made.hash_wait_ms;

    step = Clock::now();
    renderer.prepare(settings);  // the fin program; for paper fins, the expanded layout
    glFinish();
    const double prepare_ms = milliseconds_since(step);

    if (options.turntable_frames > 0) {
        render_turntable(renderer, framebuffer, settings, options);
        return kExitOk;
    }
    if (options.clip_frames > 0) {
        render_clip_frames(renderer, framebuffer, settings, options);
        return kExitOk;
    }

    step = Clock::now();
    framebuffer.bind();
    renderer.draw(settings, matrices_of(view_camera(settings, renderer.info(), settings.width, settings.height)));
    glFinish();
    check_gl("drawing the frame");
    const double draw_ms = milliseconds_since(step);
    const double first_frame_ms = milliseconds_since(start);

    if (!options.dump_segments.empty())
        write_segment_dump(options.dump_segments,
                           settings.passes.shadow ? RenderInternals::drawer(renderer).shadow_segments() : std::vector<ContourSegment>{},
                           settings.passes.smooth_silhouette ? RenderInternals::drawer(renderer).silhouette_segments()
                                                             : std::vector<ContourSegment>{});

    step = Clock::now();
    framebuffer.resolve();
    Image image = read_pixels(settings.width, settings.height);
    write_png_atomic(options.output, image);
    const double write_ms = milliseconds_since(step);

    if (options.profile) {
        std::fprintf(stderr,
                     "profile: %s, %s\n"
                     "profile: %u vertices (%u drawn), %u triangles, %u edges, %zu bytes in GPU buffers\n"
                     "profile: map+check %.2f ms, EGL context %.2f ms, fill program+stroke texture %.2f ms, "
                     "upload %.2f ms, fin program+layout %.2f ms (%s fins), first draw %.2f ms -> "
                     "first frame %.2f ms after start; readback+png %.2f ms\n",
                     gl_renderer_name(), gl_version_name(), renderer.info().vertices, renderer.info().render_vertices,
                     renderer.info().triangles, renderer.info().edges, RenderInternals::drawer(renderer).mesh().bytes(),
                     map_ms, context_ms, programs_ms, upload_ms, prepare_ms, fin_mode_name(settings.fins), draw_ms,
                     first_frame_ms, write_ms);
    }
    if (options.profile && options.ignore_hashes) std::fprintf(stderr, "profile: hashes not checked (--ignore-hashes)\n");
    if (options.profile && !options.ignore_hashes)
        std::fprintf(stderr, "profile: hashes checked beside the context and the upload, which then waited %.2f ms for them\n",
                     hash_wait_ms);
    if (options.bench_frames > 0) run_bench(renderer, settings, options.bench_frames);
    return kExitOk;
}

}  // namespace inkfin
