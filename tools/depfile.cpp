#include "depfile.h"

namespace inkbake {

std::string make_escaped(const std::string& path) {
    std::string out;
    for (size_t i = 0; i < path.size(); ++i) {
        const char c = path[i];
        if (c == ' ' || c == '#') {
            // Backslashes just before an escaped space are themselves escaped (Make's rule).
            for (size_t j = i; j > 0 && path[j - 1] == '\\'; --j) out += '\\';
            out += '\\';
            out += c;
        } else if (c == '$') {
            out += "$$";
        } else {
            out += c;
        }
    }
    return out;
}

std::string depfile_rule(const std::string& target, const std::vector<std::string>& inputs) {
    std::string rule = make_escaped(target) + ":";
    for (const std::string& input : inputs) rule += " " + make_escaped(input);
    return rule + "\n";
}

}  // namespace inkbake
