// sampler.cpp: one sampler at one time (SPEC.md, SAMP; glTF 2.0 § animations): which two keys
// bracket the time, then STEP, LINEAR (slerp for rotations) or CUBICSPLINE between them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "sample_values.h"

namespace inkfin::anim {
namespace detail {
namespace {

using emesh::Interpolation;

// Scales a quaternion (or any vector) to unit length; a zero one stays as it is (the caller's
// data was bad, and a NaN would spread to every vertex the node moves).
void normalize(double* v, uint32_t n) {
    double length_squared = 0;
    for (uint32_t i = 0; i < n; ++i) length_squared += v[i] * v[i];
    if (!(length_squared > 0)) return;
    const double inverse = 1.0 / std::sqrt(length_squared);
    for (uint32_t i = 0; i < n; ++i) v[i] *= inverse;
}

// Between unit quaternions a and b at u in [0, 1], the short way: q and -q are one rotation, so
// with a negative dot product b is negated, else the path would turn the long way round.
void slerp(const double* a, const double* b_in, double u, double* out) {
    double b[4] = {b_in[0], b_in[1], b_in[2], b_in[3]};
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (dot < 0) {
        for (double& c : b) c = -c;
        dot = -dot;
    }
    double wa = 1 - u, wb = u;
    // Nearly equal keys: sin(theta) vanishes and the lerp is exact to double rounding.
    if (dot < 1 - 1e-12) {
        const double theta = std::acos(std::min(dot, 1.0));
        const double s = std::sin(theta);
        wa = std::sin((1 - u) * theta) / s;
        wb = std::sin(u * theta) / s;
    }
    for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * b[i];
    normalize(out, 4);
}

}  // namespace

bool sample_values(const Rig& rig, const emesh::Sampler& sampler, bool rotation, double seconds,
                   std::vector<double>& out) {
    out.clear();
    const uint64_t n = sampler.key_count, c = sampler.components;
    const bool cubic = sampler.interpolation == uint32_t(Interpolation::cubic_spline);
    // Per key: one value, or CUBICSPLINE's in-tangent, value, out-tangent (glTF's order).
    const uint64_t per_key = cubic ? 3 * c : c;
    // n and c come from the file: n · (1 + per_key) may not fit 64 bits, so the bound on the
    // sampler's floats (SPEC.md) is tested as (1 + per_key) > remaining / n, which is the same.
    if (n == 0 || c == 0 || (rotation && c != 4) || sampler.first_float > rig.keys.size() ||
        1 + per_key > (rig.keys.size() - sampler.first_float) / n)
        return false;
    const float* times = rig.keys.data() + sampler.first_float;
    const float* values = times + n;
    // Key k's value (skipping its in-tangent for CUBICSPLINE), its tangents.
    auto value = [&](uint64_t k) { return values + k * per_key + (cubic ? c : 0); };
    auto in_tangent = [&](uint64_t k) { return values + k * per_key; };
    auto out_tangent = [&](uint64_t k) { return values + k * per_key + 2 * c; };
    out.resize(c);
    auto copy_key = [&](uint64_t k) {
        for (uint64_t i = 0; i < c; ++i) out[i] = value(k)[i];
        if (rotation) normalize(out.data(), 4);
    };

    // Key times are f32, so the time is placed among them as the f32 it rounds to: `--time 0.1`
    // is then exactly at a key stored as 0.1f (the double 0.1 lies just below it, and STEP would
    // give the key before). A time past float's range is past every key.
    const float at = std::fabs(seconds) > double(std::numeric_limits<float>::max())
                         ? std::copysign(std::numeric_limits<float>::infinity(), float(seconds > 0 ? 1 : -1))
                         : float(seconds);
    // Clamped: the first value up to the first key (a NaN time too), the last from the last.
    if (!(at > times[0])) {
        copy_key(0);
        return true;
    }
    if (at >= times[n - 1]) {
        copy_key(n - 1);
        return true;
    }
    // k: the last key at or before the time, so a time exactly at key k + 1 finds k + 1 (STEP
    // takes that key's value there, as SPEC.md says).
    const uint64_t k = uint64_t(std::upper_bound(times, times + n, at) - times) - 1;
    const double t0 = times[k], t1 = times[k + 1];
    const double interval = t1 - t0;
    // In double from here; clamped, as the f32 rounding may put `seconds` a hair outside [t0, t1].
    // (Times out of order, which the validator refuses, give u = 0 rather than a division by 0.)
    const double u = interval > 0 ? std::clamp((seconds - t0) / interval, 0.0, 1.0) : 0.0;

    if (sampler.interpolation == uint32_t(Interpolation::step)) {
        copy_key(k);
        return true;
    }
    if (!cubic) {
        if (rotation) {
            double a[4], b[4];
            for (int i = 0; i < 4; ++i) {
                a[i] = value(k)[i];
                b[i] = value(k + 1)[i];
            }
            normalize(a, 4);  // slerp is defined between unit quaternions
            normalize(b, 4);
            slerp(a, b, u, out.data());
        } else {
            for (uint64_t i = 0; i < c; ++i) out[i] = (1 - u) * value(k)[i] + u * double(value(k + 1)[i]);
        }
        return true;
    }
    // The cubic Hermite basis; the tangents are per second, so they are scaled by the interval
    // to the unit parameter u (glTF 2.0, Appendix C).
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
    const double h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    for (uint64_t i = 0; i < c; ++i) {
        out[i] = h00 * value(k)[i] + h10 * interval * out_tangent(k)[i] + h01 * value(k + 1)[i] +
                 h11 * interval * in_tangent(k + 1)[i];
    }
    if (rotation) normalize(out.data(), 4);
    return true;
}

}  // namespace detail

namespace {

// Whether a rotation channel of the rig names sampler index `index`.
bool rotation_sampler(const Rig& rig, size_t index) {
    for (const emesh::Channel& channel : rig.channels) {
        if (channel.sampler == index && channel.path == uint32_t(emesh::ChannelPath::rotation)) return true;
    }
    return false;
}

bool same_record(const emesh::Sampler& a, const emesh::Sampler& b) {
    return a.interpolation == b.interpolation && a.key_count == b.key_count &&
           a.first_float == b.first_float && a.components == b.components;
}

std::vector<float> rounded(const std::vector<double>& values) {
    return std::vector<float>(values.begin(), values.end());
}

}  // namespace

std::vector<float> sample(const Rig& rig, const emesh::Sampler& sampler, emesh::ChannelPath path,
                          double seconds) {
    std::vector<double> values;
    detail::sample_values(rig, sampler, path == emesh::ChannelPath::rotation, seconds, values);
    return rounded(values);
}

std::vector<float> sample(const Rig& rig, const emesh::Sampler& sampler, double seconds) {
    bool rotation = false;
    const emesh::Sampler* first = rig.samplers.data();
    // std::less: comparing pointers into different arrays is only defined through it.
    const bool inside = !rig.samplers.empty() && !std::less<const emesh::Sampler*>()(&sampler, first) &&
                        std::less<const emesh::Sampler*>()(&sampler, first + rig.samplers.size());
    if (inside) {
        rotation = rotation_sampler(rig, size_t(&sampler - first));
    } else {
        for (size_t i = 0; i < rig.samplers.size() && !rotation; ++i)
            rotation = same_record(rig.samplers[i], sampler) && rotation_sampler(rig, i);
    }
    std::vector<double> values;
    detail::sample_values(rig, sampler, rotation, seconds, values);
    return rounded(values);
}

}  // namespace inkfin::anim
