// `inkview FILE --headless -o OUT.png`: EGL surfaceless context, offscreen framebuffer, PNG.
#include <algorithm>
#include <cmath>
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
#include "chain_dump.h"
#include "frame_sequence.h"
#include "anim/pose.h"
#include "clip_choice.h"
#include "frame_series.h"

namespace inkfin {

namespace {

double milliseconds_since(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// --bench on an animated file, after the still cases: the pose stage alone (the clip evaluated on
// the CPU, the vertices, field and EVOs posed on the GPU) and whole posed frames, each frame a new
// time of clip 0, so nothing is reused. Its own rounds: a still frame after a posed one would pay
// for putting the rest pose back.
void run_pose_bench(Renderer& renderer, RenderSettings still, const Camera& camera, int frames, double fill_ms) {
    FrameDrawer& drawer = RenderInternals::drawer(renderer);
    const ModelInfo info = renderer.info();
    const double duration = info.clips[0].duration > 0.0 ? info.clips[0].duration : 1.0;
    const anim::Rig& rig = RenderInternals::rig(renderer);
    RenderSettings posed = still;
    posed.clip = 0;
    RenderSettings everything = posed;
    everything.passes.shadow = everything.passes.smooth_silhouette = true;
    std::vector<double> pose_ms, frame_ms, all_ms;
    for (int i = -1; i < frames; ++i) {  // -1: the warm-up (programs compiled)
        const double t = std::fmod(0.37 * duration + i * (1.0 / 30.0), duration);
        auto start = Clock::now();
        drawer.pose(anim::evaluate(rig, 0, t));
        glFinish();
        if (i >= 0) pose_ms.push_back(milliseconds_since(start));
        posed.time = t + 0.5 / 30.0;
        start = Clock::now();
        renderer.draw(posed, matrices_of(camera));
        glFinish();
        if (i >= 0) frame_ms.push_back(milliseconds_since(start));
        everything.time = t + 0.75 / 30.0;
        start = Clock::now();
        renderer.draw(everything, matrices_of(camera));
        glFinish();
        if (i >= 0) all_ms.push_back(milliseconds_since(start));
    }
    auto report = [&](const char* name, std::vector<double>& times) {
        std::sort(times.begin(), times.end());
        std::fprintf(stderr, "bench: %-40s median %8.2f ms  fastest %8.2f ms  (fastest %.2fx fill)\n", name,
                     times[times.size() / 2], times.front(), fill_ms > 0 ? times.front() / fill_ms : 0.0);
    };
    report("pose stage (clip 0, a new time each frame)", pose_ms);
    report("posed fill+outline (pulled)", frame_ms);
    report("posed fill+outline+shadow+silhouette", all_ms);
    renderer.draw(still, matrices_of(camera));  // the rest pose again
}

// --bench: each pass alone, each fin mode, and all together, N frames of each. The cases take
// turns frame by frame, so a burst of other work on the machine slows all of them alike, and
// each frame is timed alone: the median and the fastest are robust where a mean is not.
// glFinish after every frame: llvmpipe does its work there, and frames must not overlap.
// Every line pass with the camera turning a degree a frame, as a turntable draws: the chained
// strokes (matching each frame against the last) against the paper's segments, each run as
// consecutive frames (the chained strokes' memory is of the frame before).
void run_turning_bench(Renderer& renderer, const RenderSettings& base, int frames, double fill_ms) {
    for (bool chained : {false, true}) {
        RenderSettings settings = base;
        settings.passes.fill = settings.passes.outline = settings.passes.shadow = settings.passes.smooth_silhouette = true;
        settings.passes.marks = settings.passes.hatch = false;
        settings.chained_strokes = chained;
        std::vector<double> times;
        for (int i = -1; i < frames; ++i) {  // frame -1: the warm-up
            settings.azimuth_deg = base.azimuth_deg + float(i + 1);
            const Camera camera = view_camera(settings, renderer.info(), settings.width, settings.height);
            const auto start = Clock::now();
            renderer.draw(settings, matrices_of(camera));
            glFinish();
            if (i >= 0) times.push_back(milliseconds_since(start));
        }
        std::sort(times.begin(), times.end());
        std::fprintf(stderr, "bench: %-40s median %8.2f ms  fastest %8.2f ms  (fastest %.2fx fill)\n",
                     chained ? "turning, every line pass (chained)" : "turning, every line pass (segments)",
                     times[times.size() / 2], times.front(), fill_ms > 0 ? times.front() / fill_ms : 0.0);
    }
}

void run_bench(Renderer& renderer, const RenderSettings& base, int frames) {
    const Camera camera = view_camera(base, renderer.info(), base.width, base.height);
    const GpuMesh& mesh = RenderInternals::drawer(renderer).mesh();
    struct Case {
        const char* name;
        bool fill, outline, shadow, silhouette;
        FinMode fins;
        std::vector<double> times;
        bool marks = false, hatch = false;  // drawing nothing (and saying so once) without FELD / SEED
        bool chained = false;  // the strokes chained (the default look); the paper's segments otherwise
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
        {"fill+outline (chained)", true, true, false, false, base.fins, {}, false, false, true},
        {"fill+shadow (chained)", true, false, true, false, base.fins, {}, false, false, true},
        {"fill+smooth-silhouette+shadow (chained)", true, false, true, true, base.fins, {}, false, false, true},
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
        settings.chained_strokes = c.chained;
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
    run_turning_bench(renderer, base, frames, fill_ms);
    if (!renderer.info().clips.empty()) run_pose_bench(renderer, settings_of(cases[5]), camera, frames, fill_ms);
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
    if (!options.dump_strokes.empty()) {
        if (emesh::is_standard_output(options.dump_strokes) && emesh::is_standard_output(options.output))
            throw Failure(kExitUsage, "-", "-o - and --dump-strokes - cannot both be standard output");
        check_stroke_dump_output(options.dump_strokes, {options.input, options.output, options.dump_segments},
                                 std::max(options.turntable_frames, options.clip_frames));
    }
    if (options.print_settings) {  // the command that draws this again, before the drawing
        std::printf("%s\n", print_settings_command(options.input, options.output, options.render, options.ignore_hashes).c_str());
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
    if (!options.dump_strokes.empty())
        write_stroke_dump(options.dump_strokes, stroke_dump_text(drawn_strokes(renderer, settings)));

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
