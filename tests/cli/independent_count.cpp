// independent_count.cpp — std::map and std::istringstream: slow, obvious, and independent.
//
// No triangulation is done: a polygon of n distinct vertices gives n-2 triangles and n-3
// diagonals, each a new edge inside the polygon with two triangles on it, whichever way a
// converter splits it. So this count also fails a converter whose diagonals collide with other
// edges (which would make non-manifold edges out of a manifold polygon mesh).
#include "independent_count.h"

#include <array>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cli_test {
namespace {

using Position = std::array<float, 3>;

struct Counter {
    std::map<Position, uint32_t> welded;
    std::vector<uint32_t> weld_of;  // file vertex -> welded id
    std::set<uint32_t> used;
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_faces;
    uint64_t triangles = 0;

    void add_position(float x, float y, float z) {
        Position p{x + 0.0f, y + 0.0f, z + 0.0f};  // + 0.0f turns -0 into +0
        auto it = welded.emplace(p, uint32_t(welded.size())).first;
        weld_of.push_back(it->second);
    }
    uint64_t diagonals = 0;

    void add_polygon(const std::vector<uint32_t>& corners) {
        std::vector<uint32_t> w;
        for (uint32_t c : corners) w.push_back(weld_of[c]);
        if (std::set<uint32_t>(w.begin(), w.end()).size() != w.size()) {
            // Repeated vertices: the real meshes have none but triangles of a repeated vertex.
            if (w.size() == 3) return;
            throw std::runtime_error("polygon with a repeated vertex: not counted independently");
        }
        triangles += w.size() - 2;
        diagonals += w.size() - 3;
        for (size_t k = 0; k < w.size(); ++k) {
            used.insert(w[k]);
            const uint32_t a = w[k], b = w[(k + 1) % w.size()];
            ++edge_faces[{std::min(a, b), std::max(a, b)}];
        }
    }
    MeshCounts result() const {
        MeshCounts c;
        c.vertices = used.size();
        c.triangles = triangles;
        c.edges = edge_faces.size() + diagonals;
        for (const auto& [edge, faces] : edge_faces) {
            c.boundary_edges += faces == 1;
            c.nonmanifold_edges += faces > 2;
        }
        return c;
    }
};

bool count_obj(std::istream& in, Counter& c) {
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string tag;
        s >> tag;
        if (tag == "v") {
            float x, y, z;
            s >> x >> y >> z;
            c.add_position(x, y, z);
        } else if (tag == "f") {
            std::vector<uint32_t> corners;
            std::string corner;
            while (s >> corner) {
                long i = std::stol(corner.substr(0, corner.find('/')));
                corners.push_back(uint32_t(i < 0 ? long(c.weld_of.size()) + i : i - 1));
            }
            c.add_polygon(corners);
        }
    }
    return true;
}

bool count_ascii_ply(std::istream& in, Counter& c, std::string& error) {
    std::string line, format;
    long vertices = 0, faces = 0;
    std::vector<std::string> vertex_props;
    std::string element;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream s(line);
        std::string word;
        s >> word;
        if (word == "format") s >> format;
        if (word == "element") {
            s >> element;
            if (element == "vertex") s >> vertices;
            if (element == "face") s >> faces;
        }
        if (word == "property" && element == "vertex") {
            std::string type, name;
            s >> type >> name;
            vertex_props.push_back(name);
        }
        if (word == "end_header") break;
    }
    if (format != "ascii") {
        error = "only ASCII PLY is counted independently";
        return false;
    }
    for (long i = 0; i < vertices && std::getline(in, line); ++i) {
        std::istringstream s(line);
        std::map<std::string, float> v;
        for (const std::string& name : vertex_props) s >> v[name];
        c.add_position(v["x"], v["y"], v["z"]);
    }
    for (long i = 0; i < faces && std::getline(in, line); ++i) {
        std::istringstream s(line);
        size_t n;
        s >> n;
        std::vector<uint32_t> corners(n);
        for (size_t k = 0; k < n; ++k) s >> corners[k];
        c.add_polygon(corners);
    }
    return true;
}

}  // namespace

bool count_mesh_file(const std::string& path, MeshCounts& counts, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot open";
        return false;
    }
    Counter c;
    const std::string ext = path.substr(path.rfind('.') + 1);
    bool ok = false;
    if (ext == "obj") ok = count_obj(in, c);
    else if (ext == "ply") ok = count_ascii_ply(in, c, error);
    else error = "unhandled extension ." + ext;
    if (ok) counts = c.result();
    return ok;
}

}  // namespace cli_test
