// The strict JSON reader the validator checks META with: what RFC 8259 allows is read, with the
// values decoded; everything else is refused with a reason and the byte it stopped at.
#include <gtest/gtest.h>

#include "json_text.h"

namespace {

bool parses(const std::string& text, std::string* error = nullptr) {
    emesh::JsonValue v;
    std::string e;
    const bool ok = emesh::parse_json(text.data(), text.size(), v, e);
    if (error) *error = e;
    return ok;
}

}  // namespace

TEST(JsonText, AcceptsWhatTheRfcAllows) {
    for (const char* text : {"{}", " {\"a\" : [1, -2.5e3, 0, 0.5E-2, true, false, null, \"x\"]}\n", "[]", "\"s\"", "0", "-0",
                             "{\"a\":{\"b\":{\"c\":[[]]}}}", "{\"\\u00e9\\ud83d\\ude00\\n\\\"\\/\":1}", "\"\xC3\xA9\""}) {
        EXPECT_TRUE(parses(text)) << text;
    }
}

TEST(JsonText, RefusesEverythingElse) {
    for (const char* text : {"", " ", "{}garbage", "{} {}", "{\"a\":1,}", "[1,]", "{\"a\":{\"b\":[1,2}", "{\"a\"}", "{a:1}",
                             "{'a':1}", "[01]", "[1.]", "[.5]", "[1e]", "[+1]", "[-]", "[1e400]", "[tru]", "[nul]", "[NaN]",
                             "[\"\\x\"]", "[\"\\u12\"]", "[\"\\ud800\"]", "[\"\\udc00\"]", "[\"\\ud800\\u0041\"]",
                             "[\"a\nb\"]", "[\"\xC3\x28\"]", "[\"\xED\xA0\x80\"]", "[\"\xC0\xAF\"]", "{\"a\":1,\"a\":2}",
                             "[\"unclosed]", "/* c */ {}"}) {
        EXPECT_FALSE(parses(text)) << text;
    }
    EXPECT_FALSE(parses(std::string("{}\0", 3)));
}

TEST(JsonText, NestingIsBoundedSoNoReaderRecursesWithoutLimit) {
    const int limit = emesh::kMaxJsonDepth;
    EXPECT_TRUE(parses(std::string(limit, '[') + std::string(limit, ']')));
    std::string error;
    EXPECT_FALSE(parses(std::string(limit + 1, '[') + std::string(limit + 1, ']'), &error));
    EXPECT_NE(error.find("nesting deeper than 64 levels"), std::string::npos) << error;
    EXPECT_FALSE(parses(std::string(1000000, '[')));  // no stack overflow
}

TEST(JsonText, ErrorsNameTheReasonAndTheByte) {
    std::string error;
    EXPECT_FALSE(parses("{\"a\":1,}", &error));
    EXPECT_EQ(error, "trailing comma at byte 7");
    EXPECT_FALSE(parses("{}garbage", &error));
    EXPECT_EQ(error, "text after the end of the JSON value at byte 2");
    EXPECT_FALSE(parses("{\"a\":{\"b\":[1,2}", &error));
    EXPECT_EQ(error, "expected ',' or ']' at byte 14");
}

TEST(JsonText, ValuesAreDecoded) {
    const std::string text = R"({"s":"a\u00e9\ud83d\ude00","n":-12.5,"i":42,"e":1e2,"b":true,"z":null,"l":[1,"x"],"o":{"k":{}}})";
    emesh::JsonValue v;
    std::string error;
    ASSERT_TRUE(emesh::parse_json(text.data(), text.size(), v, error)) << error;
    ASSERT_EQ(v.type, emesh::JsonValue::Type::object);
    EXPECT_EQ(v.find("s")->string, "a\xC3\xA9\xF0\x9F\x98\x80");
    EXPECT_EQ(v.find("n")->number, -12.5);
    EXPECT_FALSE(v.find("n")->integer);
    EXPECT_TRUE(v.find("i")->integer);
    EXPECT_EQ(v.find("i")->number, 42);
    EXPECT_EQ(v.find("e")->number, 100);
    EXPECT_FALSE(v.find("e")->integer);
    EXPECT_TRUE(v.find("b")->boolean);
    EXPECT_EQ(v.find("z")->type, emesh::JsonValue::Type::null);
    ASSERT_EQ(v.find("l")->items.size(), 2u);
    EXPECT_EQ(v.find("l")->items[1].string, "x");
    EXPECT_EQ(v.find("o")->find("k")->type, emesh::JsonValue::Type::object);
    EXPECT_EQ(v.find("missing"), nullptr);
    EXPECT_EQ(v.find("i")->find("x"), nullptr);  // not an object
}
