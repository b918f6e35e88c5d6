// emesh.h — the `.emesh` edge-mesh file, version 1.4: layout, reader, writer, validator.
//
// This header is the library's documentation; format/SPEC.md is the byte-level specification
// that it implements. The library depends on the C++ standard library (and POSIX for mmap and
// atomic file replacement) only, so the runtime can link it without any geometry library.
//
// Trust boundary: emesh::open() and emesh::validate() are safe to call on untrusted bytes. They
// never abort, never read outside [data, data + size), and report every problem as an Error
// value with a stable code and a message naming the field and the numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace emesh {

// ---------------------------------------------------------------------------------------------
// Fixed layout. All integers and floats are little-endian; the structs below are the bytes.

constexpr uint16_t kMajorVersion = 1;
constexpr uint16_t kMinorVersion = 4;  // the newest minor this library reads in full (see SPEC.md)
constexpr uint64_t kSectionAlignment = 4096;  // every section payload starts on this boundary
constexpr uint32_t kNoIndex = 0xFFFFFFFFu;    // "no face" / "no vertex" in index fields

// 0x89 'E' 'M' 'S' CR LF 0x1A LF: the high byte catches 7-bit transfers, CR LF catches
// line-ending conversion, 0x1A stops DOS `type`, the final LF catches LF -> CR LF.
constexpr uint8_t kMagic[8] = {0x89, 'E', 'M', 'S', 0x0D, 0x0A, 0x1A, 0x0A};

struct Header {
    uint8_t magic[8];
    uint16_t major;
    uint16_t minor;
    uint32_t header_size;      // bytes of this struct as written (128 in v1.0)
    uint64_t file_size;        // total bytes of the file, padding included
    uint64_t table_offset;     // byte offset of the section table
    uint32_t section_count;    // entries in the section table
    uint32_t entry_size;       // bytes per table entry (48 in v1.0)
    uint32_t flags;            // none defined in v1; writers store 0, readers ignore
    uint32_t reserved0;
    float bbox_min[3];         // axis-aligned bounds of all vertex positions
    float bbox_max[3];
    float radius;              // largest distance of a vertex from the bbox center
    uint32_t reserved1;
    uint64_t table_hash;       // see header_table_hash(): covers the header and the section table
    uint8_t reserved2[40];
};
static_assert(sizeof(Header) == 128, "Header is 128 bytes in v1");
static_assert(offsetof(Header, file_size) == 16, "Header layout");
static_assert(offsetof(Header, table_offset) == 24, "Header layout");
static_assert(offsetof(Header, bbox_min) == 48, "Header layout");
static_assert(offsetof(Header, radius) == 72, "Header layout");
static_assert(offsetof(Header, table_hash) == 80, "Header layout");

struct SectionEntry {
    uint32_t tag;       // four ASCII characters, first character in the lowest byte
    uint32_t flags;     // none defined in v1; writers store 0, readers ignore
    uint64_t offset;    // payload start, a multiple of kSectionAlignment
    uint64_t size;      // payload bytes, padding excluded; equals count * stride
    uint64_t count;     // elements
    uint32_t stride;    // bytes per element
    uint32_t reserved;
    uint64_t hash;      // XXH64 (seed 0) of the payload bytes
};
static_assert(sizeof(SectionEntry) == 48, "SectionEntry is 48 bytes in v1");
static_assert(offsetof(SectionEntry, offset) == 8, "SectionEntry layout");
static_assert(offsetof(SectionEntry, hash) == 40, "SectionEntry layout");

constexpr uint32_t make_tag(char a, char b, char c, char d) {
    return uint32_t(uint8_t(a)) | uint32_t(uint8_t(b)) << 8 | uint32_t(uint8_t(c)) << 16 |
           uint32_t(uint8_t(d)) << 24;
}
std::string tag_name(uint32_t tag);  // "VERT", or "0x12345678" when not printable
bool is_known_tag(uint32_t tag);     // a tag this version of the library reads

// Required sections of v1.
constexpr uint32_t kTagVertices = make_tag('V', 'E', 'R', 'T');   // Vertex
constexpr uint32_t kTagTriangles = make_tag('T', 'R', 'I', 'S');  // Triangle
constexpr uint32_t kTagEdges = make_tag('E', 'D', 'G', 'E');      // Edge
constexpr uint32_t kTagEvos = make_tag('E', 'V', 'O', 'S');       // Evo
// Optional sections.
constexpr uint32_t kTagMetadata = make_tag('M', 'E', 'T', 'A');   // UTF-8 JSON, stride 1
constexpr uint32_t kTagField = make_tag('F', 'E', 'L', 'D');      // FieldSample, since 1.1
constexpr uint32_t kTagSeeds = make_tag('S', 'E', 'E', 'D');      // Seed, since 1.1
// Render vertices, since 1.2: all three or none (see View::render_vertices).
constexpr uint32_t kTagRenderVertices = make_tag('R', 'V', 'T', 'X');   // Vertex
constexpr uint32_t kTagRenderMap = make_tag('R', 'M', 'A', 'P');        // uint32_t
constexpr uint32_t kTagRenderTriangles = make_tag('R', 'T', 'R', 'I');  // Triangle
// Smoothed normals, since 1.3 (see View::smoothed_normals): u32, octahedral.
constexpr uint32_t kTagSmoothedNormals = make_tag('S', 'N', 'R', 'M');
constexpr uint32_t kMaxSmoothedLevels = 8;  // levels of SNRM a file may hold
// Animation, since 1.4 (SPEC.md, "Sections added in version 1.4"): skins, morph targets, clips.
constexpr uint32_t kTagNodes = make_tag('N', 'O', 'D', 'E');              // Node
constexpr uint32_t kTagJoints = make_tag('J', 'N', 'T', 'S');             // Joint
constexpr uint32_t kTagSkin = make_tag('S', 'K', 'I', 'N');               // Influence x K
constexpr uint32_t kTagBind = make_tag('B', 'I', 'N', 'D');               // Vertex, per VERT
constexpr uint32_t kTagRenderBind = make_tag('R', 'B', 'N', 'D');         // Vec3, per RVTX
constexpr uint32_t kTagMorphTargets = make_tag('M', 'T', 'G', 'T');       // MorphTarget
constexpr uint32_t kTagMorphDeltas = make_tag('M', 'R', 'P', 'H');        // Vertex, targets x VERT
constexpr uint32_t kTagRenderMorphDeltas = make_tag('R', 'M', 'P', 'H');  // Vec3, targets x RVTX
constexpr uint32_t kTagClips = make_tag('C', 'L', 'I', 'P');              // Clip
constexpr uint32_t kTagChannels = make_tag('C', 'H', 'A', 'N');           // Channel
constexpr uint32_t kTagSamplers = make_tag('S', 'A', 'M', 'P');           // Sampler
constexpr uint32_t kTagKeys = make_tag('K', 'E', 'Y', 'S');               // float
constexpr uint32_t kMaxInfluences = 8;  // SKIN's K: its stride is 8 * K, K from 1 to 8

// The minor version that introduced a tag: 0 for the 1.0 sections, 1 for FELD and SEED, 2 for
// RVTX, RMAP and RTRI, 3 for SNRM, 4 for the animation sections. The writer stamps a file with the highest minor its sections need, so a
// file without the later sections stays a 1.0 (or 1.1) file, byte for byte.
uint16_t minor_version_of_tag(uint32_t tag);

struct Vertex {
    float position[3];
    float normal[3];    // unit length
};
static_assert(sizeof(Vertex) == 24, "Vertex is 24 bytes");

struct Triangle {
    uint32_t v[3];      // counter-clockwise seen from outside, after orientation repair
};
static_assert(sizeof(Triangle) == 12, "Triangle is 12 bytes");

enum EdgeFlags : uint32_t {
    kEdgeBoundary = 1u << 0,      // exactly one triangle uses the edge
    kEdgeNonManifold = 1u << 1,   // more than two triangles use the edge
    kEdgeCrease = 1u << 2,        // a crease the bake decided on (SPEC.md: from 1.2, hard normal edges too)
    kEdgeDiagonal = 1u << 3,      // made by triangulating a polygon: not an edge of the input
    kEdgeInconsistent = 1u << 4,  // its two triangles traverse it in the same direction
    kEdgeAlwaysDraw = 1u << 5,    // boundary or non-manifold: the EVO is built to be drawn
    kEdgeKnownFlags = (1u << 6) - 1,
};

// Edge topology. v0 -> v1 is the direction in which face f0 traverses the edge; v2 is f0's third
// vertex, v3 is f1's third vertex. Without a second face (boundary) f1 = v3 = kNoIndex. For a
// non-manifold edge f0 and f1 are the first two faces in input order and the edge is flagged
// kEdgeNonManifold | kEdgeAlwaysDraw. Indices are kept so a runtime can pull animated positions.
struct Edge {
    uint32_t v0, v1, v2, v3;
    uint32_t f0, f1;
    uint32_t flags;
    uint32_t face_count;  // triangles using the edge (1 boundary, 2 manifold, >2 non-manifold)
};
static_assert(sizeof(Edge) == 32, "Edge is 32 bytes");

// McGuire & Hughes' Edge Vertex Object: one per unique edge, same order as the EDGE section.
// Face normals are (v1-v0)x(v2-v0) and (v3-v0)x(v1-v0); n0, n1 are the vertex normals at v0, v1.
// Edges flagged kEdgeAlwaysDraw store v3 = v2, which makes the second face the first one
// reversed, so exactly one of the two faces points at the camera and the fin is always drawn.
struct Evo {
    float v0[3], v1[3], v2[3], v3[3];
    float n0[3], n1[3];
};
static_assert(sizeof(Evo) == 72, "Evo is 72 bytes");

// Per-vertex surface analysis (FELD, one per VERT entry, same order). Two vec4s for std430.
// `direction` is the baked direction field: unit, tangent to the vertex normal; for a field of
// symmetry n (META "field"."symmetry", 2 or 4) it is one of n directions 360/n degrees apart.
// `principal` is the unit tangent direction of k1. k1 >= k2 are the principal curvatures,
// positive where the surface bends away from its normal (a sphere with outward normals: +1/r).
struct FieldSample {
    float direction[3];
    float k1;
    float principal[3];
    float k2;
};
static_assert(sizeof(FieldSample) == 32, "FieldSample is 32 bytes");

// A seed point for marks (SEED). The point is the barycentric combination of the triangle's
// corners: b[0] * TRIS[face].v[0] + b[1] * v[1] + b[2] * v[2], with b >= 0 summing to 1. `id` is
// stable: 0..count-1, each once; a mark's look is derived from it and from `phase` in [0, 1).
struct Seed {
    uint32_t face;
    uint32_t id;
    float barycentric[3];
    float phase;
};
static_assert(sizeof(Seed) == 24, "Seed is 24 bytes");

// --- Animation (1.4). The pose formulas are SPEC.md's; anim/pose.h evaluates them.

struct Vec3 {
    float xyz[3];
};
static_assert(sizeof(Vec3) == 12, "Vec3 is 12 bytes");

// A node that moves the mesh (NODE): parents before children; local transform T * R * S.
struct Node {
    uint32_t parent;        // < this node's index, or kNoIndex for a root
    float translation[3];   // rest
    float rotation[4];      // rest, unit quaternion x, y, z, w
    float scale[3];         // rest
    uint32_t reserved;
};
static_assert(sizeof(Node) == 48, "Node is 48 bytes");

// A joint (JNTS): its node and inverse bind matrix (column-major). Skin matrix: G(node) * IBM.
struct Joint {
    uint32_t node;
    float inverse_bind[16];
};
static_assert(sizeof(Joint) == 68, "Joint is 68 bytes");

// One of a welded vertex's K influences (SKIN): weights decreasing, summing to 1; unused (0, 0).
struct Influence {
    uint32_t joint;
    float weight;
};
static_assert(sizeof(Influence) == 8, "Influence is 8 bytes");

// A morph target (MTGT): its default weight and the (node, slot) of the weights that drive it.
struct MorphTarget {
    float default_weight;
    uint32_t node;
    uint32_t slot;
};
static_assert(sizeof(MorphTarget) == 12, "MorphTarget is 12 bytes");

// A clip (CLIP): its channels [first_channel, first_channel + channel_count) of CHAN.
struct Clip {
    uint32_t first_channel;
    uint32_t channel_count;
    float duration;  // seconds: the largest key time of its samplers
    uint32_t reserved;
};
static_assert(sizeof(Clip) == 16, "Clip is 16 bytes");

enum class ChannelPath : uint32_t { translation = 0, rotation = 1, scale = 2, weights = 3 };
struct Channel {
    uint32_t node;
    uint32_t path;     // ChannelPath
    uint32_t sampler;  // index into SAMP
    uint32_t reserved;
};
static_assert(sizeof(Channel) == 16, "Channel is 16 bytes");

enum class Interpolation : uint32_t { step = 0, linear = 1, cubic_spline = 2 };
// A sampler (SAMP): key_count times from KEYS[first_float], then the values (3x for cubic).
struct Sampler {
    uint32_t interpolation;  // Interpolation
    uint32_t key_count;
    uint32_t first_float;
    uint32_t components;     // 3 translation / scale, 4 rotation, the node's targets for weights
};
static_assert(sizeof(Sampler) == 16, "Sampler is 16 bytes");

// A unit normal as SNRM stores it: the octahedral map (Meyer et al. 2010; Cigolle et al. 2014,
// "A Survey of Efficient Representations for Independent Unit Vectors"), its two coordinates as
// signed normalized 16-bit integers, x in the low half, y in the high half: the bits GLSL's
// packSnorm2x16 makes, so a shader decodes with unpackSnorm2x16. About 0.003 degrees worst.
// Every u32 decodes to a unit vector; encoding a zero or non-finite vector gives +Z.
uint32_t encode_octahedral(const float normal[3]);
void decode_octahedral(uint32_t word, float normal[3]);

// ---------------------------------------------------------------------------------------------
// Errors

enum class ErrorCode : uint16_t {
    ok = 0,
    io = 1,                    // the file could not be opened, mapped, written or renamed
    truncated = 2,             // fewer bytes than the header or the file_size field says
    bad_magic = 3,
    unsupported_major = 4,     // another major version: refused on purpose
    bad_header = 5,            // header_size, entry_size, file_size or counts inconsistent
    table_out_of_range = 6,
    section_out_of_range = 7,
    section_misaligned = 8,
    section_overlap = 9,
    bad_stride = 10,           // stride differs from the element size the tag requires
    size_mismatch = 11,        // size != count * stride
    missing_section = 12,
    duplicate_section = 13,
    index_out_of_range = 14,
    hash_mismatch = 15,
    non_finite = 16,           // NaN or infinity in a float field
    bad_value = 17,            // a forbidden value no finer code names (an unaligned buffer)
    too_large = 18,            // a count the writer or reader refuses to handle
    // Finer codes of the validator (SPEC.md's table): one per rule, so a tool can tell them apart.
    reserved_not_zero = 19,    // a flag or reserved field (header, table entry, or bytes of a longer header or entry) is not zero in a file of minor 0 to 4
    padding_not_zero = 20,     // a byte outside the header, the table and the payloads is not zero
    wrong_minor = 21,          // the minor version is not the lowest that the file's sections need
    file_size_unaligned = 22,  // file_size is not a multiple of 4096
    bad_tag = 23,              // a section tag that is not four printable ASCII characters
    bad_bounds = 24,           // the header's bounds or radius differ from what the vertices give
    bad_normal = 25,           // a vertex or render vertex normal that is not unit length
    unused_vertex = 26,        // a vertex that no triangle uses
    degenerate_triangle = 27,  // a triangle that names one vertex twice
    degenerate_edge = 28,      // an edge whose endpoints are the same vertex
    edges_unsorted = 29,       // edges not sorted by (smaller endpoint, larger endpoint)
    duplicate_edge = 30,       // two edge records for one pair of vertices
    missing_edge = 31,         // a triangle side without an edge record
    unused_edge = 32,          // an edge record that is no triangle's side
    edge_faces_mismatch = 33,  // f0, f1 or face_count differ from the triangles that use the edge
    edge_vertices_mismatch = 34, // v0 -> v1 is not f0's direction, or v2, v3 are not f0's, f1's third vertices
    bad_edge_flags = 35,       // edge flags unknown or disagreeing with face_count or the windings
    evo_mismatch = 36,         // an EVO differs from the vertices its edge names
    bad_metadata = 37,         // META is not valid UTF-8 holding exactly one JSON object
    metadata_type = 38,        // a META key that SPEC.md defines holds another type
    field_not_unit = 39,       // a FELD direction that is not unit length
    field_not_tangent = 40,    // a FELD direction not tangent to the vertex normal
    curvature_unordered = 41,  // a FELD sample with k1 < k2
    seed_bad_barycentric = 42, // seed barycentrics not finite, non-negative and summing to 1
    seed_bad_phase = 43,       // a seed phase outside [0, 1)
    seed_bad_id = 44,          // seed ids that are not a permutation of 0 .. count - 1
    render_position_mismatch = 45, // a render vertex whose position is not bit for bit its welded vertex's
    render_map_unordered = 46,     // RMAP values that decrease
    render_map_uncovered = 47,     // a welded vertex that no render vertex maps to
    render_redundant_split = 48,   // two render vertices of one welded vertex with bit-identical normals
    render_triangle_mismatch = 49, // a render triangle corner whose welded vertex is not TRIS's corner
    smoothed_scales_mismatch = 50, // META options.simplify_scales is not one increasing positive scale per SNRM level
    bad_skin_weights = 51,         // SKIN weights negative, not decreasing, or not summing to 1
    bad_animation = 52,            // sampler times, components, channel order or clip durations wrong
    bad_morph_targets = 53,        // MTGT (node, slot) pairs repeated or not 0 .. count - 1 per node
    rest_pose_mismatch = 54,       // the bind pose posed at rest is not VERT / RVTX
};
const char* error_code_name(ErrorCode code);  // "truncated", ...

struct Error {
    ErrorCode code = ErrorCode::ok;
    std::string message;  // names the field and the numbers; no file name (the caller adds it)
    explicit operator bool() const { return code != ErrorCode::ok; }
};

// ---------------------------------------------------------------------------------------------
// Reading

template <class T>
struct Span {
    const T* data = nullptr;
    size_t size = 0;
    const T* begin() const { return data; }
    const T* end() const { return data + size; }
    const T& operator[](size_t i) const { return data[i]; }
    bool empty() const { return size == 0; }
};

// A checked, non-owning view of a file's bytes. Valid only while those bytes live.
struct View {
    const Header* header = nullptr;
    Span<SectionEntry> sections;   // the whole table, unknown tags included
    Span<Vertex> vertices;
    Span<Triangle> triangles;
    Span<Edge> edges;
    Span<Evo> evos;
    Span<char> metadata;           // empty when the file has no META section
    Span<FieldSample> field;       // empty without FELD; else one per vertex
    Span<Seed> seeds;              // empty without SEED; every face index < triangle count
    // Render vertices (1.2): VERT split where the normals differ, so hard edges keep them. All
    // three are present or all empty. render_map[i] < vertices.size is the welded vertex of
    // render_vertices[i] (same position); render_triangles is TRIS in the same order with every
    // corner < render_vertices.size, and render_map of a corner is TRIS's corner. Without them
    // a runtime draws the welded vertices and TRIS.
    Span<Vertex> render_vertices;
    Span<uint32_t> render_map;
    Span<Triangle> render_triangles;
    // Smoothed normals (1.3): the drawn vertices' normals smoothed over the surface at one or
    // more scales, for a runtime's shape simplification. The drawn vertices are RVTX when the
    // file has it, else VERT; smoothed_normals.size is smoothed_levels() times their count, level
    // by level (level l of drawn vertex v is element l * count + v), each an encode_octahedral()
    // word. The scales, in model radii, are META "options"."simplify_scales" (coarser levels
    // later). Empty without SNRM.
    Span<uint32_t> smoothed_normals;
    size_t drawn_vertex_count() const { return render_vertices.data ? render_vertices.size : vertices.size; }
    size_t smoothed_levels() const {
        return drawn_vertex_count() ? smoothed_normals.size / drawn_vertex_count() : 0;
    }
    // Animation (1.4; SPEC.md). Empty for a still file. skin holds influences_per_vertex
    // entries per welded vertex (welded vertex v's are [v * K, v * K + K)); bind parallels
    // vertices, render_bind_normals render_vertices; morph_deltas is morph_targets.size times
    // vertices.size (target-major), render_morph_deltas the same over render_vertices. open()
    // guarantees the groups (SKIN, BIND, NODE, JNTS together; morphs and clips only with them),
    // every index, and each sampler's extent and components (3, 4, or the node's targets);
    // values (finite, unit, sorted times) only validate() checks.
    Span<Node> nodes;
    Span<Joint> joints;
    Span<Influence> skin;
    uint32_t influences_per_vertex = 0;
    Span<Vertex> bind;
    Span<Vec3> render_bind_normals;
    Span<MorphTarget> morph_targets;
    Span<Vertex> morph_deltas;
    Span<Vec3> render_morph_deltas;
    Span<Clip> clips;
    Span<Channel> channels;
    Span<Sampler> samplers;
    Span<float> keys;
    bool animated() const { return !bind.empty(); }

    // Locates a section by tag; nullptr when absent.
    const SectionEntry* find(uint32_t tag) const;
    // Payload bytes of a section; the entry must come from this view's table.
    const uint8_t* payload(const SectionEntry& entry) const;
    const uint8_t* base = nullptr;
    size_t base_size = 0;
};

// Checks the header, the table, every known section's stride and size, and every index (triangle
// and edge vertex and face indices, seed faces, render triangle corners and render map entries in
// range; FELD as long as VERT; the render sections all three or none, RMAP as long as RVTX and
// RTRI as TRIS; SNRM 1 to kMaxSmoothedLevels times as long as the drawn vertices; the 1.4
// sections in their groups, their counts and every index in them, each sampler inside KEYS, its
// interpolation and each channel's path known and the sampler's components those of the path:
// what an evaluator follows stays in the file), then fills
// `out`. Hashes, float finiteness, padding and the render sections'
// agreement with VERT and TRIS are left to validate(): this is the fast load path. `data` must
// be 8-byte aligned.
Error open(const void* data, size_t size, View& out);

// Everything open() checks, plus per-section and table hashes, overlap, zero padding, finite
// floats, unit normals, flags, consistency of EVOs with VERT/EDGE and of the header's bounds,
// unit tangent field directions, seed barycentrics and ids, render vertices against VERT and
// render triangles against TRIS, the animation sections' values, and the bind pose posed at
// rest against VERT and RVTX.
// Returns every problem found (empty when the file is valid).
std::vector<Error> validate(const void* data, size_t size);

// Told of every MappedFile's pages while they are mapped, so that a program can guard them: the
// programs' truncation guard (support/truncation_guard.h) is one. The library itself installs
// none and handles no signal; without a watcher a map is simply unwatched.
class MappingWatcher {
public:
    virtual ~MappingWatcher() = default;
    // Right after the mmap: a handle for the mapping, or -1 when it cannot be watched.
    virtual int watch(const uint8_t* data, size_t size) = 0;
    // Right before the munmap.
    virtual void unwatch(int handle) = 0;
    // Whether a read of the mapping faulted since watch() (its bytes past the fault read as zeros).
    virtual bool damaged(int handle) const = 0;
};

// The watcher for every map() from now on (nullptr, the default: none). It must outlive the
// MappedFiles it watches; a map made before keeps the watcher it had.
void set_mapping_watcher(MappingWatcher* watcher);

// A read-only memory map of a whole file. Moves, does not copy.
//
// A mapped file that another process truncates makes every read past the new end raise SIGBUS.
// Under a watcher that repairs such faults (the programs' truncation guard maps zero-filled
// pages over the rest of that mapping and marks it damaged), the reader carries on over zeros,
// and check_unchanged() then reports the file as changed. The caller must therefore call
// check_unchanged() after the last read it relies on (after the GPU upload, for a viewer) and
// discard what it read if that fails.
class MappedFile {
public:
    MappedFile() = default;
    ~MappedFile();
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    // Whether map() asks the kernel to map every page at once. A reader that touches the whole
    // file (an upload, a validation) wants `all`: one call instead of a page fault per 4 KiB,
    // which costs tens of microseconds each on a virtual machine. `lazy` suits a glance at the
    // header and table (emesh info).
    enum class Prefault { lazy, all };
    // On failure returns code io with the system's reason.
    Error map(const std::string& path, Prefault prefault = Prefault::lazy);
    const uint8_t* data() const { return data_; }
    size_t size() const { return size_; }

    // io error when the watcher saw a read of this mapping fault (the file was truncated), or
    // when its size or modification time differ from the moment it was mapped (it was rewritten
    // in place; a file replaced by rename, as inkbake writes, leaves this mapping on the old
    // bytes and passes).
    Error check_unchanged() const;

private:
    void release();
    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
    int fd_ = -1;                       // kept open so that check_unchanged() asks about the mapped file
    MappingWatcher* watcher_ = nullptr; // the one that accepted this mapping, if any
    int watch_handle_ = -1;             // its handle for this mapping
    int64_t mtime_ns_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Writing

// One section's payload: either `data` (count * stride bytes, not copied; must stay alive until
// the write returns) or, with data null, `generate`, which fills `out` with the n elements that
// start at element `first` (n * stride bytes). The writer calls it piece by piece, from several
// threads at once and in no set order, so a big derived section (the EVOs) is written without
// ever being held whole in memory. It must not throw, and must give the same bytes every call.
struct SectionSource {
    uint32_t tag;
    uint32_t stride;
    uint64_t count;
    const void* data;
    std::function<void(uint64_t first, uint64_t n, void* out)> generate = nullptr;
};

struct WriteInput {
    std::vector<SectionSource> sections;  // written in this order, each 4096-aligned
    // The 1.2 render sections (View::render_vertices says what they hold), written after
    // `sections` as RVTX, RMAP, RTRI when non-empty; they make the file a 1.2 file. All three or
    // none, render_map as long as render_vertices, render_triangles as long as a TRIS section in
    // `sections`, and none of their tags in `sections` too: otherwise the write is refused
    // (missing_section, size_mismatch, duplicate_section). Not copied: alive until the write returns.
    // An SNRM section in `sections` must be 1 to kMaxSmoothedLevels times as long as the drawn
    // vertices (the render vertices when given, else VERT), or the write is refused (size_mismatch).
    Span<Vertex> render_vertices;
    Span<uint32_t> render_map;
    Span<Triangle> render_triangles;
    float bbox_min[3];
    float bbox_max[3];
    float radius;
    unsigned threads = 0;  // threads write_file_atomic() may use; 0: one per core (at most 8)
};

// The complete file as bytes (tests and tools that want it in memory). Throws
// std::invalid_argument for an input write_file_atomic() refuses.
std::vector<uint8_t> serialize(const WriteInput& input);

// Writes the file atomically: a temporary file in the destination's directory, fsync, rename.
// On any failure the temporary is removed and an existing file at `path` is left as it was.
Error write_file_atomic(const std::string& path, const WriteInput& input);

// The replacement write_file_atomic() is built on, for any file: `write_contents` fills the
// temporary (open for writing, empty); then fsync, rename over `path`, fsync of the directory.
// When `write_contents` or any step fails, the temporary is removed and `path` is untouched.
// A symlink at `path` is written through (its final target is replaced, the link stays); an
// existing target that is not a regular file is refused; a replaced file keeps its permission
// bits. The checks a program runs on its output name before working: output_path.h.
Error write_atomically(const std::string& path, const std::function<Error(int fd)>& write_contents);
// pwrite() until done (EINTR retried); io error with the system's reason otherwise.
Error write_all(int fd, const void* data, size_t size, uint64_t offset);

// Helpers shared by the writer, the validator and the tools.
uint64_t xxh64(const void* data, size_t size, uint64_t seed = 0);
// The same hash over bytes that arrive in pieces (the writer hashes a section while it is
// generated): update() with every piece in order, then digest(). Any split gives xxh64()'s value.
class Xxh64 {
public:
    explicit Xxh64(uint64_t seed = 0);
    void update(const void* data, size_t size);
    uint64_t digest() const;

private:
    void consume_stripe(const uint8_t* stripe);
    uint64_t lanes_[4];
    uint64_t seed_;
    uint64_t total_ = 0;
    uint8_t stripe_[32];  // bytes of an incomplete 32-byte stripe
    size_t buffered_ = 0;
};
// The header's table_hash: XXH64 of the table bytes, seeded with XXH64 (seed 0) of the first
// header_size bytes of the file with the table_hash field itself read as zero. `file` must hold
// the header and the table (the caller checks their bounds).
uint64_t header_table_hash(const uint8_t* file);
// Bounds and radius as the header stores them (radius about the bbox center).
void compute_bounds(Span<Vertex> vertices, float bbox_min[3], float bbox_max[3], float& radius);

}  // namespace emesh
