// Reading a JSON document, the one way every JSON file of the project is read: scene files,
// gate files, the summary.json of a run (docs/robustness.md, "JSON and OBJ"), their bytes read
// by files.hpp's read_input_file.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace shadeproof::model {

// "line 3, column 14" of the character at 0-based byte offset `byte` of `text` (lines and
// columns count from 1; a column counts bytes).
std::string line_column(const std::string& text, std::size_t byte);

// Parses `text`, the whole of it, strictly. Throws InputError(file, "line L, column C",
// problem) for malformed JSON, a NUL byte (nlohmann's reader would stop there and ignore the
// rest), anything after the value, and a number that overflows a double (1e999); and
// InputError(file, pointer, "duplicate key 'k'") for an object that repeats a key (JSON
// leaves that undefined; we refuse it). A message names the position and never quotes the
// text read, so that a file given by mistake (a key file) is not printed.
nlohmann::json parse_json(const std::string& text, const std::string& file);


}  // namespace shadeproof::model
