#include "fail.h"

#include <cstdio>

namespace inkfin {

namespace {
const char* g_program_name = "inkfin";
}

void set_program_name(const char* name) { g_program_name = name; }
const char* program_name() { return g_program_name; }

int fail(int code, const std::string& file, const std::string& what) {
    std::fprintf(stderr, "%s: error: %s: %s\n", g_program_name, file.c_str(), what.c_str());
    return code;
}

int fail_without_file(int code, const std::string& what) {
    std::fprintf(stderr, "%s: error: %s\n", g_program_name, what.c_str());
    return code;
}

int fail(const Failure& failure, const std::string& fallback_subject) {
    return fail(failure.code(), failure.subject().empty() ? fallback_subject : failure.subject(), failure.what());
}

}  // namespace inkfin
