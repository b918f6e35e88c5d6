// Which edges the outline draws: the one definition of the rule, included by the fins
// (fin_common.glsl, so all three fin modes) and by the outline's segment extraction
// (outline_extract.comp), so that the fins and the segments the strokes are chained from are the
// same edges. It reads the frame block, the fins' block (fin_block.glsl; the C++ side fills the
// rule's fields in one place, set_up_fin_rule in runtime/fin_rule.cpp) and the buffers below.
//
// McGuire & Hughes' Edge Vertex Object holds the edge (v0, v1), the third vertices of its two
// faces (v2, v3) and the vertex normals. The edge is drawn when exactly one of its faces looks
// at the camera (a silhouette; boundary EVOs have v3 = v2, so always), or when it is a crease: by
// default one the bake flagged (the CREASE bits), with --crease-angle one whose faces meet at more
// than that angle (the paper's rule, drawn lit or not); a baked crease is drawn only where it is
// lit on one side at least (see fin_is_drawn for that and for the side it is seen from). At
// simplification S > 0 some silhouettes are left out (silhouette_dropped). An edge with an end
// behind the eye is left out too (behind_eye).

#include "frame_block.glsl"
#include "fin_block.glsl"

const int kNoCreases = 0;
const int kBakedCreases = 1;   // the EDGE section's CREASE flags, one bit per edge
const int kCreaseByAngle = 2;  // fins.crease_cos

layout(std430, binding = 5) readonly buffer CreaseBits {
    uint crease_words[];  // bit e % 32 of word e / 32: edge e is flagged CREASE
};

// Per edge, the smoothed normals of its two ends averaged, one level after another (the edge
// analogue of SNRM, made at load: gpu_mesh.cpp); bound only when the file has SNRM.
layout(std430, binding = 6) readonly buffer EdgeSmoothedNormals {
    uint smoothed_words[];
};

#include "simplify.glsl"

struct Evo {
    vec3 v0, v1, v2, v3, n0, n1;
};

// An end behind the eye has no screen position; such edges cross the near plane only when the
// camera is inside the model, and are left out (c0, c1: the ends in clip space).
bool behind_eye(vec4 c0, vec4 c1) {
    return c0.w <= 0.0 || c1.w <= 0.0;
}

// face0 is f0's normal by its winding. face1 is f1's normal turned to agree with face0 across the
// edge, whichever way f1 is wound: f1 = (v1, v0, v3) when the windings agree, and when the bake
// flags the edge INCONSISTENT (f1 runs v0 -> v1 too) this is f1's own normal reversed. So the two
// tests below are geometric: a silhouette is where the surface, oriented consistently across
// the edge, folds over as seen from the camera, and the crease angle is the dihedral angle;
// neither depends on how the faces are wound.
//
// A baked crease between two faces in the black (n.l below alpha on both) is left out: the black
// already says where the form turns. Faces are turned toward the viewer first where the windings
// cannot tell outside from inside (fins.two_sided), as the fill shades them.
bool crease_is_lit(vec3 face0, vec3 face1, vec3 to_viewer) {
    vec3 n0 = normalize(face0), n1 = normalize(face1);
    if (fins.two_sided != 0) {
        if (dot(n0, to_viewer) < 0.0) n0 = -n0;
        if (dot(n1, to_viewer) < 0.0) n1 = -n1;
    }
    return dot(n0, frame.light_world) >= frame.alpha || dot(n1, frame.light_world) >= frame.alpha;
}

// Shape simplification (fins.simplify > 0): a silhouette inside the model's picture (the model
// covers both sides of the fin, u_coverage) where the smoothed surface faces the viewer (|n.v|
// above fins.drop_facing, n the edge's normal blended as the shading is) is the rim of a bump,
// which an illustrator leaves out; near the outer outline such bumps' rims lie only pixels
// inside it, where the smoothed normal is nearly as grazing as the outline's own, so coverage,
// not the normal, tells them apart: a fin with paper beside it is the outline and stays. Real
// folds (an ear over the head) are where the smoothed surface turns away too, and stay.
// Boundary edges (v3 = v2) always stay: there the surface ends.
layout(binding = 3) uniform sampler2D u_coverage;  // 1 where the model covers the pixel

// The mask may be coarser than the picture (coverage_mask.h): its own size says by how much.
bool covered(vec2 pixel) {
    ivec2 size = textureSize(u_coverage, 0);
    ivec2 p = ivec2(floor(pixel * vec2(size) / frame.viewport));
    if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, size))) return false;
    return texelFetch(u_coverage, p, 0).r > 0.5;
}

bool silhouette_dropped(Evo e, uint edge, vec3 to_viewer) {
    if (fins.simplify_levels == 0u || fins.simplify <= 0.0 || e.v3 == e.v2) return false;
    vec3 own = e.n0 + e.n1;
    own = dot(own, own) > 0.0 ? normalize(own) : vec3(0.0);
    vec3 n = simplified_normal(own, edge, fins.edge_count, fins.simplify, fins.simplify_levels);
    if (abs(dot(n, normalize(to_viewer))) <= fins.drop_facing) return false;
    vec4 c0 = frame.view_projection * vec4(e.v0, 1.0);
    vec4 c1 = frame.view_projection * vec4(e.v1, 1.0);
    if (behind_eye(c0, c1)) return false;
    vec2 s0 = (c0.xy / c0.w * 0.5 + 0.5) * frame.viewport;
    vec2 s1 = (c1.xy / c1.w * 0.5 + 0.5) * frame.viewport;
    vec2 d = s1 - s0;
    vec2 across = length(d) > 1e-6 ? vec2(-d.y, d.x) / length(d) : vec2(1.0, 0.0);
    // Past the line's half width and a little more on both sides of the fin's middle.
    vec2 middle = 0.5 * (s0 + s1);
    float reach = fins.half_width + 1.0;
    return covered(middle + reach * across) && covered(middle - reach * across);
}

bool fin_is_drawn(Evo e, uint edge) {
    vec3 face0 = cross(e.v1 - e.v0, e.v2 - e.v0);
    vec3 face1 = cross(e.v3 - e.v0, e.v1 - e.v0);
    vec3 to_viewer = frame.ortho != 0 ? frame.toward_viewer : frame.eye - e.v0;
    bool front0 = dot(face0, to_viewer) > 0.0;
    bool front1 = dot(face1, to_viewer) > 0.0;
    if (front0 != front1) return !silhouette_dropped(e, edge, to_viewer);
    float lengths = length(face0) * length(face1);
    if (!(lengths > 0.0)) return false;  // a boundary (v3 = v2) or a degenerate face
    bool crease = fins.crease_rule == kBakedCreases ? ((crease_words[edge >> 5u] >> (edge & 31u)) & 1u) != 0u
                : fins.crease_rule == kCreaseByAngle ? dot(face0, face1) < fins.crease_cos * lengths
                : false;
    if (!crease || (fins.crease_rule == kBakedCreases && !crease_is_lit(face0, face1, to_viewer))) return false;
    // Which side of a crease the camera sees is a question of orientation, which the windings
    // answer only on a closed mesh wound consistently (outward, as inkbake makes it): there a
    // crease whose faces look away is on the far side and is left out (its fin could otherwise
    // reach past the silhouette, where no surface hides it). On an open mesh both sides show, and
    // where windings disagree (inkbake --keep-orientation, a non-orientable surface) f0's winding
    // says nothing about the side: there every crease is drawn and the depth test hides those
    // the surface hides.
    return front0 || fins.two_sided != 0;
}

// What the outline shows of an edge: what fin_is_drawn says, less an edge with an end behind the
// eye (the fins leave those out in fin_vertex). The outline's segments are these edges.
bool edge_is_outlined(Evo e, uint edge) {
    return fin_is_drawn(e, edge) &&
           !behind_eye(frame.view_projection * vec4(e.v0, 1.0), frame.view_projection * vec4(e.v1, 1.0));
}
