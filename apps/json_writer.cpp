#include "json_writer.h"

#include <charconv>

#include <cmath>
#include <cstdio>

namespace polarscan {
namespace apps {

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

JsonObject& JsonObject::add(const std::string& key, const std::string& json) {
  if (!body_.empty()) body_ += ",";
  body_ += jsonString(key) + ":" + json;
  return *this;
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[32];  // the shortest text that reads back to the same double
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
}

JsonObject& JsonObject::addNumber(const std::string& key, double value) { return add(key, jsonNumber(value)); }

JsonObject& JsonObject::addInteger(const std::string& key, std::int64_t value) { return add(key, std::to_string(value)); }

JsonObject& JsonObject::addBool(const std::string& key, bool value) { return add(key, value ? "true" : "false"); }

JsonObject& JsonObject::addString(const std::string& key, const std::string& value) { return add(key, jsonString(value)); }

JsonObject& JsonObject::addRaw(const std::string& key, const std::string& json) { return add(key, json); }

}  // namespace apps
}  // namespace polarscan
