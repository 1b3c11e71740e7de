// scene.json text → nlohmann::json, with positions for syntax errors (json_parse.hpp).
#include "json_parse.hpp"

#include "json_field.hpp"

#include <set>
#include <vector>

namespace shadeproof::model::detail {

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
    error_message_ = ex.what();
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

// "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error …" →
// "syntax error …" (the position is reported separately, computed from the byte offset).
std::string strip_nlohmann_prefix(const std::string& message) {
  std::string rest = message;
  if (const auto bracket = rest.find("] "); rest.starts_with("[") && bracket != std::string::npos)
    rest = rest.substr(bracket + 2);
  if (rest.starts_with("parse error")) {
    if (const auto colon = rest.find(": "); colon != std::string::npos)
      rest = rest.substr(colon + 2);
  }
  return rest;
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& file) {
  json root;
  PointerTrackingBuilder builder(root);
  if (json::sax_parse(text, &builder)) return root;
  if (!builder.duplicate_pointer().empty())
    throw InputError(file, builder.duplicate_pointer(),
                     "duplicate key '" + builder.duplicate_key() + "'");
  throw InputError(file, line_column(text, builder.error_byte()),
                   strip_nlohmann_prefix(builder.error_message()));
}

}  // namespace shadeproof::model::detail
