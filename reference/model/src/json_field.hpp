// Reading validated values out of a parsed scene.json (private to the loader).
//
// A JsonField is one value of the document together with its JSON pointer (RFC 6901) and the
// file it came from, so that every refusal names file, pointer and problem
// (InputError). Readers check the type, finiteness and range of what they return; objects are
// checked against the exact set of keys they may hold.
#pragma once

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/scene.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace shadeproof::model::detail {

using nlohmann::json;

// "190", "0.1", "-1e-300": the shortest text that reads back as the same double.
std::string format_number(double value);
// RFC 6901 escaping of one reference token: '~' → "~0", '/' → "~1".
std::string escape_pointer_token(std::string_view token);
// "string", "number", "array", … for "expected …, got <kind>" messages.
std::string json_kind(const json& value);

class JsonField {
 public:
  JsonField(const json& value, std::string pointer, const std::string& file)
      : value_(&value), pointer_(std::move(pointer)), file_(&file) {}

  const json& value() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& file() const { return *file_; }
  [[noreturn]] void fail(const std::string& problem) const;

  // Objects. expect_object refuses anything that is not an object and any key not in
  // `allowed` ("unknown key 'colour' (expected one of: ambient, diffuse)").
  void expect_object(std::initializer_list<std::string_view> allowed) const;
  bool has(std::string_view key) const;
  std::optional<JsonField> find(std::string_view key) const;
  JsonField required(std::string_view key) const;  // "missing required key 'eye'"
  JsonField member(const std::string& key) const;  // the key exists (iteration)

  // Arrays: size() refuses non-arrays ("expected an array").
  std::size_t array_size() const;
  JsonField element(std::size_t index) const;

  // Scalars.
  double number() const;                     // finite
  double number_in(double lo, bool lo_open, double hi, bool hi_open) const;
  double positive() const { return number_in(0, true, kInf, true); }
  double non_negative() const { return number_in(0, false, kInf, true); }
  int integer(int lo, int hi) const;         // an integral number in lo..hi
  bool boolean() const;
  std::string string() const;
  // One of `names`, returned as its index ("must be one of: flat, gouraud, phong; got 'x'").
  int choice(std::initializer_list<std::string_view> names) const;

  // Arrays of exactly 3 finite numbers; colours also need every component in
  // [0, kMaxColour].
  Vec3 vec3() const;
  Color color() const;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  // The largest colour component and light intensity: with every other factor at the edge
  // of its range (an attenuation of 1e9, a Cook–Torrance peak of 3e5), a pixel stays far
  // below float32's 3.4e38, so no backend overflows to inf on an accepted scene.
  static constexpr double kMaxColour = 1e6;

 private:
  const json* value_;
  std::string pointer_;
  const std::string* file_;
};

// Optional members with their defaults.
double number_or(const JsonField& object, std::string_view key, double fallback);
Vec3 vec3_or(const JsonField& object, std::string_view key, const Vec3& fallback);
Color color_or(const JsonField& object, std::string_view key, const Color& fallback);
bool boolean_or(const JsonField& object, std::string_view key, bool fallback);
template <typename Enum>
Enum choice_or(const JsonField& object, std::string_view key,
               std::initializer_list<std::string_view> names, Enum fallback) {
  const auto field = object.find(key);
  return field ? static_cast<Enum>(field->choice(names)) : fallback;
}

}  // namespace shadeproof::model::detail
