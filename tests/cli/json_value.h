#pragma once
// A small JSON reader for the CLI tests: enough to check topmod-cli's output field by
// field (objects keep their keys in order, numbers are doubles). Malformed text throws.
#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace topmod::testing {

struct Json {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  bool b = false;
  double number = 0;
  std::string text;
  std::vector<Json> items;  // Array
  // Object: keys[i] names values[i], in order (two vectors: a pair would need Json complete).
  std::vector<std::string> keys;
  std::vector<Json> values;

  bool has(const std::string& key) const {
    for (const std::string& k : keys)
      if (k == key) return true;
    return false;
  }
  const Json& operator[](const std::string& key) const {
    for (size_t n = 0; n < keys.size(); ++n)
      if (keys[n] == key) return values[n];
    throw std::out_of_range("no key '" + key + "'");
  }
  const Json& operator[](size_t i) const { return items.at(i); }
  long integer() const {
    if (kind != Kind::Number || number != double(long(number))) throw std::runtime_error("not an integer");
    return long(number);
  }
  // An object of integers, as a map (the histograms).
  std::map<std::string, long> int_map() const {
    std::map<std::string, long> m;
    for (size_t n = 0; n < keys.size(); ++n) m[keys[n]] = values[n].integer();
    return m;
  }
  std::vector<long> int_list() const {
    std::vector<long> out;
    for (const auto& v : items) out.push_back(v.integer());
    return out;
  }

  static Json parse(const std::string& s) {
    size_t i = 0;
    Json j = value(s, i);
    space(s, i);
    if (i != s.size()) throw std::runtime_error("trailing text after JSON at offset " + std::to_string(i));
    return j;
  }

 private:
  static void space(const std::string& s, size_t& i) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  static void expect(const std::string& s, size_t& i, char c) {
    space(s, i);
    if (i >= s.size() || s[i] != c)
      throw std::runtime_error(std::string("expected '") + c + "' at offset " + std::to_string(i));
    ++i;
  }
  static std::string string(const std::string& s, size_t& i) {
    expect(s, i, '"');
    std::string out;
    while (i < s.size() && s[i] != '"') {
      if (s[i] == '\\') {
        ++i;
        if (i >= s.size()) break;
        switch (s[i]) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'u':
            out += char(std::strtol(s.substr(i + 1, 4).c_str(), nullptr, 16));
            i += 4;
            break;
          default:
            out += s[i];
        }
        ++i;
      } else {
        out += s[i++];
      }
    }
    expect(s, i, '"');
    return out;
  }
  static Json value(const std::string& s, size_t& i) {
    space(s, i);
    if (i >= s.size()) throw std::runtime_error("unexpected end of JSON");
    Json j;
    const char c = s[i];
    if (c == '{') {
      j.kind = Kind::Object;
      ++i;
      space(s, i);
      if (s[i] == '}') return ++i, j;
      for (;;) {
        std::string key = string(s, i);
        expect(s, i, ':');
        j.keys.push_back(key);
        j.values.push_back(value(s, i));
        space(s, i);
        if (s[i] == ',') {
          ++i;
          continue;
        }
        expect(s, i, '}');
        return j;
      }
    }
    if (c == '[') {
      j.kind = Kind::Array;
      ++i;
      space(s, i);
      if (s[i] == ']') return ++i, j;
      for (;;) {
        j.items.push_back(value(s, i));
        space(s, i);
        if (s[i] == ',') {
          ++i;
          continue;
        }
        expect(s, i, ']');
        return j;
      }
    }
    if (c == '"') {
      j.kind = Kind::String;
      j.text = string(s, i);
      return j;
    }
    if (s.compare(i, 4, "true") == 0) {
      j.kind = Kind::Bool;
      j.b = true;
      i += 4;
      return j;
    }
    if (s.compare(i, 5, "false") == 0) {
      j.kind = Kind::Bool;
      i += 5;
      return j;
    }
    if (s.compare(i, 4, "null") == 0) {
      i += 4;
      return j;
    }
    char* end = nullptr;
    j.number = std::strtod(s.c_str() + i, &end);
    if (end == s.c_str() + i) throw std::runtime_error("bad JSON value at offset " + std::to_string(i));
    j.kind = Kind::Number;
    i = size_t(end - s.c_str());
    return j;
  }
};

}  // namespace topmod::testing
