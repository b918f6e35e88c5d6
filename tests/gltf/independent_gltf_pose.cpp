// independent_gltf_pose.cpp — see independent_gltf_pose.h. Written from the glTF 2.0
// specification (accessors, node transforms, animation samplers and their Appendix C
// interpolation, skins), not from inkfin's code.
#include "independent_gltf_pose.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace pose_check {
namespace {

using Json = nlohmann::json;

// Row-major 4×4: m[row][column]; points are columns (p' = M·p), as the spec writes them.
struct Mat4 {
    double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
};

Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

Vec3 transform_point(const Mat4& a, const Vec3& p) {
    Vec3 r{};
    for (int i = 0; i < 3; ++i) r[i] = a.m[i][0] * p[0] + a.m[i][1] * p[1] + a.m[i][2] * p[2] + a.m[i][3];
    return r;
}

// glTF stores matrices column-major: element (row r, column c) is values[c * 4 + r].
Mat4 from_column_major(const double* values) {
    Mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) r.m[row][c] = values[c * 4 + row];
    return r;
}

std::array<double, 4> normalized(std::array<double, 4> q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n > 0)
        for (double& c : q) c /= n;
    return q;
}

// T · R · S, quaternion (x, y, z, w).
Mat4 trs(const Vec3& t, std::array<double, 4> q, const Vec3& s) {
    q = normalized(q);
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    Mat4 m;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m.m[i][j] = r[i][j] * s[j];
        m.m[i][3] = t[i];
    }
    return m;
}

std::string base64_decode(const std::string& text) {
    std::string out;
    uint32_t acc = 0;
    int bits = 0;
    for (char ch : text) {
        int v;
        if (ch >= 'A' && ch <= 'Z') v = ch - 'A';
        else if (ch >= 'a' && ch <= 'z') v = ch - 'a' + 26;
        else if (ch >= '0' && ch <= '9') v = ch - '0' + 52;
        else if (ch == '+') v = 62;
        else if (ch == '/') v = 63;
        else continue;  // '=' padding and line breaks
        acc = (acc << 6) | uint32_t(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out += char((acc >> bits) & 0xFF);
        }
    }
    return out;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

uint32_t u32_at(const std::string& bytes, size_t offset) {
    if (offset + 4 > bytes.size()) throw std::runtime_error("GLB cut short");
    uint32_t v;
    std::memcpy(&v, bytes.data() + offset, 4);  // little-endian host, as the test machines are
    return v;
}

size_t component_count(const std::string& type) {
    static const std::map<std::string, size_t> counts = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3},
                                                         {"VEC4", 4},   {"MAT2", 4}, {"MAT3", 9},
                                                         {"MAT4", 16}};
    const auto it = counts.find(type);
    if (it == counts.end()) throw std::runtime_error("accessor type " + type);
    return it->second;
}

// One animation sampler, read.
struct Sampler {
    std::vector<double> times;
    std::vector<double> values;  // per key: `width` values, or 3 × width for CUBICSPLINE
    size_t width = 0;
    std::string interpolation;
};

std::array<double, 4> quat_at(const std::vector<double>& v, size_t offset) {
    return normalized({v[offset], v[offset + 1], v[offset + 2], v[offset + 3]});
}

// Spherical linear interpolation the short way between two unit quaternions.
std::array<double, 4> slerp(std::array<double, 4> a, std::array<double, 4> b, double s) {
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0) {
        for (double& c : b) c = -c;
        d = -d;
    }
    std::array<double, 4> r{};
    if (d > 1 - 1e-12) {  // (nearly) the same rotation: the chord is the arc
        for (int i = 0; i < 4; ++i) r[i] = a[i] + s * (b[i] - a[i]);
        return normalized(r);
    }
    const double theta = std::acos(d), sin_theta = std::sin(theta);
    const double wa = std::sin((1 - s) * theta) / sin_theta, wb = std::sin(s * theta) / sin_theta;
    for (int i = 0; i < 4; ++i) r[i] = wa * a[i] + wb * b[i];
    return normalized(r);
}

// The sampler's value at `t`: clamped to the first / last key's value outside the keys.
std::vector<double> sample(const Sampler& s, bool rotation, double t) {
    const size_t n = s.times.size(), w = s.width;
    const bool cubic = s.interpolation == "CUBICSPLINE";
    // Element `e` (0 in-tangent, 1 value, 2 out-tangent for cubic) of key k.
    auto at = [&](size_t k, size_t e) { return cubic ? (k * 3 + e) * w : k * w; };
    auto value_of = [&](size_t k) {
        std::vector<double> v(s.values.begin() + long(at(k, 1 * cubic)), s.values.begin() + long(at(k, 1 * cubic) + w));
        if (rotation) {
            const auto q = normalized({v[0], v[1], v[2], v[3]});
            v.assign(q.begin(), q.end());
        }
        return v;
    };
    if (t <= s.times[0]) return value_of(0);
    if (t >= s.times[n - 1]) return value_of(n - 1);
    size_t k = 0;
    while (!(s.times[k] <= t && t < s.times[k + 1])) ++k;
    if (s.interpolation == "STEP") return value_of(k);
    const double td = s.times[k + 1] - s.times[k];
    const double u = (t - s.times[k]) / td;
    std::vector<double> r(w);
    if (cubic) {
        // Appendix C: p(u) = (2u³-3u²+1)v_k + td(u³-2u²+u)b_k + (-2u³+3u²)v_k+1 + td(u³-u²)a_k+1,
        // tangents scaled by the key interval; a rotation is normalized afterwards.
        const double u2 = u * u, u3 = u2 * u;
        const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
        for (size_t i = 0; i < w; ++i)
            r[i] = h00 * s.values[at(k, 1) + i] + td * h10 * s.values[at(k, 2) + i] +
                   h01 * s.values[at(k + 1, 1) + i] + td * h11 * s.values[at(k + 1, 0) + i];
        if (rotation) {
            const auto q = normalized({r[0], r[1], r[2], r[3]});
            r.assign(q.begin(), q.end());
        }
        return r;
    }
    if (rotation) {
        const auto q = slerp(quat_at(s.values, at(k, 0)), quat_at(s.values, at(k + 1, 0)), u);
        return {q.begin(), q.end()};
    }
    for (size_t i = 0; i < w; ++i) r[i] = s.values[at(k, 0) + i] * (1 - u) + s.values[at(k + 1, 0) + i] * u;
    return r;
}

}  // namespace

GltfPose::GltfPose(const std::string& path) {
    const std::string bytes = slurp(path);
    const std::string folder = path.substr(0, path.find_last_of('/') + 1);
    std::string bin;
    if (bytes.size() >= 12 && bytes.compare(0, 4, "glTF") == 0) {
        // GLB: a 12-byte header, then chunks of (length, type, data): JSON first, BIN optional.
        size_t offset = 12;
        bool have_json = false;
        while (offset + 8 <= bytes.size()) {
            const uint32_t length = u32_at(bytes, offset), type = u32_at(bytes, offset + 4);
            if (offset + 8 + length > bytes.size()) throw std::runtime_error("GLB chunk cut short");
            const std::string data = bytes.substr(offset + 8, length);
            if (type == 0x4E4F534A) {
                doc_ = Json::parse(data);
                have_json = true;
            } else if (type == 0x004E4942) {
                bin = data;
            }
            offset += 8 + length;
        }
        if (!have_json) throw std::runtime_error("GLB without a JSON chunk");
    } else {
        doc_ = Json::parse(bytes);
    }
    for (const Json& buffer : doc_.value("buffers", Json::array())) {
        if (!buffer.contains("uri")) {
            buffers_.push_back(bin);
            continue;
        }
        const std::string uri = buffer["uri"];
        if (uri.compare(0, 5, "data:") == 0) buffers_.push_back(base64_decode(uri.substr(uri.find(',') + 1)));
        else buffers_.push_back(slurp(folder + uri));
    }
}

std::vector<double> GltfPose::read_accessor(int index, size_t& components) const {
    const Json& a = doc_.at("accessors").at(size_t(index));
    if (a.contains("sparse")) throw std::runtime_error("sparse accessors are not read here");
    components = component_count(a.at("type"));
    const size_t count = a.at("count");
    const int type = a.at("componentType");
    const bool normalized_ints = a.value("normalized", false);
    size_t size = 0;
    switch (type) {
        case 5120: case 5121: size = 1; break;
        case 5122: case 5123: size = 2; break;
        case 5125: case 5126: size = 4; break;
        default: throw std::runtime_error("componentType " + std::to_string(type));
    }
    std::vector<double> out(count * components, 0.0);
    if (!a.contains("bufferView")) return out;  // all zeros, as the spec says
    const Json& view = doc_.at("bufferViews").at(size_t(a.at("bufferView")));
    const std::string& buffer = buffers_.at(size_t(view.at("buffer")));
    const size_t base = size_t(view.value("byteOffset", 0)) + size_t(a.value("byteOffset", 0));
    const size_t stride = view.contains("byteStride") ? size_t(view["byteStride"]) : size * components;
    for (size_t i = 0; i < count; ++i)
        for (size_t c = 0; c < components; ++c) {
            const size_t at = base + i * stride + c * size;
            if (at + size > buffer.size()) throw std::runtime_error("accessor past its buffer");
            const char* p = buffer.data() + at;
            double v = 0;
            switch (type) {
                case 5120: { int8_t x; std::memcpy(&x, p, 1); v = normalized_ints ? std::max(x / 127.0, -1.0) : x; break; }
                case 5121: { uint8_t x; std::memcpy(&x, p, 1); v = normalized_ints ? x / 255.0 : x; break; }
                case 5122: { int16_t x; std::memcpy(&x, p, 2); v = normalized_ints ? std::max(x / 32767.0, -1.0) : x; break; }
                case 5123: { uint16_t x; std::memcpy(&x, p, 2); v = normalized_ints ? x / 65535.0 : x; break; }
                case 5125: { uint32_t x; std::memcpy(&x, p, 4); v = x; break; }
                case 5126: { float x; std::memcpy(&x, p, 4); v = x; break; }
            }
            out[i * components + c] = v;
        }
    return out;
}

size_t GltfPose::clip_count() const { return doc_.value("animations", Json::array()).size(); }

std::vector<double> GltfPose::key_times(size_t clip) const {
    std::vector<double> times;
    for (const Json& s : doc_.at("animations").at(clip).at("samplers")) {
        size_t components;
        const std::vector<double> t = read_accessor(s.at("input"), components);
        times.insert(times.end(), t.begin(), t.end());
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

std::vector<Vec3> GltfPose::pose(int clip, double seconds) const {
    const Json& nodes = doc_.at("nodes");
    const size_t node_count = nodes.size();
    // Rest transforms and weights.
    std::vector<Vec3> translation(node_count, Vec3{0, 0, 0}), scale(node_count, Vec3{1, 1, 1});
    std::vector<std::array<double, 4>> rotation(node_count, {0, 0, 0, 1});
    std::vector<bool> has_matrix(node_count, false);
    std::vector<Mat4> matrix(node_count);
    std::vector<std::vector<double>> weights(node_count);
    for (size_t n = 0; n < node_count; ++n) {
        const Json& node = nodes[n];
        if (node.contains("matrix")) {
            std::vector<double> m = node["matrix"].get<std::vector<double>>();
            matrix[n] = from_column_major(m.data());
            has_matrix[n] = true;
        }
        if (node.contains("translation")) for (int i = 0; i < 3; ++i) translation[n][size_t(i)] = node["translation"][size_t(i)];
        if (node.contains("rotation")) for (int i = 0; i < 4; ++i) rotation[n][size_t(i)] = node["rotation"][size_t(i)];
        if (node.contains("scale")) for (int i = 0; i < 3; ++i) scale[n][size_t(i)] = node["scale"][size_t(i)];
        if (node.contains("weights")) {
            weights[n] = node["weights"].get<std::vector<double>>();
        } else if (node.contains("mesh")) {
            const Json& mesh = doc_.at("meshes").at(size_t(node["mesh"]));
            if (mesh.contains("weights")) weights[n] = mesh["weights"].get<std::vector<double>>();
        }
    }
    // The clip's channels override the rest values of their nodes (a node with a matrix is
    // never animated, per the spec).
    if (clip >= 0) {
        const Json& animation = doc_.at("animations").at(size_t(clip));
        for (const Json& channel : animation.at("channels")) {
            const Json& target = channel.at("target");
            if (!target.contains("node")) continue;
            const size_t n = target["node"];
            const std::string path = target.at("path");
            const Json& js = animation.at("samplers").at(size_t(channel.at("sampler")));
            Sampler s;
            size_t components;
            s.times = read_accessor(js.at("input"), components);
            s.values = read_accessor(js.at("output"), components);
            s.interpolation = js.value("interpolation", "LINEAR");
            const size_t per_key = s.interpolation == "CUBICSPLINE" ? 3 : 1;
            s.width = s.values.size() / (s.times.size() * per_key);  // weights: one per target
            const std::vector<double> v = sample(s, path == "rotation", seconds);
            if (path == "translation") translation[n] = {v[0], v[1], v[2]};
            else if (path == "rotation") rotation[n] = {v[0], v[1], v[2], v[3]};
            else if (path == "scale") scale[n] = {v[0], v[1], v[2]};
            else if (path == "weights") weights[n] = v;
        }
    }
    // Global transforms from the default scene's roots down.
    const Json& scene = doc_.at("scenes").at(size_t(doc_.value("scene", 0)));
    std::vector<Mat4> global(node_count);
    std::vector<size_t> order;  // depth first, children in order
    std::function<void(size_t, const Mat4&)> walk = [&](size_t n, const Mat4& parent) {
        const Mat4 local = has_matrix[n] ? matrix[n] : trs(translation[n], rotation[n], scale[n]);
        global[n] = parent * local;
        order.push_back(n);
        for (const Json& child : nodes[n].value("children", Json::array())) walk(child, global[n]);
    };
    for (const Json& root : scene.at("nodes")) walk(root, Mat4());

    std::vector<Vec3> out;
    for (size_t n : order) {
        const Json& node = nodes[n];
        if (!node.contains("mesh")) continue;
        // Skin matrices: joint global × inverse bind; the mesh node's own transform is ignored.
        std::vector<Mat4> joint_matrix;
        const bool skinned = node.contains("skin");
        if (skinned) {
            const Json& skin = doc_.at("skins").at(size_t(node["skin"]));
            std::vector<double> ibm;
            size_t components = 16;
            if (skin.contains("inverseBindMatrices")) ibm = read_accessor(skin["inverseBindMatrices"], components);
            const Json& joints = skin.at("joints");
            for (size_t j = 0; j < joints.size(); ++j)
                joint_matrix.push_back(global[size_t(joints[j])] *
                                       (ibm.empty() ? Mat4() : from_column_major(&ibm[j * 16])));
        }
        for (const Json& primitive : doc_.at("meshes").at(size_t(node["mesh"])).at("primitives")) {
            if (primitive.value("mode", 4) != 4) continue;  // the samples draw triangles only
            const Json& attributes = primitive.at("attributes");
            size_t c;
            std::vector<double> positions = read_accessor(attributes.at("POSITION"), c);
            const size_t count = positions.size() / 3;
            // Morph targets first (in the mesh's space), with this node's weights.
            const Json targets = primitive.value("targets", Json::array());
            for (size_t t = 0; t < targets.size() && t < weights[n].size(); ++t) {
                if (!targets[t].contains("POSITION") || weights[n][t] == 0) continue;
                const std::vector<double> delta = read_accessor(targets[t]["POSITION"], c);
                for (size_t i = 0; i < positions.size(); ++i) positions[i] += weights[n][t] * delta[i];
            }
            // Every JOINTS_k / WEIGHTS_k set.
            std::vector<std::vector<double>> joint_sets, weight_sets;
            for (int k = 0; skinned; ++k) {
                const std::string j = "JOINTS_" + std::to_string(k), w = "WEIGHTS_" + std::to_string(k);
                if (!attributes.contains(j) || !attributes.contains(w)) break;
                joint_sets.push_back(read_accessor(attributes[j], c));
                weight_sets.push_back(read_accessor(attributes[w], c));
            }
            for (size_t i = 0; i < count; ++i) {
                const Vec3 p{positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]};
                if (!skinned) {
                    out.push_back(transform_point(global[n], p));
                    continue;
                }
                double sum = 0;
                Vec3 acc{0, 0, 0};
                for (size_t set = 0; set < joint_sets.size(); ++set)
                    for (size_t k = 0; k < 4; ++k) {
                        const double w = weight_sets[set][i * 4 + k];
                        if (w == 0) continue;
                        const Vec3 q = transform_point(joint_matrix.at(size_t(joint_sets[set][i * 4 + k])), p);
                        for (int a = 0; a < 3; ++a) acc[size_t(a)] += w * q[size_t(a)];
                        sum += w;
                    }
                if (sum > 0) {
                    for (double& a : acc) a /= sum;  // weights divided by their sum, as viewers do
                    out.push_back(acc);
                } else {
                    out.push_back(transform_point(global[n], p));  // no influence: README binds it to its node
                }
            }
        }
    }
    return out;
}

}  // namespace pose_check
