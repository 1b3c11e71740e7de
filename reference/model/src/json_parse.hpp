// Parsing scene.json text into a document (private to the loader).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace shadeproof::model::detail {

// "line 3, column 14" of the character at 0-based byte offset `byte` of `text` (lines and
// columns count from 1; a column counts bytes).
std::string line_column(const std::string& text, std::size_t byte);

// Parses `text`; throws InputError(file, "line L, column C", problem) for malformed JSON and
// for numbers that overflow a double (1e999), and InputError(file, pointer, "duplicate key")
// for an object that repeats a key (JSON leaves that undefined; we refuse it).
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

}  // namespace shadeproof::model::detail
