// number_check.h — CLI11 checks for numeric options with short, uniform messages.
//
// CLI11's own checks print "Value -1 not in range 0.000000 to 1797693...(300 digits)" and
// "Could not convert: --n = abc". These run on the option's text before CLI11 converts it, so
// a bad value is reported as, e.g.
//   --weld: must be >= 0, got -1
//   --crease-angle: expected a number, got 'abc'
//   --subdivide: expected a whole number, got '1.5'
// (CLI11 puts the option's name in front of what a check returns.)
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace inkfin::cli {

namespace detail {

inline std::string shortest(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", value);  // 1000000, not 1e+06
    return text;
}

// The whole text as a finite number (a whole one when `whole`), else false. The programs hold
// their numbers as float, so a fraction is judged as the float it becomes: 1e39 is no number
// (infinite as a float) and 1e-50 is 0.
inline bool parse_number(const std::string& text, bool whole, double& value) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
    char* end = nullptr;
    errno = 0;
    if (whole) {
        const long long n = std::strtoll(text.c_str(), &end, 10);
        value = double(n);
    } else {
        value = double(std::strtof(text.c_str(), &end));
        if (errno == ERANGE && std::isfinite(value)) errno = 0;  // underflow: rounds to 0
    }
    return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(value);
}

}  // namespace detail

// What a range allows, as the checks say it and --help shows it: "must be from 0 to 1", "must be
// > 0", "must be > 0 and <= 256". An infinite bound is no bound; `open_low` and `open_high` leave
// the bound itself out.
inline std::string range_rule(double low, double high, bool open_low = false, bool open_high = false) {
    const double inf = std::numeric_limits<double>::infinity();
    std::string rule;
    if (low > -inf && high < inf && !open_low && !open_high) {
        rule = "must be from " + detail::shortest(low) + " to " + detail::shortest(high);
    } else {
        if (low > -inf) rule = std::string(open_low ? "must be > " : "must be >= ") + detail::shortest(low);
        if (high < inf) {
            rule += rule.empty() ? "must be " : " and ";
            rule += std::string(open_high ? "< " : "<= ") + detail::shortest(high);
        }
    }
    return rule;
}

// `low` and `high` are the allowed range (see range_rule).
inline CLI::Validator number_check(bool whole, double low, double high, bool open_low = false,
                                   bool open_high = false) {
    const std::string rule = range_rule(low, high, open_low, open_high);
    const std::string kind = whole ? "a whole number" : "a number";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double value = 0;
            if (!detail::parse_number(text, whole, value)) return "expected " + kind + ", got '" + text + "'";
            const bool below = open_low ? !(value > low) : value < low;
            const bool above = open_high ? !(value < high) : value > high;
            if (below || above) return rule + ", got " + text;
            return {};
        },
        "");  // no description: --help shows the option's own type name and text
}

// A whole number out of a short list: "must be 0, 2, 4 or 8, got 3".
inline CLI::Validator whole_one_of(std::vector<long long> allowed) {
    std::string rule = "must be ";
    for (size_t i = 0; i < allowed.size(); ++i) {
        if (i > 0) rule += i + 1 == allowed.size() ? " or " : ", ";
        rule += std::to_string(allowed[i]);
    }
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double value = 0;
            if (!detail::parse_number(text, true, value)) return "expected a whole number, got '" + text + "'";
            for (long long n : allowed) {
                if (value == double(n)) return {};
            }
            return rule + ", got " + text;
        },
        "");
}

// The common shapes.
inline CLI::Validator any_number() {
    const double inf = std::numeric_limits<double>::infinity();
    return number_check(false, -inf, inf);
}
inline CLI::Validator number_from(double low, double high) { return number_check(false, low, high); }
inline CLI::Validator number_at_least(double low) {
    return number_check(false, low, std::numeric_limits<double>::infinity());
}
inline CLI::Validator number_above(double low) {
    return number_check(false, low, std::numeric_limits<double>::infinity(), true);
}
inline CLI::Validator whole_from(double low, double high) { return number_check(true, low, high); }
inline CLI::Validator whole_at_least(double low) {
    return number_check(true, low, std::numeric_limits<double>::infinity());
}

}  // namespace inkfin::cli
