// validate.cpp — validate(): everything open() checks, then the slow, thorough checks that the
// load path leaves out, each in its own file (validate_*.cpp). SPEC.md's table lists the codes.
#include <cstdio>

#include "validate_checks.h"

namespace emesh {
namespace detail {

std::string num(uint64_t v) { return std::to_string(v); }

std::string flt(double v) {
    char buf[32];
    snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

void Tally::report(Problems& problems) const {
    if (count_) problems.add(code_, num(count_) + " " + what_ + " (first " + first_ + ")");
}

}  // namespace detail

std::vector<Error> validate(const void* data, size_t size) {
    detail::Problems problems(/*first_only=*/false);
    View view;
    detail::check_structure(static_cast<const uint8_t*>(data), size, problems, view);
    if (!problems.empty()) return std::move(problems.list());  // nothing below is safe to read
    detail::check_indices(view, problems);
    if (!problems.empty()) return std::move(problems.list());  // an index would lead outside
    detail::check_layout(view, problems);
    detail::check_vertices(view, problems);
    detail::check_topology(view, problems);
    detail::check_metadata(view, problems);
    detail::check_field(view, problems);
    detail::check_seeds(view, problems);
    detail::check_render(view, problems);
    detail::check_animation(view, problems);
    return std::move(problems.list());
}

}  // namespace emesh
