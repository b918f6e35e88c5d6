// gltf_transform.cpp — matrix arithmetic for node transforms.
#include "gltf_transform.h"

#include <cfloat>
#include <cmath>
#include <limits>

namespace inkbake {
namespace gltf {

Mat4 identity_matrix() {
    Mat4 result{};
    result.m[0] = result.m[5] = result.m[10] = result.m[15] = 1.0;
    return result;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 result{};
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) {
            double sum = 0.0;
            for (int k = 0; k < 4; ++k) sum += a.m[k * 4 + row] * b.m[column * 4 + k];
            result.m[column * 4 + row] = sum;
        }
    }
    return result;
}

Mat4 compose_trs(const double translation[3], const double rotation_xyzw[4],
                 const double scale[3]) {
    double x = rotation_xyzw[0], y = rotation_xyzw[1], z = rotation_xyzw[2], w = rotation_xyzw[3];
    const double length = std::sqrt(x * x + y * y + z * z + w * w);
    if (length > 0.0 && std::isfinite(length)) {
        x /= length, y /= length, z /= length, w /= length;
    } else {
        x = y = z = 0.0, w = 1.0;
    }
    // The rotation matrix of a unit quaternion, its columns scaled by S, then T in column 3.
    const double r[9] = {
        1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),      // column 0
        2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),      // column 1
        2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y),  // column 2
    };
    Mat4 result = identity_matrix();
    for (int column = 0; column < 3; ++column) {
        for (int row = 0; row < 3; ++row) {
            result.m[column * 4 + row] = r[column * 3 + row] * scale[column];
        }
        result.m[12 + column] = translation[column];
    }
    return result;
}

float narrow_to_float(double value) {
    if (value > static_cast<double>(FLT_MAX)) return std::numeric_limits<float>::infinity();
    if (value < -static_cast<double>(FLT_MAX)) return -std::numeric_limits<float>::infinity();
    return static_cast<float>(value);  // NaN stays NaN
}

namespace {

// m * v, where a zero coefficient contributes nothing even when v is infinite. Without this an
// identity or axis-swapping transform would turn (inf, 1, 2) into (inf, NaN, NaN); with it,
// non-finite input values stay in their own coordinates, as read.
double term(double m, double v) { return m == 0.0 ? 0.0 : m * v; }

}  // namespace

Vec3f transform_point(const Mat4& matrix, const Vec3f& p) {
    const double* m = matrix.m;
    const double x = p.x, y = p.y, z = p.z;
    // glTF node transforms are affine; the bottom row is not applied (no projective divide).
    return {narrow_to_float(term(m[0], x) + term(m[4], y) + term(m[8], z) + m[12]),
            narrow_to_float(term(m[1], x) + term(m[5], y) + term(m[9], z) + m[13]),
            narrow_to_float(term(m[2], x) + term(m[6], y) + term(m[10], z) + m[14])};
}

double linear_determinant(const Mat4& matrix) {
    const double* m = matrix.m;
    // Columns a = m[0..2], b = m[4..6], c = m[8..10]; det = a . (b x c).
    return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) +
           m[8] * (m[1] * m[6] - m[2] * m[5]);
}

NormalMatrix normal_matrix(const Mat4& matrix) {
    auto at = [&](int row, int column) { return matrix.m[column * 4 + row]; };
    // cofactor(A) = det(A) * inverse(A)^T. Multiplying by sign(det) keeps the direction of
    // inverse(A)^T without dividing by a determinant that may be zero.
    NormalMatrix result{};
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            const int r0 = (row + 1) % 3, r1 = (row + 2) % 3;
            const int c0 = (column + 1) % 3, c1 = (column + 2) % 3;
            result.m[row * 3 + column] = at(r0, c0) * at(r1, c1) - at(r0, c1) * at(r1, c0);
        }
    }
    if (linear_determinant(matrix) < 0.0) {
        for (double& value : result.m) value = -value;
    }
    return result;
}

Vec3f transform_normal(const NormalMatrix& matrix, const Vec3f& n) {
    const double* m = matrix.m;
    double x = term(m[0], n.x) + term(m[1], n.y) + term(m[2], n.z);
    double y = term(m[3], n.x) + term(m[4], n.y) + term(m[5], n.z);
    double z = term(m[6], n.x) + term(m[7], n.y) + term(m[8], n.z);
    const double length = std::sqrt(x * x + y * y + z * z);
    if (length > 0.0 && std::isfinite(length)) {
        x /= length, y /= length, z /= length;
    }
    return {narrow_to_float(x), narrow_to_float(y), narrow_to_float(z)};
}

}  // namespace gltf
}  // namespace inkbake
