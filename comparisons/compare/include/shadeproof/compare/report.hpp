// The comparison as people and programs read it.
#pragma once

#include "shadeproof/compare/comparison.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace shadeproof::compare {

// Everything in the Comparison except the per-pixel mask, with the thresholds used and the
// definitions of the relative errors. Non-finite numbers are written as the strings "inf",
// "-inf", "nan" (JSON has no such numbers). The keys are those of report.cpp; the numbers
// are defined in comparison.hpp.
nlohmann::json to_json(const Comparison& comparison, const std::string& path_a,
                       const std::string& path_b);

// A summary in idiff's words and order (Mean error, RMS error, Peak SNR, Max error @ (x, y,
// channel) values are … vs …, pixels over the thresholds), then ULPs, bits of error, the
// relative error, coverage, and the verdict with its reasons; the last line is the verdict.
void print_summary(std::ostream& out, const Comparison& comparison, const std::string& path_a,
                   const std::string& path_b);

}  // namespace shadeproof::compare
