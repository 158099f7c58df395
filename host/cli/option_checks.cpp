#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <string>

namespace capmesh::host {

namespace {

std::string number_text(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
}

}  // namespace

CLI::Validator finite_number() { return finite_number(-HUGE_VAL, true); }

CLI::Validator finite_number(double low, bool inclusive) {
    const std::string bound = std::isfinite(low) ? (inclusive ? "at least " : "greater than ") + number_text(low) : "";
    return CLI::Validator(
        [low, inclusive, bound](std::string& value) -> std::string {
            double x = 0;
            const char* end = value.data() + value.size();
            const auto [at, error] = std::from_chars(value.data(), end, x);
            if (error == std::errc::result_out_of_range) return "must be a finite number, not " + value;
            if (error != std::errc() || at != end) return "must be a number, not '" + value + "'";
            if (!std::isfinite(x)) return "must be a finite number, not '" + value + "'";
            if (inclusive ? x < low : x <= low) return "must be " + bound + ", not " + value;
            return {};
        },
        bound.empty() ? "NUMBER" : "NUMBER " + bound);
}

CLI::Validator whole_number(long long low, long long high) {
    return CLI::Validator(
        [low, high](std::string& value) -> std::string {
            long long x = 0;
            const char* end = value.data() + value.size();
            const auto [at, error] = std::from_chars(value.data(), end, x);
            if (error != std::errc() || at != end) return "must be a whole number, not '" + value + "'";
            if (x < low || x > high)
                return "must be from " + std::to_string(low) + " to " + std::to_string(high) + ", not " + value;
            return {};
        },
        "INT in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
}

}  // namespace capmesh::host
