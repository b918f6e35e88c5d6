// direction_field.cpp — the connection Laplacian, its sparse Hermitian factorization (CHOLMOD's
// supernodal Cholesky on complex numbers, through Eigen), one solve, and the directions it encodes.
#include "direction_field.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <cmath>
#include <complex>

#include "mesh_measures.h"

namespace inkbake {
namespace {

using Complex = std::complex<double>;

// Angle of `v` in a tangent frame.
double angle_in(const TangentFrame& f, const Vec3d& v) { return std::atan2(dot(v, f.e2), dot(v, f.e1)); }

// Levi-Civita transport from vertex i to j, discretized as the minimal rotation taking n_i to
// n_j: a tangent vector at angle phi in frame i arrives at angle phi + delta in frame j. Returns
// false when the normals are opposite (no such rotation).
bool transport_angle(const Vec3d& ni, const TangentFrame& fi, const Vec3d& nj, const TangentFrame& fj, double& delta) {
    const double c = dot(ni, nj);
    if (!(c > -0.999)) return false;
    const Vec3d moved = fi.e1 - (dot(fi.e1, nj) / (1 + c)) * (ni + nj);
    delta = angle_in(fj, moved);
    return true;
}

}  // namespace

DirectionField smooth_direction_field(const std::vector<emesh::Vertex>& vertices,
                                      const std::vector<emesh::Triangle>& triangles,
                                      const std::vector<PrincipalCurvature>& curvature,
                                      const DirectionFieldOptions& options) {
    const size_t nv = vertices.size();
    const int n = options.symmetry;
    std::vector<Vec3d> normals(nv);
    std::vector<TangentFrame> frames(nv);
    for (size_t i = 0; i < nv; ++i) {
        normals[i] = normal_of(vertices, uint32_t(i));
        frames[i] = tangent_frame(normals[i]);
    }
    const std::vector<std::array<double, 3>> areas = mixed_corner_areas(vertices, triangles);
    const std::vector<std::array<double, 3>> cot = corner_cotangents(vertices, triangles);
    VertexMasses masses = lumped_masses(areas, triangles, nv);
    std::vector<double>& mass = masses.mass;
    const double total_area = masses.total_area;
    const double length = options.smoothing * std::sqrt(total_area);
    const double shift = length > 0 ? 1.0 / (length * length) : 0.0;

    // Triplets of A + shift * M; setFromTriplets sums the two triangles' halves of each edge.
    // Negative cotangents (obtuse angles) are clamped to 0 per triangle: the connection
    // Laplacian then stays positive semi-definite on any mesh, so the shifted matrix is definite.
    std::vector<Eigen::Triplet<Complex>> entries;
    entries.reserve(triangles.size() * 12 + nv);
    constexpr double kMaxCot = 1e4;  // slivers: bounded, so one triangle cannot swamp a vertex
    for (size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const double w = 0.5 * std::fmin(std::fmax(cot[t][size_t(k)], 0.0), kMaxCot);
            if (!(w > 0)) continue;
            uint32_t i = triangles[t].v[(k + 1) % 3], j = triangles[t].v[(k + 2) % 3];
            if (i > j) std::swap(i, j);  // both triangles of an edge compute the same transport
            double delta;
            if (!transport_angle(normals[i], frames[i], normals[j], frames[j], delta)) continue;
            const Complex rho = std::polar(1.0, n * delta);  // u_j ~ rho u_i
            entries.emplace_back(i, i, w);
            entries.emplace_back(j, j, w);
            entries.emplace_back(j, i, -w * rho);
            entries.emplace_back(i, j, -w * std::conj(rho));
        }
    Eigen::VectorXcd rhs(nv);
    for (size_t i = 0; i < nv; ++i) {
        entries.emplace_back(i, i, shift * mass[i]);
        const double theta = angle_in(frames[i], curvature[i].d1);
        rhs[Eigen::Index(i)] = mass[i] * std::fabs(curvature[i].k1 - curvature[i].k2) * std::polar(1.0, n * theta);
    }
    Eigen::SparseMatrix<Complex> system{Eigen::Index(nv), Eigen::Index(nv)};
    system.setFromTriplets(entries.begin(), entries.end());
    entries = {};

    // One sparse factorization: exact and deterministic. CHOLMOD's supernodal factorization
    // (with its fill-reducing ordering) replaced Eigen's SimplicialLDLT, which took 84 s of a
    // 92 s bake on an 834k-vertex subdivided scan; conjugate gradients with a Jacobi
    // preconditioner were tried and converged more slowly at this shift.
    Eigen::VectorXcd u = Eigen::VectorXcd::Zero(Eigen::Index(nv));
    if (rhs.squaredNorm() > 0) {
        Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> solver;
        solver.compute(system);
        if (solver.info() == Eigen::Success) u = solver.solve(rhs);
    }

    DirectionField out;
    out.directions.resize(nv);
    double largest = 0;
    for (Eigen::Index i = 0; i < u.size(); ++i) largest = std::fmax(largest, std::abs(u[i]));
    for (size_t i = 0; i < nv; ++i) {
        const Complex ui = u[Eigen::Index(i)];
        const Vec3d& d1 = curvature[i].d1;
        // A zero (or non-finite) u carries no direction: fall back on the k1 direction.
        if (!(std::abs(ui) > 1e-12 * largest) || !std::isfinite(std::abs(ui))) {
            out.directions[i] = d1;
            ++out.undirected;
            continue;
        }
        double phi = std::arg(ui) / n;
        if (n == 4) {
            // Of the four equivalent directions, store the one nearest k1's: where the field is
            // aligned the stored direction is then the principal one, not an arbitrary branch.
            const double theta = angle_in(frames[i], d1);
            phi += std::round((theta - phi) / (M_PI / 2)) * (M_PI / 2);
        }
        out.directions[i] = std::cos(phi) * frames[i].e1 + std::sin(phi) * frames[i].e2;
    }
    return out;
}

}  // namespace inkbake
