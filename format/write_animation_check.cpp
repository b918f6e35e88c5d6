// write_animation_check.cpp — whether the 1.4 animation sections of a WriteInput can be written:
// the rules open() would refuse the file for, checked before a byte is written (which come
// together, their strides and counts), so that the writer never makes a file its own reader
// rejects. Indices and values are the caller's (validate() checks a written file).
#include <string>

#include "write_layout.h"

namespace emesh {
namespace {

struct Given {
    bool present = false;
    uint64_t count = 0;
    uint32_t stride = 0;
};

std::string num(uint64_t v) { return std::to_string(v); }

}  // namespace

Error check_animation_input(const WriteInput& input) {
    constexpr uint32_t kTags[] = {kTagNodes, kTagJoints, kTagSkin, kTagBind, kTagRenderBind, kTagMorphTargets,
                                  kTagMorphDeltas, kTagRenderMorphDeltas, kTagClips, kTagChannels, kTagSamplers, kTagKeys};
    constexpr uint32_t kStrides[] = {sizeof(Node), sizeof(Joint), 0, sizeof(Vertex), sizeof(Vec3), sizeof(MorphTarget),
                                     sizeof(Vertex), sizeof(Vec3), sizeof(Clip), sizeof(Channel), sizeof(Sampler), sizeof(float)};
    Given given[12];
    uint64_t vertices = 0;
    for (const SectionSource& s : input.sections) {
        if (s.tag == kTagVertices) vertices = s.count;
        for (size_t i = 0; i < 12; ++i) {
            if (s.tag != kTags[i]) continue;
            if (given[i].present) return {ErrorCode::duplicate_section, "section " + tag_name(s.tag) + " is given twice"};
            const bool stride_ok = kStrides[i] ? s.stride == kStrides[i]
                                               : s.stride && s.stride % sizeof(Influence) == 0 &&
                                                     s.stride <= sizeof(Influence) * kMaxInfluences;
            if (!stride_ok)
                return {ErrorCode::bad_stride, "section " + tag_name(s.tag) + " has stride " + num(s.stride) +
                                                   (kStrides[i] ? ", " + num(kStrides[i]) + " required" : ", 8 to 64 in steps of 8 required")};
            given[i] = {true, s.count, s.stride};
        }
    }
    const Given &nodes = given[0], &joints = given[1], &skin = given[2], &bind = given[3], &rbnd = given[4],
                &targets = given[5], &deltas = given[6], &rmph = given[7], &clips = given[8], &channels = given[9],
                &samplers = given[10], &keys = given[11];
    const bool core = skin.present && bind.present && nodes.present && joints.present;
    const bool any_core = skin.present || bind.present || nodes.present || joints.present;
    const bool render = !input.render_vertices.empty();
    const uint64_t nr = input.render_vertices.size;
    auto missing = [](const std::string& what) { return Error{ErrorCode::missing_section, what}; };
    if (any_core && !core) return missing("SKIN, BIND, NODE and JNTS come all four or none");
    if (targets.present != deltas.present) return missing("MTGT and MRPH come both or none");
    const int clip_parts = int(clips.present) + int(channels.present) + int(samplers.present) + int(keys.present);
    if (clip_parts != 0 && clip_parts != 4) return missing("CLIP, CHAN, SAMP and KEYS come all four or none");
    if (!core && (targets.present || clip_parts)) return missing("morph targets and clips need SKIN, BIND, NODE and JNTS");
    if (rbnd.present != (core && render)) return missing("RBND comes exactly with BIND and the render vertices");
    if (rmph.present != (deltas.present && render)) return missing("RMPH comes exactly with MRPH and the render vertices");
    auto mismatch = [](const char* tag, uint64_t count, uint64_t expected) {
        return Error{ErrorCode::size_mismatch, std::string(tag) + " has " + num(count) + " entries, " + num(expected) + " expected"};
    };
    if (skin.present && skin.count != vertices) return mismatch("SKIN", skin.count, vertices);
    if (bind.present && bind.count != vertices) return mismatch("BIND", bind.count, vertices);
    if (rbnd.present && rbnd.count != nr) return mismatch("RBND", rbnd.count, nr);
    const uint64_t k = targets.count;
    if (deltas.present && (vertices && k > UINT64_MAX / vertices ? true : deltas.count != k * vertices))
        return mismatch("MRPH", deltas.count, k * vertices);
    if (rmph.present && (nr && k > UINT64_MAX / nr ? true : rmph.count != k * nr)) return mismatch("RMPH", rmph.count, k * nr);
    return {};
}

}  // namespace emesh
