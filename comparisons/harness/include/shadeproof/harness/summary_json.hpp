// summary.json: the Summary (results.hpp) as JSON, and back (report --merge reads it).
#pragma once

#include "shadeproof/harness/results.hpp"

#include <string>

namespace shadeproof::harness {

// Pretty-printed JSON, keys in a fixed order, numbers written so they read back exactly;
// non-finite numbers as the strings "inf", "-inf", "nan".
std::string summary_to_json(const Summary& summary);
// Throws model::InputError naming the file, the JSON pointer and the problem.
Summary summary_from_json(const std::string& text, const std::string& path);

void write_summary(const std::string& path, const Summary& summary);
Summary read_summary(const std::string& path);

}  // namespace shadeproof::harness
