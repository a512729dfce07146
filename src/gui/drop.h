#pragma once
// What a drag and drop onto the modeler carries, as FLTK hands it over: a text of
// file:// URIs (text/uri-list, percent-encoded) or plain paths, one a line. GUI-free so
// that it is unit-tested; the window's FL_PASTE handler calls it.
#include <string>
#include <vector>

namespace topmod {

// The local paths in a dropped text, in order. Lines are separated by "\n" or "\r\n";
// empty lines and "#" comment lines (RFC 2483) are skipped. A "file:" URI loses its
// scheme and host ("file:///a", "file://localhost/a" and "file:/a" all give "/a") and
// is percent-decoded ("%20" is a space; a malformed escape is kept as written). Other
// URI schemes (http:, ...) are not local files and are skipped. A line without a
// scheme is a path taken literally (a '%' in a file name stays).
std::vector<std::string> parse_dropped_paths(const std::string& text);

// "%41" -> "A"; malformed escapes are kept.
std::string percent_decode(const std::string& s);

}  // namespace topmod
