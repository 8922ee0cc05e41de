// A JSON object written in the order its entries are added: what both solvers' summary.json and
// their nested profiles are made of. Numbers are written with a fixed number of significant
// digits (the object's precision) and non-finite ones as null; strings are escaped.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ringfrag {

class JsonObject {
 public:
  /// `precision`: significant digits of the numbers (6 is the C++ stream default).
  explicit JsonObject(int precision = 6) : precision_(precision) {}

  JsonObject& number(const std::string& key, double value) {
    return raw(key, number_text(value, precision_));
  }
  JsonObject& number(const std::string& key, double value, int precision) {
    return raw(key, number_text(value, precision));
  }
  /// Integers are written exactly.
  JsonObject& integer(const std::string& key, std::int64_t value) {
    return raw(key, std::to_string(value));
  }
  JsonObject& text(const std::string& key, const std::string& value) {
    return raw(key, quoted(value));
  }
  JsonObject& null(const std::string& key) { return raw(key, "null"); }
  /// A nested object, written on one line.
  JsonObject& object(const std::string& key, const JsonObject& value) {
    return raw(key, value.one_line());
  }
  /// A value already in JSON.
  JsonObject& raw(const std::string& key, std::string json) {
    entries_.emplace_back(key, std::move(json));
    return *this;
  }

  /// The entries so far: key and JSON text, in order.
  const std::vector<std::pair<std::string, std::string>>& entries() const { return entries_; }
  /// The JSON text of entry `key`, empty if there is none.
  std::string value(const std::string& key) const {
    for (const auto& [k, v] : entries_) {
      if (k == key) return v;
    }
    return "";
  }

  /// {"a": 1, "b": 2}
  std::string one_line() const {
    std::string out = "{";
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      out += (i ? ", " : "") + quoted(entries_[i].first) + ": " + entries_[i].second;
    }
    return out + "}";
  }
  /// One entry per line, indented by two spaces, with a final newline.
  std::string document() const {
    std::string out = "{";
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      out += (i ? ",\n  " : "\n  ") + quoted(entries_[i].first) + ": " + entries_[i].second;
    }
    return out + "\n}\n";
  }

  static std::string number_text(double value, int precision) {
    if (!std::isfinite(value)) return "null";
    std::ostringstream o;
    o.precision(precision);
    o << value;
    return o.str();
  }
  static std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char escape[8];
        std::snprintf(escape, sizeof escape, "\\u%04x", c);
        out += escape;
      } else {
        out += c;
      }
    }
    return out + "\"";
  }

 private:
  int precision_;
  std::vector<std::pair<std::string, std::string>> entries_;
};

}  // namespace ringfrag
