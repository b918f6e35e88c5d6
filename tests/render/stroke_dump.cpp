#include "stroke_dump.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace inkfin_test {
namespace {

bool known_pass(const std::string& name) {
    return name == "outline" || name == "shadow" || name == "silhouette";
}

// One line's chain; `where` ("NAME:LINE") begins every complaint.
Stroke chain_from(const nlohmann::json& j, const std::string& where) {
    auto fail = [&](const std::string& what) { throw std::runtime_error(where + ": " + what); };
    if (!j.is_object()) fail("a line must be a JSON object");
    Stroke stroke;
    auto pass = j.find("pass");
    if (pass == j.end() || !pass->is_string() || !known_pass(pass->get<std::string>()))
        fail("\"pass\" must be one of outline, shadow, silhouette");
    stroke.pass = pass->get<std::string>();
    auto closed = j.find("closed");
    if (closed == j.end() || !closed->is_boolean()) fail("\"closed\" must be true or false");
    stroke.closed = closed->get<bool>();
    auto points = j.find("points");
    if (points == j.end() || !points->is_array()) fail("\"points\" must be a list");
    for (size_t i = 0; i < points->size(); ++i) {
        const nlohmann::json& p = (*points)[i];
        bool four_numbers = p.is_array() && p.size() == 4;
        for (size_t c = 0; four_numbers && c < 4; ++c) four_numbers = p[c].is_number();
        if (!four_numbers) fail("point " + std::to_string(i) + " must be [x, y, s, v], four numbers");
        double v = p[3].get<double>();
        if (v != 0 && v != 1) fail("point " + std::to_string(i) + ": v must be 0 or 1");
        stroke.points.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), v == 1});
    }
    return stroke;
}

void append_number(std::string& out, double value) {
    char buffer[32];
    auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    out.append(buffer, end);
}

}  // namespace

StrokeDump parse_stroke_dump(const std::string& text, const std::string& name) {
    StrokeDump dump;
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::string where = name + ":" + std::to_string(number);
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(line);
        } catch (const nlohmann::json::parse_error& e) {
            throw std::runtime_error(where + ": not JSON (" + e.what() + ")");
        }
        dump.strokes.push_back(chain_from(j, where));
    }
    return dump;
}

StrokeDump read_stroke_dump(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot be read");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parse_stroke_dump(bytes.str(), path);
}

std::string format_stroke_dump(const StrokeDump& dump) {
    std::string out;
    for (const Stroke& stroke : dump.strokes) {
        out += "{\"pass\": \"" + stroke.pass + "\", \"closed\": " + (stroke.closed ? "true" : "false") +
               ", \"points\": [";
        for (size_t i = 0; i < stroke.points.size(); ++i) {
            const StrokePoint& p = stroke.points[i];
            out += i ? ", [" : "[";
            append_number(out, p.x);
            out += ", ";
            append_number(out, p.y);
            out += ", ";
            append_number(out, p.s);
            out += p.visible ? ", 1]" : ", 0]";
        }
        out += "]}\n";
    }
    return out;
}

}  // namespace inkfin_test
