// json_text.h — a small, strict JSON (RFC 8259) reader for the META section.
//
// The format library depends on the standard library only, so it cannot use a JSON library; the
// validator needs to know that META is exactly one JSON object and what type each key SPEC.md
// defines holds, and `emesh info` needs a gate before it hands the text to a JSON library.
// Strict means: one value and nothing but whitespace after it, no trailing commas, no comments,
// strings without raw control characters and with valid escapes (a \u surrogate must be paired),
// numbers as the RFC's grammar writes them, names unique within an object, valid UTF-8, and at
// most kMaxJsonDepth levels of nesting (so a reader that recurses cannot run out of stack).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace emesh {

constexpr int kMaxJsonDepth = 64;

struct JsonValue {
    enum class Type { null, boolean, number, string, array, object };
    Type type = Type::null;
    bool boolean = false;
    double number = 0;
    bool integer = false;  // a number written without fraction or exponent
    std::string string;    // the decoded string (UTF-8)
    std::vector<JsonValue> items;                            // array elements
    std::vector<std::pair<std::string, JsonValue>> members;  // object members, in file order

    // The member named `name` of an object; nullptr when absent or when this is no object.
    const JsonValue* find(const std::string& name) const;
};

const char* json_type_name(JsonValue::Type type);  // "null", "boolean", "number", ...

// Parses `size` bytes as one JSON value. On failure returns false and sets `error` to a short
// reason with the byte offset ("trailing comma at byte 12"); `out` is then unspecified.
bool parse_json(const char* data, size_t size, JsonValue& out, std::string& error);

}  // namespace emesh
