// The view conventions of docs/conventions.md, written out again for the tests (not shared with
// the runtime, so a mistake in one shows up as a failure against the other).
#pragma once

#include <algorithm>
#include <cmath>

namespace inkfin_test {

struct Vec3 {
    double x, y, z;
};
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

struct Pixel {
    double x, y;  // image pixels, origin at the top-left corner, y down
};

// Where a world point lands in a width x height image for --view az,el and --fit fit, the
// model's bounding-box center `center` and radius `radius`.
struct ViewProjector {
    Vec3 center;
    double radius;
    double azimuth_deg, elevation_deg, fit;
    bool ortho;
    int width, height;

    Pixel operator()(Vec3 p) const {
        const double kPi = 3.14159265358979323846;
        const double az = azimuth_deg * kPi / 180, el = elevation_deg * kPi / 180;
        const Vec3 toward{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
        const Vec3 up{-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el)};
        const Vec3 right = cross(up, toward);
        const double half_short = std::min(width, height) / 2.0;
        double sx, sy;  // in units of half the shorter side
        if (ortho) {
            const Vec3 d = p - center;
            sx = dot(d, right) * fit / radius;
            sy = dot(d, up) * fit / radius;
        } else {
            // The sphere of radius radius / fit touches a frustum whose shorter side spans 30 degrees.
            const double half_fov = 15.0 * kPi / 180;
            const Vec3 eye = center + (radius / fit / std::sin(half_fov)) * toward;
            const Vec3 d = p - eye;
            const double depth = -dot(d, toward);
            sx = dot(d, right) / (depth * std::tan(half_fov));
            sy = dot(d, up) / (depth * std::tan(half_fov));
        }
        return {width / 2.0 + sx * half_short, height / 2.0 - sy * half_short};
    }
};

inline double distance_to_segment(Pixel p, Pixel a, Pixel b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double length2 = dx * dx + dy * dy;
    double t = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
    return std::sqrt(ex * ex + ey * ey);
}

}  // namespace inkfin_test
