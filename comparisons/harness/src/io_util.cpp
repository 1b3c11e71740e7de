// File and text helpers of the report writers.
#include "shadeproof/harness/io_util.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace shadeproof::harness {

void write_text_file(const std::string& path, std::string_view text) {
  model::write_output_file(path, text);
}

std::string read_text_file(const std::string& path) {
  return model::read_input_file(path, model::kMaxSummaryBytes, "file");
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += "\xEF\xBF\xBD";
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string markdown_escape(std::string_view text) {
  auto alnum = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool intraword = i > 0 && i + 1 < text.size() && alnum(text[i - 1]) && alnum(text[i + 1]);
    if (c == '\n' || c == '\r') {
      out += ' ';
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += "\xEF\xBF\xBD";
    } else if (std::string_view("\\`*[]<>|&!#~").find(c) != std::string_view::npos ||
               (c == '_' && !intraword)) {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out;
}

void create_output_directory(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw model::IoError(dir + ": cannot create: " +
                         (error ? error.message() : std::string("not a directory")));
  }
}

std::string utf8_prefix(std::string_view text, std::size_t bytes) {
  if (text.size() <= bytes) return std::string(text);
  std::size_t end = bytes;  // back to the start of the character that would be cut
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return std::string(text.substr(0, end));
}

std::string format_short(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

}  // namespace shadeproof::harness
