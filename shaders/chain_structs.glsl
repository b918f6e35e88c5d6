// The chain stage's storage records and their codes, declared once for the shaders and for C++
// (runtime/stroke_chains.h includes this file too): vec4 and uvec4 members only, so std430 and
// C++ lay them out alike.

const uint kNone = 0xffffffffu;  // no node, no link
// ChainNode::link.z and StrokeRecord::info.x flags.
const uint kClosed = 1u;
const uint kCanonical = 2u;
const uint kDrawn = 4u;        // canonical, and its chain is at least min_stroke long
const uint kSeenStart = 8u;    // the start point passes the depth test
const uint kSeenEnd = 16u;
const uint kBehindEye = 32u;   // an end is behind the camera: not drawn
// A sharp join is cut this many half widths from its point (chain_stroke.vert/.frag).
const float kBevelHalfWidths = 2.0;
struct ChainNode {
    vec4 ends;   // xy: the start point, zw: the end point, window pixels
    uvec4 link;  // x: the node before this one (kNone at a chain's start), y: after, z: flags, w: head
    uvec4 keys;  // xy: the start joint's key, zw: the end joint's
    vec4 rank;   // x: length in pixels, y: pixels from the chain's head to the start,
                 // z, w: the start's and the end's window depth
    uvec4 near;  // x: the nearest node before this one (in its chain, this direction) that
                 // found a match in the last frame, or kNone
};

// What the last frame's strokes say about a node: the s its middle had then, and which way s ran.
struct ChainVote {
    vec4 vote;   // x: s at the node's start in the last frame, y: +1 where s grew along this
                 // node's direction, -1 against it, 0: no match; z: distance to the match in
                 // pixels, w: the matched stroke record (uint bits)
};

// Per node, used where it is a chain's head.
struct ChainHead {
    uvec4 sums;        // x: chain length (float bits; atomicMax), y: matches that saw s run along
                       // the chain's direction, z: against
    uvec4 candidates;  // four matched nodes whose offsets stand for the chain's (kNone: none)
    uvec4 support;     // how many matched nodes agree with each candidate
};

// One node of a drawn chain, as drawn, dumped and read back by the next frame.
struct StrokeRecord {
    vec4 ends;   // xy: start, zw: end, window pixels
    vec4 param;  // x: s at the start, y: s at the end, z: the chain's length, w: pixels from its head
    vec4 brush;  // x: the chain's offset (s = offset + direction * arc), y: direction (+1, -1),
                 // z: a closed chain's window start (s wraps into [z, z + length)), w: texture period
    uvec4 info;  // x: ChainNode flags, y: head node, z: node before, w: node after
};

// One step of list ranking (pointer jumping), read from one buffer and written to the other. A
// node's entry covers its reach: the nodes after `step.x` up to and including itself.
struct ChainJump {
    uvec4 step;  // x: the node the reach goes back to, exclusive (kNone: the chain's start), y:
                 // the farthest node reached (the head, once x is kNone), z: the reach's pixel
                 // length (float bits), w: the nearest node in the reach with a match, or kNone
    uvec4 key;   // xy: the least start key in the reach, z: its node, w: pixels from that node's
                 // start to this node's start (float bits): on a closed chain, that node is the
                 // head and this its arc length
    uvec4 self;  // x: this node's own length (float bits)
};
