// smoothed_normals.cpp — one sparse factorization and solve per scale (CHOLMOD's supernodal
// Cholesky through Eigen, as the direction field does), three right-hand sides each.
#include "smoothed_normals.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <cmath>
#include <cstdlib>

#include "mesh_measures.h"

namespace inkbake {

bool parse_simplify_scales(const std::string& text, std::vector<float>& scales, std::string& problem) {
    std::vector<float> parsed;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const std::string which = "scale " + std::to_string(parsed.size() + 1);
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) {
            problem = which + " (\"" + item + "\") is not a number";
            return false;
        }
        if (!(float(v) > 0 && v <= 10)) {  // the float the file stores: 1e-50 is 0 there
            problem = which + " (" + item + ") is not above 0 and at most 10 model radii";
            return false;
        }
        if (!parsed.empty() && !(float(v) > parsed.back())) {
            problem = which + " (" + item + ") is not above scale " + std::to_string(parsed.size()) + ": the scales increase";
            return false;
        }
        parsed.push_back(float(v));
        if (parsed.size() > emesh::kMaxSmoothedLevels) {
            problem = "more than " + std::to_string(emesh::kMaxSmoothedLevels) + " scales";
            return false;
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    scales = std::move(parsed);
    return true;
}

std::vector<uint32_t> smoothed_normals(const std::vector<emesh::Vertex>& vertices,
                                       const std::vector<emesh::Triangle>& triangles, const std::vector<float>& scales,
                                       double radius) {
    const size_t nv = vertices.size();
    std::vector<uint32_t> out;
    out.reserve(nv * scales.size());
    if (nv == 0) return out;

    const std::vector<std::array<double, 3>> areas = mixed_corner_areas(vertices, triangles);
    const std::vector<std::array<double, 3>> cot = corner_cotangents(vertices, triangles);
    VertexMasses masses = lumped_masses(areas, triangles, nv);
    std::vector<double>& mass = masses.mass;
    const double total_area = masses.total_area;
    // A vertex of zero-area triangles only still needs a positive diagonal.
    const double mass_floor = 1e-12 * (total_area > 0 ? total_area : 1.0) / double(nv);
    Eigen::MatrixX3d rhs(Eigen::Index(nv), 3);
    for (size_t i = 0; i < nv; ++i) {
        mass[i] = std::fmax(mass[i], mass_floor);
        for (int c = 0; c < 3; ++c) rhs(Eigen::Index(i), c) = mass[i] * double(vertices[i].normal[c]);
    }

    // The Laplacian's off-diagonal weights, one triplet per triangle side: setFromTriplets adds
    // an edge's two halves.
    constexpr double kMaxCot = 1e4;  // slivers: bounded, so one triangle cannot swamp a vertex
    std::vector<Eigen::Triplet<double>> laplacian;
    laplacian.reserve(triangles.size() * 12);
    for (size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const double w = 0.5 * std::fmin(std::fmax(cot[t][size_t(k)], 0.0), kMaxCot);
            if (!(w > 0)) continue;
            const uint32_t i = triangles[t].v[(k + 1) % 3], j = triangles[t].v[(k + 2) % 3];
            laplacian.emplace_back(i, i, w);
            laplacian.emplace_back(j, j, w);
            laplacian.emplace_back(i, j, -w);
            laplacian.emplace_back(j, i, -w);
        }
    Eigen::SparseMatrix<double> stiffness{Eigen::Index(nv), Eigen::Index(nv)};
    stiffness.setFromTriplets(laplacian.begin(), laplacian.end());
    laplacian = {};
    Eigen::SparseMatrix<double> mass_matrix{Eigen::Index(nv), Eigen::Index(nv)};
    {
        std::vector<Eigen::Triplet<double>> diagonal;
        diagonal.reserve(nv);
        for (size_t i = 0; i < nv; ++i) diagonal.emplace_back(i, i, mass[i]);
        mass_matrix.setFromTriplets(diagonal.begin(), diagonal.end());
    }

    // Every scale's matrix has the same pattern: one symbolic analysis (the fill-reducing
    // ordering, a large part of the cost on a big mesh), then a numeric factorization per scale.
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
    bool analyzed = false;
    for (float scale : scales) {
        const double length = double(scale) * radius;
        const double time = 0.5 * length * length;
        Eigen::SparseMatrix<double> system = mass_matrix + time * stiffness;
        if (!analyzed) solver.analyzePattern(system), analyzed = true;
        solver.factorize(system);
        Eigen::MatrixX3d smooth = rhs;  // a failed factorization leaves the normals as they are
        if (solver.info() == Eigen::Success) {
            Eigen::MatrixX3d solved = solver.solve(rhs);
            if (solver.info() == Eigen::Success) smooth = solved;
        }
        for (size_t i = 0; i < nv; ++i) {
            const Eigen::Index r = Eigen::Index(i);
            const double len = std::sqrt(smooth.row(r).squaredNorm());
            float n[3];
            // Smoothing averages; a normal that shrank to almost nothing (opposite sides of a
            // thin sheet cancelling) points nowhere in particular: keep the vertex's own.
            if (len > 1e-3 && std::isfinite(len)) {
                for (int c = 0; c < 3; ++c) n[c] = float(smooth(r, c) / len);
            } else {
                for (int c = 0; c < 3; ++c) n[c] = vertices[i].normal[c];
            }
            out.push_back(emesh::encode_octahedral(n));
        }
    }
    return out;
}

}  // namespace inkbake
