// emesh_export_pose.cpp — what `emesh export --time T [--clip NAME|INDEX]` writes: the welded
// vertices posed at T of the clip by the CPU evaluator (anim/pose.h), in the baked vertices'
// space; and the refusals, each one line naming the file, before anything is written.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "emesh_commands.h"
#include "pose.h"

namespace emesh_tool {
namespace {

// "0 \"Walk\", 1 \"Run\"": what a user may pass to --clip.
std::string clip_list(const inkfin::anim::Rig& rig) {
    std::string list;
    for (size_t i = 0; i < rig.clip_names.size(); ++i) {
        if (i > 0) list += ", ";
        list += std::to_string(i) + " \"" + rig.clip_names[i] + "\"";
    }
    return list;
}

}  // namespace

int check_export_time(const std::string& path, const std::string& text, double& seconds) {
    // The whole text as a finite number: a NaN or infinite time has no pose, and a value past
    // double's range (1e999) is infinite.
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    seconds = text.empty() || std::isspace(static_cast<unsigned char>(text[0])) ? NAN : std::strtod(begin, &end);
    if (end != begin + text.size() || errno == ERANGE || !std::isfinite(seconds))
        return fail(inkfin::kExitUsage, path, "--time: expected a finite number of seconds, got '" + text + "'");
    return inkfin::kExitOk;
}

int posed_vertices(const std::string& path, const emesh::View& view, const ExportPose& request,
                   std::vector<emesh::Vertex>& vertices) {
    const inkfin::anim::Rig rig = inkfin::anim::Rig::from(view);
    if (rig.clips.empty()) {
        return fail(inkfin::kExitUsage, path,
                    view.animated() ? "has no animation clips (--time poses one)"
                                    : "has no animation (--time poses an animated file's clip)");
    }
    const int clip = request.clip.empty() ? 0 : rig.find_clip(request.clip);
    if (clip < 0)
        return fail(inkfin::kExitUsage, path, "has no clip '" + request.clip + "' (its clips: " + clip_list(rig) + ")");
    try {
        vertices = inkfin::anim::pose_mesh(view, inkfin::anim::evaluate(rig, clip, request.seconds)).vertices;
    } catch (const std::invalid_argument& e) {  // sections that disagree: the reader lets none through
        return fail(inkfin::kExitInvalidFile, path, e.what());
    }
    return inkfin::kExitOk;
}

}  // namespace emesh_tool
