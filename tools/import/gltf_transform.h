// gltf_transform.h — node transforms: 4x4 matrices as glTF stores them, and what they do to
// positions and normals.
//
// Composition runs in double so a deep node hierarchy does not collect float rounding; only the
// transformed positions are narrowed to float, once.
#pragma once

#include "polygon_soup.h"

namespace inkbake {
namespace gltf {

// Column-major, like glTF's node.matrix: element (row r, column c) is m[c * 4 + r].
struct Mat4 {
    double m[16];
};

Mat4 identity_matrix();
Mat4 multiply(const Mat4& a, const Mat4& b);  // a * b: b applies first

// glTF's local transform T * R * S, with the rotation given as a quaternion (x, y, z, w).
// A quaternion of zero length counts as no rotation; others are normalized first.
Mat4 compose_trs(const double translation[3], const double rotation_xyzw[4], const double scale[3]);

Vec3f transform_point(const Mat4& matrix, const Vec3f& p);

// What a transform does to surface normals: the inverse transpose of its upper 3x3, stored as
// the cofactor matrix with the sign of the determinant folded in, so it is defined (and points
// the right way) for every matrix, singular ones included.
struct NormalMatrix {
    double m[9];  // row-major 3x3
};

NormalMatrix normal_matrix(const Mat4& matrix);

// The transformed normal, normalized when it has a finite nonzero length, else as computed.
Vec3f transform_normal(const NormalMatrix& matrix, const Vec3f& n);

// Determinant of the upper 3x3. Negative: the transform mirrors, so triangle winding flips.
double linear_determinant(const Mat4& matrix);

// The nearest float, with values beyond float's range made infinite explicitly (converting an
// out-of-range double to float is undefined behaviour in C++).
float narrow_to_float(double value);

}  // namespace gltf
}  // namespace inkbake
