#pragma once
/// @file The checks of the command line's numbers: counts that must be positive and seeds, with
/// messages that state the accepted range.

#include <CLI/CLI.hpp>

namespace aerl::cli {

/// Accepts a whole number ≥ 1 (steps, episodes, periods, threads); refuses anything else with
/// "must be an integer ≥ 1, got 'X'".
CLI::Validator at_least_one();

/// Accepts a seed: a whole number from 0 to 2^64 − 1, written in decimal digits; refuses a sign,
/// a fraction or a larger number naming that range.
CLI::Validator seed_range();

}  // namespace aerl::cli
