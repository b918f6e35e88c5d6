#include "frame_names.h"

#include <cctype>

#include "inkfin/failure.h"

namespace inkfin {

namespace {

// Where `name`'s one frame number conversion is: [begin, end) and its width (0: none) and
// zero padding. Throws for a pattern with none, two, or a malformed one.
struct Conversion {
    size_t begin = 0, end = 0;
    int width = 0;
    bool zero_pad = false;
};

bool find_conversion(const std::string& name, Conversion& found, std::string& problem) {
    int count = 0;
    for (size_t i = 0; i < name.size(); ++i) {
        if (name[i] != '%') continue;
        if (i + 1 < name.size() && name[i + 1] == '%') {
            ++i;
            continue;
        }
        Conversion c;
        c.begin = i;
        size_t j = i + 1;
        if (j < name.size() && name[j] == '0') c.zero_pad = true, ++j;
        if (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) c.width = name[j++] - '0';
        if (j >= name.size() || name[j] != 'd') {
            problem = "'" + name.substr(i, j + 1 - i) + "' is not a frame number (use %d or %03d; %% for a percent sign)";
            return false;
        }
        c.end = j + 1;
        found = c;
        ++count;
        i = j;
    }
    if (count != 1) {
        problem = count == 0 ? "no frame number in the name" : "more than one frame number in the name";
        return false;
    }
    return true;
}

bool ends_with_lower(const std::string& name, const std::string& extension) {
    if (name.size() < extension.size()) return false;
    for (size_t i = 0; i < extension.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(name[name.size() - extension.size() + i])) != extension[i]) return false;
    return true;
}

}  // namespace

bool has_extension(const std::string& name, const std::string& extension) { return ends_with_lower(name, extension); }

std::string frame_number_problem(const std::string& name) {
    Conversion c;
    std::string problem;
    return find_conversion(name, c, problem) ? std::string() : problem;
}

bool has_frame_number(const std::string& name) {
    Conversion c;
    std::string problem;
    if (find_conversion(name, c, problem)) return true;
    return problem.rfind("no frame number", 0) != 0;  // a malformed or a second one still means one was meant
}

std::string numbered_name(const std::string& pattern, int index) {
    Conversion c;
    std::string problem;
    if (!find_conversion(pattern, c, problem)) throw Failure(kExitUsage, pattern, "-o: " + problem);
    std::string number = std::to_string(index);
    if (int(number.size()) < c.width) number.insert(0, size_t(c.width) - number.size(), c.zero_pad ? '0' : ' ');
    std::string out;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (i == c.begin) {
            out += number;
            i = c.end - 1;
        } else if (pattern[i] == '%' && i + 1 < pattern.size() && pattern[i + 1] == '%') {
            out += '%';
            ++i;
        } else {
            out += pattern[i];
        }
    }
    return out;
}

const std::vector<std::string>& video_extensions() {
    static const std::vector<std::string> extensions{".mp4", ".gif"};
    return extensions;
}

bool is_video_name(const std::string& output) {
    for (const std::string& e : video_extensions())
        if (ends_with_lower(output, e)) return true;
    return false;
}

}  // namespace inkfin
