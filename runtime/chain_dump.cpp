#include "chain_dump.h"

#include <cstdio>

#include "frame_names.h"
#include "inkfin/failure.h"
#include "output_path.h"
#include "render_internals.h"

namespace inkfin {

void check_stroke_dump_output(const std::string& path, const std::vector<std::string>& inputs, int frames) {
    if (frames > 0) {
        if (emesh::is_standard_output(path))
            throw Failure(kExitUsage, path, "--dump-strokes of many frames needs a numbered name, not standard output");
        if (const std::string problem = frame_number_problem(path); !problem.empty())
            throw Failure(kExitUsage, path, "--dump-strokes of many frames: " + problem);
        for (int i = 0; i < frames; ++i) check_stroke_dump_output(numbered_name(path, i), inputs, 0);
        return;
    }
    const emesh::OutputRefusal refusal = emesh::check_output(path, inputs, {".jsonl"});
    if (refusal) throw Failure(ExitCode(refusal.exit_code()), path, refusal.message);
}

std::vector<PassStrokes> drawn_strokes(Renderer& renderer, const InkSettings& settings) {
    const FrameDrawer& drawer = RenderInternals::drawer(renderer);
    std::vector<PassStrokes> passes;
    if (settings.passes.outline) passes.emplace_back("outline", drawer.outline_strokes());
    if (settings.passes.shadow) passes.emplace_back("shadow", drawer.shadow_strokes());
    if (settings.passes.smooth_silhouette) passes.emplace_back("silhouette", drawer.silhouette_strokes());
    return passes;
}

std::string stroke_dump_text(const std::vector<PassStrokes>& passes) {
    std::string text;
    char number[96];
    for (const auto& [pass, strokes] : passes) {
        for (const DrawnStroke& stroke : strokes) {
            text += "{\"pass\": \"";
            text += pass;
            text += stroke.closed ? "\", \"closed\": true, \"points\": [" : "\", \"closed\": false, \"points\": [";
            for (size_t i = 0; i < stroke.points.size(); ++i) {
                const DrawnStroke::Point& p = stroke.points[i];
                const int n = std::snprintf(number, sizeof number, "%s[%.4f, %.4f, %.4f, %d]", i ? ", " : "",
                                            double(p.x), double(p.y), double(p.s), p.seen ? 1 : 0);
                text.append(number, size_t(n));
            }
            text += "]}\n";
        }
    }
    return text;
}

void write_stroke_dump(const std::string& path, const std::string& text) {
    const emesh::Error error = emesh::write_output(
        path, [&](int fd) { return emesh::write_stream(fd, text.data(), text.size()); });
    if (error) throw Failure(kExitIo, path, "cannot write the stroke dump: " + error.message);
}

}  // namespace inkfin
