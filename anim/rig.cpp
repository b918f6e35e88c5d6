// rig.cpp: a file's animation copied out of its View, and clips found by name or number.
#include <cstdlib>
#include <string>

#include "json_text.h"
#include "pose.h"

namespace inkfin::anim {
namespace {

template <class T>
std::vector<T> copy(emesh::Span<T> span) {
    return std::vector<T>(span.begin(), span.end());
}

// META's "clips" (SPEC.md: one string per clip, in CLIP order). The validator holds a file to
// that; a file that breaks it (or has no META) still gets one name per clip, the bake's own
// fallback "clip N", so a clip can always be named in a message.
std::vector<std::string> names_of_clips(const emesh::View& view, size_t clip_count) {
    std::vector<std::string> names;
    emesh::JsonValue meta;
    std::string error;
    if (!view.metadata.empty() && emesh::parse_json(view.metadata.data, view.metadata.size, meta, error)) {
        const emesh::JsonValue* clips = meta.find("clips");
        if (clips && clips->type == emesh::JsonValue::Type::array) {
            for (const emesh::JsonValue& item : clips->items) {
                if (names.size() == clip_count) break;
                names.push_back(item.type == emesh::JsonValue::Type::string ? item.string
                                                                             : "clip " + std::to_string(names.size()));
            }
        }
    }
    while (names.size() < clip_count) names.push_back("clip " + std::to_string(names.size()));
    return names;
}

}  // namespace

Rig Rig::from(const emesh::View& view) {
    Rig rig;
    rig.nodes = copy(view.nodes);
    rig.joints = copy(view.joints);
    rig.morph_targets = copy(view.morph_targets);
    rig.clips = copy(view.clips);
    rig.clip_names = names_of_clips(view, rig.clips.size());
    rig.channels = copy(view.channels);
    rig.samplers = copy(view.samplers);
    rig.keys = copy(view.keys);
    return rig;
}

int Rig::find_clip(const std::string& name_or_index) const {
    // A name first: a clip named "2" is that clip, whatever its place.
    for (size_t i = 0; i < clip_names.size() && i < clips.size(); ++i) {
        if (clip_names[i] == name_or_index) return int(i);
    }
    // Then a plain decimal index: digits only, so " 1", "+1" and "1.0" are names, not numbers.
    if (name_or_index.empty() || name_or_index.size() > 9) return -1;
    for (char ch : name_or_index) {
        if (ch < '0' || ch > '9') return -1;
    }
    const long index = std::strtol(name_or_index.c_str(), nullptr, 10);
    return index < long(clips.size()) ? int(index) : -1;
}

}  // namespace inkfin::anim
