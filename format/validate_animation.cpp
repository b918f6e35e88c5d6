// validate_animation.cpp — the values of the 1.4 animation sections (SPEC.md, "Sections added in
// version 1.4"). open() has already checked which sections come together, their counts, every
// index, the enumerations and each sampler's extent in KEYS; this checks what they hold: finite
// floats, unit quaternions and normals, zero reserved fields, skin weights, sampler times and
// clip durations, morph target slots, META's clip names, and that the bind pose posed at rest is
// VERT (and RVTX). The rest pose is computed here on its own, in double precision, from SPEC's
// formula: the validator must not share code with the evaluator it is a check of.
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "json_text.h"
#include "validate_checks.h"

namespace emesh::detail {
namespace {

constexpr double kUnitTolerance = 1e-3;        // quaternions and normals, as VERT's normals
constexpr double kWeightSumTolerance = 1e-5;   // SKIN's weights sum to 1 within this
constexpr double kRestPositionTolerance = 1e-4;  // times the radius
constexpr double kRestNormalTolerance = 1e-3;

bool finite_all(const float* v, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

double length(const float* v, size_t n) {
    double s = 0;
    for (size_t i = 0; i < n; ++i) s += double(v[i]) * v[i];
    return std::sqrt(s);
}

bool unit(const float* v, size_t n) { return std::fabs(length(v, n) - 1.0) <= kUnitTolerance; }

std::string at(const char* tag, size_t i) { return std::string(tag) + "[" + num(i) + "]"; }

// Finite floats and unit quaternions and normals of the records, and their reserved fields.
void check_record_values(const View& v, Problems& problems) {
    Tally non_finite(ErrorCode::non_finite, "animation records hold NaN or infinity");
    Tally not_unit(ErrorCode::bad_normal, "rest rotations or bind normals are not unit length (within 1e-3)");
    Tally reserved(ErrorCode::reserved_not_zero, "NODE, CLIP or CHAN reserved fields are not zero");
    const bool check_reserved = v.header->minor <= kMinorVersion;
    for (size_t i = 0; i < v.nodes.size; ++i) {
        const Node& n = v.nodes[i];
        if (!finite_all(n.translation, 3) || !finite_all(n.rotation, 4) || !finite_all(n.scale, 3))
            non_finite.add([&] { return at("NODE", i); });
        else if (!unit(n.rotation, 4))
            not_unit.add([&] { return at("NODE", i) + ".rotation, length " + flt(length(n.rotation, 4)); });
        if (check_reserved && n.reserved) reserved.add([&] { return at("NODE", i); });
    }
    for (size_t j = 0; j < v.joints.size; ++j)
        if (!finite_all(v.joints[j].inverse_bind, 16)) non_finite.add([&] { return at("JNTS", j) + ".inverse_bind"; });
    for (size_t i = 0; i < v.bind.size; ++i) {
        const Vertex& b = v.bind[i];
        if (!finite_all(b.position, 3) || !finite_all(b.normal, 3)) non_finite.add([&] { return at("BIND", i); });
        else if (!unit(b.normal, 3)) not_unit.add([&] { return at("BIND", i) + ".normal, length " + flt(length(b.normal, 3)); });
    }
    for (size_t i = 0; i < v.render_bind_normals.size; ++i) {
        const float* n = v.render_bind_normals[i].xyz;
        if (!finite_all(n, 3)) non_finite.add([&] { return at("RBND", i); });
        else if (!unit(n, 3)) not_unit.add([&] { return at("RBND", i) + ", length " + flt(length(n, 3)); });
    }
    for (size_t k = 0; k < v.morph_targets.size; ++k)
        if (!std::isfinite(v.morph_targets[k].default_weight)) non_finite.add([&] { return at("MTGT", k) + ".default_weight"; });
    for (size_t i = 0; i < v.morph_deltas.size; ++i)
        if (!finite_all(v.morph_deltas[i].position, 3) || !finite_all(v.morph_deltas[i].normal, 3))
            non_finite.add([&] { return at("MRPH", i); });
    for (size_t i = 0; i < v.render_morph_deltas.size; ++i)
        if (!finite_all(v.render_morph_deltas[i].xyz, 3)) non_finite.add([&] { return at("RMPH", i); });
    for (size_t i = 0; i < v.clips.size; ++i) {
        if (!std::isfinite(v.clips[i].duration)) non_finite.add([&] { return at("CLIP", i) + ".duration"; });
        if (check_reserved && v.clips[i].reserved) reserved.add([&] { return at("CLIP", i); });
    }
    for (size_t i = 0; i < v.channels.size; ++i)
        if (check_reserved && v.channels[i].reserved) reserved.add([&] { return at("CHAN", i); });
    for (size_t i = 0; i < v.keys.size; ++i)
        if (!std::isfinite(v.keys[i])) non_finite.add([&] { return at("KEYS", i); });
    for (const Tally* t : {&non_finite, &not_unit, &reserved}) t->report(problems);
}

// Per vertex: weights >= 0, in decreasing order, summing to 1; an unused pair is (0, 0).
void check_skin_weights(const View& v, Problems& problems) {
    Tally bad(ErrorCode::bad_skin_weights, "vertices' SKIN weights are negative, not decreasing, unused pairs not (0, 0), or not summing to 1 (within 1e-5)");
    Tally non_finite(ErrorCode::non_finite, "vertices' SKIN weights hold NaN or infinity");
    const size_t k = v.influences_per_vertex;
    for (size_t vert = 0; k && vert < v.skin.size / k; ++vert) {
        const Influence* in = v.skin.data + vert * k;
        auto describe = [&] {
            std::string text = at("SKIN", vert) + ":";
            for (size_t i = 0; i < k; ++i) text += " (" + num(in[i].joint) + ", " + flt(in[i].weight) + ")";
            return text;
        };
        double sum = 0;
        bool finite = true, ok = true;
        for (size_t i = 0; i < k; ++i) {
            const float w = in[i].weight;
            finite &= std::isfinite(w);
            ok &= w >= 0 && (i == 0 || w <= in[i - 1].weight) && (w != 0 || in[i].joint == 0);
            sum += w;
        }
        if (!finite) non_finite.add(describe);
        else if (!ok || !(std::fabs(sum - 1.0) <= kWeightSumTolerance)) bad.add(describe);
    }
    bad.report(problems);
    non_finite.report(problems);
}

// Samplers' times; rotation values unit; channels unique per clip, clips covering CHAN in
// order, durations their largest key time.
void check_clips(const View& v, Problems& problems) {
    Tally times(ErrorCode::bad_animation, "samplers' times are negative or not strictly increasing");
    Tally rotations(ErrorCode::bad_normal, "rotation key values are not unit quaternions (within 1e-3)");
    Tally order(ErrorCode::bad_animation, "clips do not cover CHAN in order (each clip's channels right after the last clip's)");
    Tally repeated(ErrorCode::bad_animation, "channels repeat a (node, path) of their clip");
    Tally duration(ErrorCode::bad_animation, "clip durations are not their channels' largest key time");
    for (size_t s = 0; s < v.samplers.size; ++s) {
        const Sampler& sm = v.samplers[s];
        const float* t = v.keys.data + sm.first_float;
        for (uint32_t i = 0; i < sm.key_count; ++i)
            if (std::isfinite(t[i]) && (t[i] < 0 || (i > 0 && !(t[i] > t[i - 1])))) {
                times.add([&] { return at("SAMP", s) + " key " + num(i) + " at " + flt(t[i]) + (i ? " after " + flt(t[i - 1]) : ""); });
                break;
            }
    }
    std::vector<uint8_t> rotation_sampler(v.samplers.size, 0);
    for (const Channel& c : v.channels)
        if (c.path == uint32_t(ChannelPath::rotation)) rotation_sampler[c.sampler] = 1;
    for (size_t s = 0; s < v.samplers.size; ++s) {
        if (!rotation_sampler[s]) continue;
        const Sampler& sm = v.samplers[s];
        const bool cubic = sm.interpolation == uint32_t(Interpolation::cubic_spline);
        const float* values = v.keys.data + sm.first_float + sm.key_count;
        for (uint32_t i = 0; i < sm.key_count; ++i) {
            const float* q = values + (cubic ? 12 * size_t(i) + 4 : 4 * size_t(i));  // cubic: the value between its tangents
            if (finite_all(q, 4) && !unit(q, 4)) {
                rotations.add([&] { return at("SAMP", s) + " key " + num(i) + ", length " + flt(length(q, 4)); });
                break;
            }
        }
    }
    uint64_t next = 0;
    for (size_t i = 0; i < v.clips.size; ++i) {
        const Clip& clip = v.clips[i];
        if (clip.first_channel != next)
            order.add([&] { return at("CLIP", i) + " starts at channel " + num(clip.first_channel) + ", not " + num(next); });
        next = uint64_t(clip.first_channel) + clip.channel_count;
        std::set<std::pair<uint32_t, uint32_t>> seen;
        float largest = 0;
        for (uint32_t c = clip.first_channel; c < clip.first_channel + clip.channel_count; ++c) {
            const Channel& ch = v.channels[c];
            if (!seen.insert({ch.node, ch.path}).second)
                repeated.add([&] { return at("CHAN", c) + " (node " + num(ch.node) + ", path " + num(ch.path) + ") in " + at("CLIP", i); });
            const Sampler& sm = v.samplers[ch.sampler];
            largest = std::max(largest, v.keys[sm.first_float + sm.key_count - 1]);
        }
        if (std::isfinite(clip.duration) && clip.duration != largest)
            duration.add([&] { return at("CLIP", i) + ".duration " + flt(clip.duration) + ", largest key time " + flt(largest); });
    }
    if (v.clips.size && next != v.channels.size)
        order.add([&] { return "the clips end at channel " + num(next) + ", CHAN has " + num(v.channels.size); });
    for (const Tally* t : {&times, &rotations, &order, &repeated, &duration}) t->report(problems);
}

// (node, slot) unique; with open()'s slot < the node's target count, that makes each node's
// slots exactly 0 to count - 1.
void check_morph_targets(const View& v, Problems& problems) {
    Tally repeated(ErrorCode::bad_morph_targets, "MTGT entries repeat another's (node, slot)");
    std::set<std::pair<uint32_t, uint32_t>> seen;
    for (size_t k = 0; k < v.morph_targets.size; ++k) {
        const MorphTarget& t = v.morph_targets[k];
        if (!seen.insert({t.node, t.slot}).second)
            repeated.add([&] { return at("MTGT", k) + " (node " + num(t.node) + ", slot " + num(t.slot) + ")"; });
    }
    repeated.report(problems);
}

// META "clips": when present, one string per clip.
void check_clip_names(const View& v, Problems& problems) {
    if (!v.metadata.data) return;
    JsonValue root;
    std::string error;
    if (!parse_json(v.metadata.data, v.metadata.size, root, error) || root.type != JsonValue::Type::object) return;  // check_metadata's
    const JsonValue* clips = root.find("clips");
    // Its type is check_metadata's (an array of strings); here, its length.
    if (!clips || clips->type != JsonValue::Type::array || clips->items.size() == v.clips.size) return;
    problems.add(ErrorCode::metadata_type, "META \"clips\" names " + num(clips->items.size()) + " clips, CLIP holds " +
                                               num(v.clips.size) + ": SPEC.md defines one name per clip");
}

// --- The rest pose, on its own.

struct Mat4 {
    double m[16];  // column-major
};

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * b.m[c * 4 + k];
            r.m[c * 4 + row] = s;
        }
    return r;
}

// T * R * S of a node's rest transform (glTF's order); the quaternion normalized.
Mat4 local_transform(const Node& n) {
    double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    const double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (len > 0) x /= len, y /= len, z /= len, w /= len;
    const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
                         2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                         2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)};  // columns
    Mat4 m{};
    for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 3; ++row) m.m[c * 4 + row] = r[c * 3 + row] * n.scale[c];
    for (int row = 0; row < 3; ++row) m.m[12 + row] = n.translation[row];
    m.m[15] = 1;
    return m;
}

void check_rest_pose(const View& v, Problems& problems) {
    // Global rest transforms: parents come first (open() checked), so one pass.
    std::vector<Mat4> global(v.nodes.size);
    for (size_t i = 0; i < v.nodes.size; ++i) {
        const Mat4 local = local_transform(v.nodes[i]);
        global[i] = v.nodes[i].parent == kNoIndex ? local : multiply(global[v.nodes[i].parent], local);
    }
    std::vector<Mat4> skin(v.joints.size);
    for (size_t j = 0; j < v.joints.size; ++j) {
        Mat4 ibm;
        for (int k = 0; k < 16; ++k) ibm.m[k] = v.joints[j].inverse_bind[k];
        skin[j] = multiply(global[v.joints[j].node], ibm);
    }
    // The morphed bind pose at the default weights.
    const size_t nv = v.vertices.size, nr = v.render_vertices.size;
    std::vector<double> position(3 * nv), normal(3 * nv), render_normal(3 * nr);
    for (size_t i = 0; i < nv; ++i)
        for (int a = 0; a < 3; ++a) position[3 * i + a] = v.bind[i].position[a], normal[3 * i + a] = v.bind[i].normal[a];
    for (size_t r = 0; r < v.render_bind_normals.size; ++r)
        for (int a = 0; a < 3; ++a) render_normal[3 * r + a] = v.render_bind_normals[r].xyz[a];
    for (size_t k = 0; k < v.morph_targets.size; ++k) {
        const double weight = v.morph_targets[k].default_weight;
        if (weight == 0) continue;
        for (size_t i = 0; i < nv; ++i)
            for (int a = 0; a < 3; ++a) {
                position[3 * i + a] += weight * v.morph_deltas[k * nv + i].position[a];
                normal[3 * i + a] += weight * v.morph_deltas[k * nv + i].normal[a];
            }
        if (v.render_morph_deltas.data)  // exactly with MRPH and RVTX: targets x render vertices
            for (size_t r = 0; r < nr; ++r)
                for (int a = 0; a < 3; ++a) render_normal[3 * r + a] += weight * v.render_morph_deltas[k * nr + r].xyz[a];
    }
    // Per welded vertex: M = sum of w S, p = M b, n = normalize(cof(M) nb).
    std::vector<Mat4> blend(nv);
    const size_t k = v.influences_per_vertex;
    for (size_t i = 0; i < nv; ++i) {
        Mat4 m{};
        for (size_t q = 0; q < k; ++q) {
            const Influence& in = v.skin[i * k + q];
            if (in.weight == 0) continue;
            for (int e = 0; e < 16; ++e) m.m[e] += double(in.weight) * skin[in.joint].m[e];
        }
        blend[i] = m;
    }
    auto transform_normal = [](const Mat4& m, const double* n, double out[3]) {
        const double* a = m.m;      // column 0
        const double* b = m.m + 4;  // column 1
        const double* c = m.m + 8;  // column 2
        const double bc[3] = {b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]};
        const double ca[3] = {c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0]};
        const double ab[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        double len = 0;
        for (int e = 0; e < 3; ++e) {
            out[e] = bc[e] * n[0] + ca[e] * n[1] + ab[e] * n[2];
            len += out[e] * out[e];
        }
        len = std::sqrt(len);
        for (int e = 0; e < 3; ++e) out[e] = len > 0 ? out[e] / len : 0;
    };
    auto distance = [](const double* a, const float* b) {
        double s = 0;
        for (int e = 0; e < 3; ++e) s += (a[e] - b[e]) * (a[e] - b[e]);
        return std::sqrt(s);
    };
    Tally moved(ErrorCode::rest_pose_mismatch, "vertices of the bind pose posed at rest are not at VERT's position (within 1e-4 of the radius)");
    Tally turned(ErrorCode::rest_pose_mismatch, "normals of the bind pose posed at rest are not VERT's or RVTX's (within 1e-3)");
    const double tolerance = kRestPositionTolerance * double(v.header->radius);
    for (size_t i = 0; i < nv; ++i) {
        const Mat4& m = blend[i];
        const double* b = &position[3 * i];
        double p[3];
        for (int e = 0; e < 3; ++e) p[e] = m.m[e] * b[0] + m.m[4 + e] * b[1] + m.m[8 + e] * b[2] + m.m[12 + e];
        const double off = distance(p, v.vertices[i].position);
        if (!(off <= tolerance))
            moved.add([&] { return "VERT[" + num(i) + "], " + flt(off) + " away (tolerance " + flt(tolerance) + ")"; });
        double n[3];
        transform_normal(m, &normal[3 * i], n);
        const double turn = distance(n, v.vertices[i].normal);
        if (!(turn <= kRestNormalTolerance)) turned.add([&] { return "VERT[" + num(i) + "].normal, " + flt(turn) + " away"; });
    }
    for (size_t r = 0; r < v.render_bind_normals.size && r < nr; ++r) {
        double n[3];
        transform_normal(blend[v.render_map[r]], &render_normal[3 * r], n);
        const double turn = distance(n, v.render_vertices[r].normal);
        if (!(turn <= kRestNormalTolerance)) turned.add([&] { return "RVTX[" + num(r) + "].normal, " + flt(turn) + " away"; });
    }
    moved.report(problems);
    turned.report(problems);
}

}  // namespace

void check_animation(const View& view, Problems& problems) {
    if (!view.bind.data) return;  // open() refuses any 1.4 section without BIND
    const size_t before = problems.list().size();
    check_record_values(view, problems);
    check_skin_weights(view, problems);
    check_clips(view, problems);
    check_morph_targets(view, problems);
    check_clip_names(view, problems);
    // Posing needs finite values and weights that mean something: only on a file clean so far.
    if (problems.list().size() == before) check_rest_pose(view, problems);
}

}  // namespace emesh::detail
