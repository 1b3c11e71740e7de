// JSON text → nlohmann::json, with positions for syntax errors (json_read.hpp).
#include "shadeproof/model/json_read.hpp"

#include "json_field.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace shadeproof::model {

using detail::escape_pointer_token;
using nlohmann::json;

std::string line_column(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

namespace {

// nlohmann's message without its prefix ("[json.exception.parse_error.101] parse error at
// line 1, column 9: ", the position being reported apart, from the byte offset) and without
// the text it read ("; last read: '…'"): a file named by mistake must not be printed.
std::string without_text(const std::string& message, const std::string& token) {
  std::string rest = message;
  if (const auto bracket = rest.find("] "); rest.starts_with("[") && bracket != std::string::npos)
    rest = rest.substr(bracket + 2);
  if (rest.starts_with("parse error")) {
    if (const auto colon = rest.find(": "); colon != std::string::npos)
      rest = rest.substr(colon + 2);
  }
  const std::string quoted = "; last read: '" + token + "'";
  if (const auto at = rest.find(quoted); at != std::string::npos) rest.erase(at, quoted.size());
  // Whatever is left after "last read" (a token nlohmann escaped differently) goes too.
  if (const auto at = rest.find("; last read:"); at != std::string::npos) {
    const auto expected = rest.find("; expected ", at);
    rest.erase(at, expected == std::string::npos ? std::string::npos : expected - at);
  }
  return rest;
}

// nlohmann's DOM builder plus (a) the error position and (b) the JSON pointer of the value
// being read, for refusing duplicate keys. sax_parse is a template on the handler type, so
// these members hide the base class's without being virtual.
class PointerTrackingBuilder : public nlohmann::detail::json_sax_dom_parser<json> {
  using Base = nlohmann::detail::json_sax_dom_parser<json>;

 public:
  explicit PointerTrackingBuilder(json& document) : Base(document, false) {}

  bool null() { return value_done(Base::null()); }
  bool boolean(bool v) { return value_done(Base::boolean(v)); }
  bool number_integer(number_integer_t v) { return value_done(Base::number_integer(v)); }
  bool number_unsigned(number_unsigned_t v) { return value_done(Base::number_unsigned(v)); }
  bool number_float(number_float_t v, const string_t& s) {
    return value_done(Base::number_float(v, s));
  }
  bool string(string_t& v) { return value_done(Base::string(v)); }
  bool binary(binary_t& v) { return value_done(Base::binary(v)); }
  bool start_object(std::size_t n) {
    frames_.push_back({false, 0, {}, {}});
    return Base::start_object(n);
  }
  bool key(string_t& k) {
    Frame& frame = frames_.back();
    frame.key = k;
    if (!frame.keys.insert(k).second) {
      duplicate_pointer_ = pointer();
      return false;
    }
    return Base::key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return value_done(Base::end_object());
  }
  bool start_array(std::size_t n) {
    frames_.push_back({true, 0, {}, {}});
    return Base::start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return value_done(Base::end_array());
  }
  template <class Exception>
  bool parse_error(std::size_t byte, const std::string& token, const Exception& ex) {
    // `byte` counts the characters read, the offending one included. A syntax error is at
    // that last character; a number that overflows (406) is reported at its first digit,
    // `token` being the number.
    const std::size_t back = ex.id == 406 ? token.size() : 1;
    error_byte_ = byte >= back ? byte - back : 0;
    error_message_ = ex.id == 406 ? "number outside the range of a double"
                                  : without_text(ex.what(), token);
    return false;
  }

  const std::string& duplicate_pointer() const { return duplicate_pointer_; }
  const std::string& duplicate_key() const { return frames_.back().key; }
  std::size_t error_byte() const { return error_byte_; }
  const std::string& error_message() const { return error_message_; }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  bool value_done(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }
  std::string pointer() const {
    std::string p;
    for (const Frame& f : frames_)
      p += "/" + (f.array ? std::to_string(f.index) : escape_pointer_token(f.key));
    return p;
  }

  std::vector<Frame> frames_;
  std::string duplicate_pointer_;
  std::size_t error_byte_ = 0;
  std::string error_message_;
};

}  // namespace

json parse_json(const std::string& text, const std::string& file) {
  // nlohmann's lexer takes a NUL byte for the end of the input: what follows would be
  // silently ignored.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(file, line_column(text, nul), "NUL byte (JSON text holds none)");
  json root;
  PointerTrackingBuilder builder(root);
  if (json::sax_parse(text, &builder)) return root;
  if (!builder.duplicate_pointer().empty())
    throw InputError(file, builder.duplicate_pointer(),
                     "duplicate key '" + builder.duplicate_key() + "'");
  throw InputError(file, line_column(text, builder.error_byte()), builder.error_message());
}

}  // namespace shadeproof::model
