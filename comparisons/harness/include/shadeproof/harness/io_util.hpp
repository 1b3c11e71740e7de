// Small helpers the report writers share: files, escaping, number formatting.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace shadeproof::harness {

// Writes beside `path` and renames, so a reader never sees half a report. Throws
// model::IoError naming the file.
void write_text_file(const std::string& path, std::string_view text);
std::string read_text_file(const std::string& path);  // throws model::IoError
// Creates an output directory (and its parents) unless it exists; throws model::IoError
// "DIR: cannot create: …" when it cannot be made or is not a directory.
void create_output_directory(const std::string& dir);

// &, <, >, " and ' as entities: safe in XML and HTML text and attribute values. Characters
// XML 1.0 forbids (control characters other than tab, newline, return) become U+FFFD.
std::string xml_escape(std::string_view text);

// Text that Markdown shows as it is, in a table cell or a heading: \ ` * [ ] < > | & ! # ~
// and an '_' not between two letters or digits (snake_case stays as it is) are
// backslash-escaped; a newline becomes a space and other control characters U+FFFD.
std::string markdown_escape(std::string_view text);

// At most `bytes` bytes of UTF-8 text, cut before a character that would not fit whole (a
// byte cut could split a multi-byte character such as '·' and leave invalid UTF-8).
std::string utf8_prefix(std::string_view text, std::size_t bytes);

// Four significant digits ("3.142e-07", "0.5"), "inf", "nan": for tables read by people.
std::string format_short(double value);

}  // namespace shadeproof::harness
