// Checks of numeric command-line values, as CLI11 validators: a value that is
// zero, negative, NaN or infinite where that means nothing is refused with a
// one-line message naming the option and the value (exit 2).
#pragma once

#include <CLI/CLI.hpp>

namespace capmesh::host {

// A finite number greater than `low` (or at least `low` when `inclusive`).
CLI::Validator finite_number(double low, bool inclusive = false);
// Any finite number.
CLI::Validator finite_number();
// A whole number in [low, high].
CLI::Validator whole_number(long long low, long long high);

}  // namespace capmesh::host
