// validate_metadata.cpp — META: valid UTF-8 holding exactly one JSON object (json_text.h's
// strict reader), whose keys that SPEC.md defines hold the types it gives them. Other keys may
// hold anything: a reader must not depend on any key for correctness, but one that reads a
// defined key may rely on its type.
#include <cmath>

#include "json_text.h"
#include "validate_checks.h"

namespace emesh::detail {
namespace {

enum class Kind { string, number, count, boolean, object, symmetry, numbers, number_list, string_list };

// The keys SPEC.md defines, by path. `count`: a non-negative integer; `symmetry`: 2 or 4;
// `numbers`: an object whose every member is a number; `number_list`, `string_list`: an array of
// numbers, of strings.
struct DefinedKey {
    const char* path[3];
    Kind kind;
};
constexpr DefinedKey kDefinedKeys[] = {
    {{"generator"}, Kind::string},
    {{"source"}, Kind::string},
    {{"options"}, Kind::object},
    {{"options", "weld"}, Kind::number},
    {{"options", "up"}, Kind::string},
    {{"options", "crease_angle"}, Kind::number},
    {{"options", "crease_min_run"}, Kind::number},
    {{"options", "fix_orientation"}, Kind::boolean},
    {{"options", "subdivide"}, Kind::count},
    {{"options", "scheme"}, Kind::string},
    {{"options", "field"}, Kind::object},
    {{"options", "field", "symmetry"}, Kind::symmetry},
    {{"options", "field", "smoothing"}, Kind::number},
    {{"options", "marks"}, Kind::count},
    {{"options", "simplify_scales"}, Kind::number_list},
    {{"stats"}, Kind::numbers},
    {{"clips"}, Kind::string_list},
};

const char* kind_text(Kind kind) {
    switch (kind) {
        case Kind::string: return "a string";
        case Kind::number: return "a number";
        case Kind::count: return "a non-negative integer";
        case Kind::boolean: return "true or false";
        case Kind::object: return "an object";
        case Kind::symmetry: return "2 or 4";
        case Kind::numbers: return "an object of numbers";
        case Kind::number_list: return "an array of numbers";
        case Kind::string_list: return "an array of strings";
    }
    return "?";
}

bool has_kind(const JsonValue& v, Kind kind) {
    using T = JsonValue::Type;
    switch (kind) {
        case Kind::string: return v.type == T::string;
        case Kind::number: return v.type == T::number;
        case Kind::count: return v.type == T::number && v.integer && v.number >= 0;
        case Kind::boolean: return v.type == T::boolean;
        case Kind::object: return v.type == T::object;
        case Kind::symmetry: return v.type == T::number && (v.number == 2 || v.number == 4);
        case Kind::numbers:
            if (v.type != T::object) return false;
            for (const auto& m : v.members)
                if (m.second.type != T::number) return false;
            return true;
        case Kind::number_list:
            if (v.type != T::array) return false;
            for (const JsonValue& e : v.items)
                if (e.type != T::number) return false;
            return true;
        case Kind::string_list:
            if (v.type != T::array) return false;
            for (const JsonValue& e : v.items)
                if (e.type != T::string) return false;
            return true;
    }
    return false;
}

// The value at `path`, or nullptr when a step is absent or not an object (reported there).
const JsonValue* lookup(const JsonValue& root, const char* const path[3], std::string& dotted) {
    const JsonValue* v = &root;
    for (int k = 0; k < 3 && path[k]; ++k) {
        v = v->find(path[k]);
        if (!v) return nullptr;
        dotted += (k ? "." : "") + std::string(path[k]);
    }
    return v;
}

// SNRM's scales, as META names them: one per level, each finite and positive, finest first.
void check_simplify_scales(const View& view, const JsonValue& root, Problems& problems) {
    const JsonValue* options = root.find("options");
    const JsonValue* scales = options && options->type == JsonValue::Type::object ? options->find("simplify_scales") : nullptr;
    if (!scales || !has_kind(*scales, Kind::number_list)) return;  // absent, or a type error reported above
    const size_t levels = view.smoothed_levels();
    if (scales->items.size() != levels) {
        problems.add(ErrorCode::smoothed_scales_mismatch, "META \"options.simplify_scales\" names " +
                                                               std::to_string(scales->items.size()) + " scales, SNRM holds " +
                                                               std::to_string(levels) + " levels");
        return;
    }
    for (size_t i = 0; i < levels; ++i) {
        const double v = scales->items[i].number;
        const bool bad = !(v > 0) || !std::isfinite(v) || (i > 0 && !(v > scales->items[i - 1].number));
        if (!bad) continue;
        problems.add(ErrorCode::smoothed_scales_mismatch,
                     "META \"options.simplify_scales\" scale " + std::to_string(i + 1) + " is " + std::to_string(v) +
                         ": the scales are positive and increase, one per SNRM level");
        return;
    }
}

}  // namespace

void check_metadata(const View& view, Problems& problems) {
    if (!view.metadata.data) return;
    JsonValue root;
    std::string error;
    if (!parse_json(view.metadata.data, view.metadata.size, root, error)) {
        problems.add(ErrorCode::bad_metadata, "META is not one valid JSON object: " + error);
        return;
    }
    if (root.type != JsonValue::Type::object) {
        problems.add(ErrorCode::bad_metadata, std::string("META holds a JSON ") + json_type_name(root.type) +
                                                  ", not an object");
        return;
    }
    for (const DefinedKey& key : kDefinedKeys) {
        std::string dotted;
        const JsonValue* v = lookup(root, key.path, dotted);
        if (v && !has_kind(*v, key.kind))
            problems.add(ErrorCode::metadata_type, "META \"" + dotted + "\" is " + json_type_name(v->type) + ", SPEC.md defines " +
                                                       kind_text(key.kind));
    }
    check_simplify_scales(view, root, problems);
}

}  // namespace emesh::detail
