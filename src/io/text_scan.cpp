#include "io/text_scan.h"

namespace topmod::io_detail {

std::string located(const std::string& name, uint64_t line, const std::string& what) {
  return line ? name + ":" + std::to_string(line) + ": " + what : name + ": " + what;
}

void fail(const std::string& name, uint64_t line, const std::string& what) { throw IoError(located(name, line, what)); }

std::string quote(std::string_view token) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  size_t n = 0;
  for (unsigned char c : token) {
    if (++n > 40) {
      out += "...";
      break;
    }
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out + "'";
}

std::string_view checked_text(std::string_view text, const std::string& name, const char* format) {
  auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  using namespace std::string_view_literals;
  if (starts("\x00\x00\xfe\xff"sv) || starts("\xff\xfe\x00\x00"sv))
    fail(name, 0, std::string("the file is UTF-32 text; save it as UTF-8 or ASCII to read it as ") + format);
  if (starts("\xfe\xff"sv) || starts("\xff\xfe"sv))
    fail(name, 0, std::string("the file is UTF-16 text; save it as UTF-8 or ASCII to read it as ") + format);
  if (starts("\xef\xbb\xbf"sv)) text.remove_prefix(3);
  if (const void* nul = std::memchr(text.data(), 0, text.size())) {
    // Name the line so that a user can look at it.
    const char* at = static_cast<const char*>(nul);
    uint64_t line = 1;
    for (const char* q = text.data(); q < at; ++q) line += *q == '\n';
    // UTF-16 without a byte order mark puts a NUL next to every ASCII character.
    const bool utf16 = text.size() >= 4 && ((text[0] == 0) != (text[1] == 0)) && ((text[2] == 0) != (text[3] == 0));
    fail(name, line,
         utf16 ? std::string("the file looks like UTF-16 text; save it as UTF-8 or ASCII to read it as ") + format
               : std::string("the file holds binary data (a NUL byte), not ") + format + " text");
  }
  return text;
}

}  // namespace topmod::io_detail
