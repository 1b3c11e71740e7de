// Typed, range-checked reads from a parsed scene.json (json_field.hpp).
#include "json_field.hpp"

#include <charconv>
#include <cmath>

namespace shadeproof::model::detail {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string escape_pointer_token(std::string_view token) {
  std::string escaped;
  for (const char c : token) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return escaped;
}

std::string json_kind(const json& value) {
  if (value.is_number()) return "number";
  return value.type_name();  // "null", "boolean", "string", "array", "object"
}

void JsonField::fail(const std::string& problem) const {
  throw InputError(*file_, pointer_, problem);
}

void JsonField::expect_object(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) fail("expected an object, got " + json_kind(*value_));
  for (const auto& [key, unused] : value_->items()) {
    bool known = false;
    for (const auto name : allowed) known = known || key == name;
    if (known) continue;
    std::string expected;
    for (const auto name : allowed) expected += (expected.empty() ? "" : ", ") + std::string(name);
    member(key).fail("unknown key '" + key + "' (expected one of: " + expected + ")");
  }
}

bool JsonField::has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

std::optional<JsonField> JsonField::find(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return member(std::string(key));
}

JsonField JsonField::required(std::string_view key) const {
  if (!has(key)) fail("missing required key '" + std::string(key) + "'");
  return member(std::string(key));
}

JsonField JsonField::member(const std::string& key) const {
  return JsonField(value_->at(key), pointer_ + "/" + escape_pointer_token(key), *file_);
}

std::size_t JsonField::array_size() const {
  if (!value_->is_array()) fail("expected an array, got " + json_kind(*value_));
  return value_->size();
}

JsonField JsonField::element(std::size_t index) const {
  return JsonField(value_->at(index), pointer_ + "/" + std::to_string(index), *file_);
}

double JsonField::number() const {
  if (!value_->is_number()) fail("expected a number, got " + json_kind(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("must be finite, got " + format_number(v));
  return v;
}

double JsonField::number_in(double lo, bool lo_open, double hi, bool hi_open) const {
  const double v = number();
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  if (above && below) return v;
  std::string range;
  if (hi == kInf)
    range = (lo_open ? "> " : ">= ") + format_number(lo);
  else
    range = std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
            format_number(hi) + (hi_open ? ")" : "]");
  fail("must be " + range + ", got " + format_number(v));
}

int JsonField::integer(int lo, int hi) const {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  if (!value_->is_number()) fail("expected an integer in " + range + ", got " + json_kind(*value_));
  // JSON Schema's "integer": any number without a fractional part (2.0 included).
  const double v = value_->get<double>();
  if (!std::isfinite(v) || std::floor(v) != v)
    fail("expected an integer in " + range + ", got " + format_number(v));
  if (v < lo || v > hi) {
    const std::string got = value_->is_number_float() ? format_number(v) : value_->dump();
    fail("must be an integer in " + range + ", got " + got);
  }
  return static_cast<int>(v);
}

bool JsonField::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + json_kind(*value_));
  return value_->get<bool>();
}

std::string JsonField::string() const {
  if (!value_->is_string()) fail("expected a string, got " + json_kind(*value_));
  return value_->get<std::string>();
}

int JsonField::choice(std::initializer_list<std::string_view> names) const {
  std::string expected;
  for (const auto name : names) expected += (expected.empty() ? "" : ", ") + std::string(name);
  if (!value_->is_string())
    fail("expected one of: " + expected + "; got " + json_kind(*value_));
  const auto& text = value_->get_ref<const std::string&>();
  int index = 0;
  for (const auto name : names) {
    if (text == name) return index;
    ++index;
  }
  fail("must be one of: " + expected + "; got '" + text + "'");
}

Vec3 JsonField::vec3() const {
  if (!value_->is_array() || value_->size() != 3)
    fail("expected an array of 3 numbers, got " +
         (value_->is_array() ? "an array of " + std::to_string(value_->size())
                             : json_kind(*value_)));
  return Vec3(element(0).number(), element(1).number(), element(2).number());
}

Color JsonField::color() const {
  const Vec3 v = vec3();
  for (std::size_t i = 0; i < 3; ++i) {
    const double c = v[static_cast<Eigen::Index>(i)];
    if (!(c >= 0)) element(i).fail("a colour component must be >= 0, got " + format_number(c));
    if (c > kMaxColour)
      element(i).fail("a colour component must be <= " + format_number(kMaxColour) + ", got " +
                      format_number(c));
  }
  return v;
}

double number_or(const JsonField& object, std::string_view key, double fallback) {
  const auto field = object.find(key);
  return field ? field->number() : fallback;
}

Vec3 vec3_or(const JsonField& object, std::string_view key, const Vec3& fallback) {
  const auto field = object.find(key);
  return field ? field->vec3() : fallback;
}

Color color_or(const JsonField& object, std::string_view key, const Color& fallback) {
  const auto field = object.find(key);
  return field ? field->color() : fallback;
}

bool boolean_or(const JsonField& object, std::string_view key, bool fallback) {
  const auto field = object.find(key);
  return field ? field->boolean() : fallback;
}

}  // namespace shadeproof::model::detail
