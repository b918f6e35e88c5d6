// soup_animation.h — what an importer keeps of a source's animation (skins, morph targets, clips)
// beside the polygon soup: the rig in the records of format 1.4 (format/SPEC.md, "Sections
// added in version 1.4"), and per soup position its influences, bind position and morph deltas.
// The soup's positions and normals are the rest pose; the bake welds them as always and picks
// each welded vertex's animation data from the first source position that made it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "emesh.h"

namespace inkbake {

struct SoupAnimation {
    // The rig: nodes parents first, joints, morph targets, clips (META's names beside them).
    std::vector<emesh::Node> nodes;
    std::vector<emesh::Joint> joints;
    std::vector<emesh::MorphTarget> targets;
    std::vector<emesh::Clip> clips;
    std::vector<std::string> clip_names;
    std::vector<emesh::Channel> channels;
    std::vector<emesh::Sampler> samplers;
    std::vector<float> keys;
    // Per joint, its skin matrix at rest, G_rest(node) * inverse bind, column-major, in double:
    // how the importer posed the rest pose, kept so the bake derives bind normals the same way.
    std::vector<std::array<double, 16>> rest_skin;

    // Per soup position, parallel to PolygonSoup::positions.
    uint32_t influences = 1;               // K: the most any position has (1 to 8)
    std::vector<emesh::Influence> skin;    // kMaxInfluences per position, the first K used:
                                           // weights decreasing, summing to 1, then (0, 0)
    std::vector<emesh::Vec3> bind;         // the bind position (the source's POSITION)
    std::vector<uint32_t> first_target;    // its mesh instance's first MTGT entry, or kNoIndex
    std::vector<uint32_t> delta_offset;    // into deltas; position p's targets are
                                           // [delta_offset[p], delta_offset[p + 1]) (one more entry)
    std::vector<emesh::Vertex> deltas;     // per target of its instance: position and normal delta
};

}  // namespace inkbake
