#pragma once

#include <cstdint>
#include <string>

namespace polarscan {
namespace apps {

/** \brief Builds one JSON object on a single line, keys in insertion order (what `--json` prints). */
class JsonObject {
 public:
  /** \brief A number in the shortest form that reads back to the same double; NaN and infinities become null. */
  JsonObject& addNumber(const std::string& key, double value);
  JsonObject& addInteger(const std::string& key, std::int64_t value);
  JsonObject& addBool(const std::string& key, bool value);
  JsonObject& addString(const std::string& key, const std::string& value);
  /** \brief A value that is already JSON text (a nested object or array). */
  JsonObject& addRaw(const std::string& key, const std::string& json);

  /** \brief The object as text, e.g. {"a":1,"b":"x"}. */
  std::string str() const { return "{" + body_ + "}"; }

 private:
  JsonObject& add(const std::string& key, const std::string& json);
  std::string body_;
};

/** \brief A JSON string literal with quotes and escapes. */
std::string jsonString(const std::string& text);

/** \brief A JSON number in the shortest form that reads back to the same double; "null" for NaN, infinities. */
std::string jsonNumber(double value);

}  // namespace apps
}  // namespace polarscan
