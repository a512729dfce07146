#include "gui/drop.h"

#include <cctype>

namespace topmod {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A URI scheme: a letter, then letters, digits, '+', '-' or '.', then ':' (RFC 3986).
// Single letters are not taken as schemes, so "C:/x" stays a path.
size_t scheme_length(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return 0;
  size_t i = 1;
  while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '+' || s[i] == '-' || s[i] == '.'))
    ++i;
  if (i < 2 || i >= s.size() || s[i] != ':') return 0;
  return i;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string percent_decode(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      const int hi = hex_digit(s[i + 1]), lo = hex_digit(s[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out += char(hi * 16 + lo);
        i += 2;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

std::vector<std::string> parse_dropped_paths(const std::string& text) {
  std::vector<std::string> paths;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == '\0')) line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const size_t n = scheme_length(line);
    if (n == 0) {
      paths.push_back(line);
      continue;
    }
    if (lower(line.substr(0, n)) != "file") continue;
    std::string rest = line.substr(n + 1);
    if (rest.rfind("//", 0) == 0) {
      // file://host/path: the host (empty or "localhost" for this machine) goes.
      const size_t slash = rest.find('/', 2);
      rest = slash == std::string::npos ? std::string() : rest.substr(slash);
    }
    std::string path = percent_decode(rest);
    if (!path.empty()) paths.push_back(path);
  }
  return paths;
}

}  // namespace topmod
