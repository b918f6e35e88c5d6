// json_text.cpp — the strict JSON reader of json_text.h: recursive descent, bounded depth.
#include "json_text.h"

#include <charconv>
#include <cstdint>
#include <set>

namespace emesh {
namespace {

class Parser {
public:
    Parser(const char* data, size_t size) : s_(reinterpret_cast<const uint8_t*>(data)), n_(size) {}

    bool document(JsonValue& out) {
        skip_space();
        if (!value(out, 1)) return false;
        skip_space();
        if (i_ != n_) return fail("text after the end of the JSON value");
        return true;
    }
    const std::string& error() const { return error_; }

private:
    bool fail(const std::string& what) {
        if (error_.empty()) error_ = what + " at byte " + std::to_string(i_);
        return false;
    }
    bool at_end() const { return i_ >= n_; }
    void skip_space() {
        while (i_ < n_ && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }
    bool literal(const char* word) {
        for (size_t k = 0; word[k]; ++k, ++i_)
            if (i_ >= n_ || s_[i_] != uint8_t(word[k])) return fail("invalid literal");
        return true;
    }

    bool value(JsonValue& out, int depth) {
        if (at_end()) return fail("unexpected end of text");
        switch (s_[i_]) {
            case '{': return object(out, depth);
            case '[': return array(out, depth);
            case '"': out.type = JsonValue::Type::string; return string(out.string);
            case 't': out.type = JsonValue::Type::boolean; out.boolean = true; return literal("true");
            case 'f': out.type = JsonValue::Type::boolean; out.boolean = false; return literal("false");
            case 'n': out.type = JsonValue::Type::null; return literal("null");
            default: return number(out);
        }
    }

    bool object(JsonValue& out, int depth) {
        if (depth > kMaxJsonDepth) return fail("nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        out.type = JsonValue::Type::object;
        ++i_;  // '{'
        skip_space();
        if (!at_end() && s_[i_] == '}') return ++i_, true;
        std::set<std::string> names;
        for (;;) {
            skip_space();
            if (at_end() || s_[i_] != '"') return fail(at_end() ? "unclosed object" : "expected a member name");
            const size_t name_at = i_;
            std::string name;
            if (!string(name)) return false;
            if (!names.insert(name).second) {
                i_ = name_at;
                return fail("duplicate member name \"" + name + "\"");
            }
            skip_space();
            if (at_end() || s_[i_] != ':') return fail("expected ':'");
            ++i_;
            skip_space();
            out.members.emplace_back(std::move(name), JsonValue{});
            if (!value(out.members.back().second, depth + 1)) return false;
            skip_space();
            if (at_end()) return fail("unclosed object");
            if (s_[i_] == '}') return ++i_, true;
            if (s_[i_] != ',') return fail("expected ',' or '}'");
            ++i_;
            skip_space();
            if (!at_end() && s_[i_] == '}') return fail("trailing comma");
        }
    }

    bool array(JsonValue& out, int depth) {
        if (depth > kMaxJsonDepth) return fail("nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        out.type = JsonValue::Type::array;
        ++i_;  // '['
        skip_space();
        if (!at_end() && s_[i_] == ']') return ++i_, true;
        for (;;) {
            skip_space();
            out.items.emplace_back();
            if (!value(out.items.back(), depth + 1)) return false;
            skip_space();
            if (at_end()) return fail("unclosed array");
            if (s_[i_] == ']') return ++i_, true;
            if (s_[i_] != ',') return fail("expected ',' or ']'");
            ++i_;
            skip_space();
            if (!at_end() && s_[i_] == ']') return fail("trailing comma");
        }
    }

    static void append_utf8(std::string& out, uint32_t cp) {
        if (cp < 0x80) {
            out += char(cp);
        } else if (cp < 0x800) {
            out += char(0xC0 | cp >> 6);
            out += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += char(0xE0 | cp >> 12);
            out += char(0x80 | (cp >> 6 & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        } else {
            out += char(0xF0 | cp >> 18);
            out += char(0x80 | (cp >> 12 & 0x3F));
            out += char(0x80 | (cp >> 6 & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        }
    }

    bool hex4(uint32_t& out) {
        if (n_ - i_ < 4) return fail("truncated \\u escape");
        out = 0;
        for (int k = 0; k < 4; ++k, ++i_) {
            const uint8_t c = s_[i_];
            const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
            if (d < 0) return fail("invalid \\u escape");
            out = out << 4 | uint32_t(d);
        }
        return true;
    }

    // One well-formed UTF-8 sequence (no overlongs, no surrogates, at most U+10FFFF) copied.
    bool utf8_sequence(std::string& out) {
        const uint8_t c = s_[i_];
        const size_t len = (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        bool ok = len != 0 && len <= n_ - i_ && !(len == 2 && c < 0xC2) && c <= 0xF4;
        for (size_t k = 1; ok && k < len; ++k) ok = (s_[i_ + k] & 0xC0) == 0x80;
        if (ok && len == 3) ok = !(c == 0xE0 && s_[i_ + 1] < 0xA0) && !(c == 0xED && s_[i_ + 1] >= 0xA0);
        if (ok && len == 4) ok = !(c == 0xF0 && s_[i_ + 1] < 0x90) && !(c == 0xF4 && s_[i_ + 1] >= 0x90);
        if (!ok) return fail("invalid UTF-8");
        out.append(reinterpret_cast<const char*>(s_ + i_), len);
        i_ += len;
        return true;
    }

    bool string(std::string& out) {
        ++i_;  // opening quote
        for (;;) {
            if (at_end()) return fail("unclosed string");
            const uint8_t c = s_[i_];
            if (c == '"') return ++i_, true;
            if (c < 0x20) return fail("raw control character in a string");
            if (c >= 0x80) {
                if (!utf8_sequence(out)) return false;
                continue;
            }
            if (c != '\\') {
                out += char(c);
                ++i_;
                continue;
            }
            if (++i_ >= n_) return fail("unclosed string");
            const uint8_t e = s_[i_++];
            switch (e) {
                case '"': out += '"'; break;
                case '\\': out += '\\'; break;
                case '/': out += '/'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': {
                    uint32_t cp = 0;
                    if (!hex4(cp)) return false;
                    if (cp >= 0xDC00 && cp <= 0xDFFF) return fail("unpaired low surrogate escape");
                    if (cp >= 0xD800 && cp <= 0xDBFF) {
                        uint32_t low = 0;
                        if (n_ - i_ < 2 || s_[i_] != '\\' || s_[i_ + 1] != 'u') return fail("unpaired high surrogate escape");
                        i_ += 2;
                        if (!hex4(low)) return false;
                        if (low < 0xDC00 || low > 0xDFFF) return fail("unpaired high surrogate escape");
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                    }
                    append_utf8(out, cp);
                    break;
                }
                default: --i_; return fail("invalid escape");
            }
        }
    }

    bool digits() {
        const size_t start = i_;
        while (i_ < n_ && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
        return i_ > start;
    }

    // -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
    bool number(JsonValue& out) {
        const size_t start = i_;
        if (s_[i_] == '-') ++i_;
        if (at_end() || s_[i_] < '0' || s_[i_] > '9') return fail("invalid value");
        if (s_[i_] == '0') {
            ++i_;
        } else {
            digits();
        }
        bool integer = true;
        if (i_ < n_ && s_[i_] == '.') {
            ++i_;
            integer = false;
            if (!digits()) return fail("digits expected after '.'");
        }
        if (i_ < n_ && (s_[i_] == 'e' || s_[i_] == 'E')) {
            ++i_;
            integer = false;
            if (i_ < n_ && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
            if (!digits()) return fail("digits expected in the exponent");
        }
        const char* first = reinterpret_cast<const char*>(s_ + start);
        const char* last = reinterpret_cast<const char*>(s_ + i_);
        double v = 0;
        const auto result = std::from_chars(first, last, v);  // locale-independent
        if (result.ec == std::errc::result_out_of_range) {
            i_ = start;
            return fail("number out of the range of a double");
        }
        if (result.ec != std::errc() || result.ptr != last) {
            i_ = start;
            return fail("invalid number");
        }
        out.type = JsonValue::Type::number;
        out.number = v;
        out.integer = integer;
        return true;
    }

    const uint8_t* s_;
    size_t n_;
    size_t i_ = 0;
    std::string error_;
};

}  // namespace

const JsonValue* JsonValue::find(const std::string& name) const {
    if (type != Type::object) return nullptr;
    for (const auto& m : members)
        if (m.first == name) return &m.second;
    return nullptr;
}

const char* json_type_name(JsonValue::Type type) {
    switch (type) {
        case JsonValue::Type::null: return "null";
        case JsonValue::Type::boolean: return "boolean";
        case JsonValue::Type::number: return "number";
        case JsonValue::Type::string: return "string";
        case JsonValue::Type::array: return "array";
        case JsonValue::Type::object: return "object";
    }
    return "unknown";
}

bool parse_json(const char* data, size_t size, JsonValue& out, std::string& error) {
    Parser parser(data, size);
    out = JsonValue{};
    if (parser.document(out)) return true;
    error = parser.error();
    return false;
}

}  // namespace emesh
