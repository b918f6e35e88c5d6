// Which way drawn strokes run, measured in the picture, and which way the baked field runs on
// screen, read from the file: what the marks and hatch tests compare. The test surface is a tube
// (make_tilted_tube) seen orthographically from +Z, where both are simple: a pixel's surface
// point is where the pixel's ray meets the cylinder, and a world direction (x, y, z) is the image
// direction (x, -y).
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "emesh.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {

constexpr double kTubeTiltDeg = 30;
constexpr double kTubeHalfLength = 1.5;

// The tube, baked by inkbake with a field (and seeds when marks > 0); empty when inkbake is missing.
inline std::string bake_tube(const std::string& name, int marks) {
    if (!file_exists(inkbake_path())) return "";
    const std::string obj = scratch_dir() + name + ".obj", out = scratch_dir() + name + ".emesh";
    write_obj(obj, {make_tilted_tube(48, 12, kTubeHalfLength, kTubeTiltDeg)});
    std::vector<std::string> args = {obj, "-o", out, "-q", "--field"};
    if (marks > 0) args.insert(args.end(), {"--marks", std::to_string(marks)});
    const RunResult run = run_program(inkbake_path(), args);
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    return run.exit_code == 0 ? out : "";
}

// An undirected image direction, as an angle in [0, 180) degrees (image x right, y down).
inline double line_angle_deg(double dx, double dy) {
    double a = std::atan2(dy, dx) * 180 / 3.14159265358979323846;
    while (a < 0) a += 180;
    while (a >= 180) a -= 180;
    return a;
}
// The angle between two undirected directions, in [0, 90].
inline double line_difference_deg(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 180.0);
    return d > 90 ? 180 - d : d;
}

// The baked field on screen: the FELD direction of the front-facing vertex nearest to the tube
// point under each pixel, read from the file itself.
class ProjectedField {
public:
    explicit ProjectedField(const std::string& file) {
        std::ifstream in(file, std::ios::binary);
        bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        ok_ = !emesh::open(bytes_.data(), bytes_.size(), view_) && view_.field.size == view_.vertices.size &&
              view_.vertices.size > 0;
        if (!ok_) return;
        // The ortho camera: bounds center and radius as SPEC.md defines them.
        double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
        for (const emesh::Vertex& v : view_.vertices)
            for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(v.position[k])), hi[k] = std::max(hi[k], double(v.position[k]));
        for (int k = 0; k < 3; ++k) center_[k] = 0.5 * (lo[k] + hi[k]);
        for (const emesh::Vertex& v : view_.vertices) {
            double d2 = 0;
            for (int k = 0; k < 3; ++k) d2 += (v.position[k] - center_[k]) * (v.position[k] - center_[k]);
            radius_ = std::max(radius_, std::sqrt(d2));
        }
    }
    bool ok() const { return ok_; }
    const emesh::View& view() const { return view_; }

    // The world point (x, y) under pixel (px, py) of a 256 x 256 picture at --fit 0.9.
    void world_at(double px, double py, double& x, double& y) const {
        const double scale = 0.9 * 128 / radius_;
        x = center_[0] + (px - 128) / scale;
        y = center_[1] - (py - 128) / scale;
    }
    // The field's image angle at pixel (px, py); false off the tube's front.
    bool angle_at(double px, double py, double& angle) const {
        double x, y;
        world_at(px, py, x, y);
        const double t = kTubeTiltDeg * 3.14159265358979323846 / 180;
        // Distance from the axis (through the origin along (-sin t, cos t, 0)) within the image plane.
        const double across = x * std::cos(t) + y * std::sin(t), along = -x * std::sin(t) + y * std::cos(t);
        if (std::abs(across) > 0.9 || std::abs(along) > kTubeHalfLength - 0.1) return false;
        const double z = std::sqrt(1 - across * across);  // the front of the unit cylinder
        double best = 1e30;
        size_t nearest = 0;
        for (size_t v = 0; v < view_.vertices.size; ++v) {
            const float* p = view_.vertices.data[v].position;
            if (view_.vertices.data[v].normal[2] <= 0) continue;
            const double d2 = (p[0] - x) * (p[0] - x) + (p[1] - y) * (p[1] - y) + (p[2] - z) * (p[2] - z);
            if (d2 < best) best = d2, nearest = v;
        }
        const float* d = view_.field.data[nearest].direction;
        if (std::hypot(d[0], d[1]) < 0.3) return false;  // nearly toward the viewer: no screen direction
        angle = line_angle_deg(d[0], -d[1]);
        return true;
    }

private:
    std::vector<uint8_t> bytes_;
    emesh::View view_;
    bool ok_ = false;
    double center_[3] = {0, 0, 0};
    double radius_ = 0;
};

// The dominant direction of the ink's edges in a square patch: the structure tensor of the ink
// mask, smoothed first (a 5 x 5 Gaussian, sigma 1.2 pixels: on the bare binary mask the gradients
// of thin aliased lines lean toward the pixel grid's diagonals), whose main eigenvector is across
// the strokes. `coherence` is 0 for no preferred direction and 1 for parallel strokes; `energy`
// is the summed squared gradient.
struct PatchDirection {
    double angle = 0;  // of the strokes, [0, 180)
    double coherence = 0;
    double energy = 0;
};
inline PatchDirection stroke_direction(const Picture& p, int x0, int y0, int side) {
    const int margin = 3, n = side + 2 * margin;
    double weight[5];
    double weight_sum = 0;
    for (int k = 0; k < 5; ++k) weight_sum += weight[k] = std::exp(-(k - 2) * (k - 2) / (2 * 1.2 * 1.2));
    std::vector<double> ink(size_t(n) * n), rows(size_t(n) * n, 0.0), smooth(size_t(n) * n, 0.0);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) ink[size_t(y) * n + x] = p.is_ink(x0 - margin + x, y0 - margin + y);
    for (int y = 0; y < n; ++y)
        for (int x = 2; x < n - 2; ++x)
            for (int k = 0; k < 5; ++k) rows[size_t(y) * n + x] += weight[k] / weight_sum * ink[size_t(y) * n + x + k - 2];
    for (int y = 2; y < n - 2; ++y)
        for (int x = 0; x < n; ++x)
            for (int k = 0; k < 5; ++k) smooth[size_t(y) * n + x] += weight[k] / weight_sum * rows[size_t(y + k - 2) * n + x];
    double jxx = 0, jxy = 0, jyy = 0;
    for (int y = margin; y < margin + side; ++y)
        for (int x = margin; x < margin + side; ++x) {
            const double gx = 0.5 * (smooth[size_t(y) * n + x + 1] - smooth[size_t(y) * n + x - 1]);
            const double gy = 0.5 * (smooth[size_t(y + 1) * n + x] - smooth[size_t(y - 1) * n + x]);
            jxx += gx * gx, jxy += gx * gy, jyy += gy * gy;
        }
    PatchDirection out;
    out.energy = jxx + jyy;
    if (out.energy <= 0) return out;
    out.coherence = std::sqrt((jxx - jyy) * (jxx - jyy) + 4 * jxy * jxy) / out.energy;
    const double across = 0.5 * std::atan2(2 * jxy, jxx - jyy);  // radians, of the gradients
    out.angle = line_angle_deg(-std::sin(across), std::cos(across));
    return out;
}

}  // namespace inkfin_test
