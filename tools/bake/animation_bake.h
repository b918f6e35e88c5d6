// animation_bake.h — the 1.4 animation sections of a baked mesh, from the importer's rig and
// per-position data (soup_animation.h): each welded vertex takes the data of the first source
// position that made it (SPEC.md: "first in source order"), and its bind normal is derived from
// the bake's rest normal so that the bind pose posed at rest is VERT (and RVTX) again.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emesh.h"
#include "soup_animation.h"

namespace inkbake {

struct BakedAnimation {
    std::vector<emesh::Node> nodes;
    std::vector<emesh::Joint> joints;
    uint32_t influences = 0;                     // K
    std::vector<emesh::Influence> skin;          // K per vertex
    std::vector<emesh::Vertex> bind;             // per vertex
    std::vector<emesh::Vec3> render_bind;        // per render vertex (with render vertices)
    std::vector<emesh::MorphTarget> targets;
    std::vector<emesh::Vertex> morph_deltas;     // targets x vertices
    std::vector<emesh::Vec3> render_morph_deltas;  // targets x render vertices
    std::vector<emesh::Clip> clips;
    std::vector<std::string> clip_names;
    std::vector<emesh::Channel> channels;
    std::vector<emesh::Sampler> samplers;
    std::vector<float> keys;
    bool empty() const { return joints.empty(); }
};

// inkbake --up z: the rig turned with the soup's positions, (x, y, z) -> (x, z, -y), by turning
// its root nodes and the rest skin matrices.
void turn_rig_z_up_to_y_up(SoupAnimation& rig);

// Source positions whose animation data (influences, bind position, morph position deltas)
// differ, beyond a relative 1e-6, from those of the first source position of their welded
// vertex. Normal deltas are left out: across a hard edge they differ as the normals do.
uint64_t count_differing_sources(const SoupAnimation& rig, const std::vector<uint32_t>& welded_of_source,
                                 const std::vector<uint32_t>& first_source_of_welded);

// The sections for the baked vertices: source_of_vertex[v] is the soup position that gives
// vertex v its data; the rest normals are `vertices`' and `render_vertices`' (render_map names
// their welded vertex).
BakedAnimation bake_animation(const SoupAnimation& rig, const std::vector<uint32_t>& source_of_vertex,
                              const std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Vertex>& render_vertices,
                              const std::vector<uint32_t>& render_map);

}  // namespace inkbake
