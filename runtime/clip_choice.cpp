#include "clip_choice.h"

#include <cmath>
#include <cstdlib>

#include "inkfin/failure.h"

namespace inkfin {

namespace {

std::string clip_list(const ModelInfo& model) {
    std::string list;
    for (size_t i = 0; i < model.clips.size(); ++i)
        list += (i ? ", " : "") + std::to_string(i) + " '" + model.clips[i].name + "'";
    return list;
}

}  // namespace

int choose_clip(const Options& options, const ModelInfo& model, const std::string& path) {
    const std::string& text = options.render.clip_text;
    const bool asked = !text.empty() || options.time_given || options.clip_frames > 0;
    if (model.clips.empty()) {
        if (asked)
            throw Failure(kExitUsage, path, "has no animation: --clip, --time and --frames need a file baked from an "
                                            "animated glTF (emesh info lists a file's clips)");
        return -1;
    }
    if (text.empty()) return (asked || !options.headless) ? 0 : -1;
    for (size_t i = 0; i < model.clips.size(); ++i)
        if (model.clips[i].name == text) return int(i);
    // A number: the clip of that index (a name that is a number was matched above).
    char* end = nullptr;
    const long index = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() + text.size() && index >= 0 && index < long(model.clips.size())) return int(index);
    throw Failure(kExitUsage, path, "has no clip '" + text + "' (its clips: " + clip_list(model) + ")");
}

double clip_frame_time(double start, int index, double fps, double duration) {
    const double t = start + double(index) / fps;
    if (!(duration > 0.0)) return t;
    return std::fmod(t, duration);
}

}  // namespace inkfin
