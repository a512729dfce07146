// STL for rapid prototyping: triangles only, each face's as drawn (dlfl/geometry.h: the
// fan from its first corner of operators.md 0.8 for a convex face, ear clipping for a
// concave one), every facet with its face's outward normal; binary (80-byte header,
// little-endian floats) or ASCII. Read back with equal positions merged, which makes
// the triangles of a closed mesh a closed mesh again (but never pinches distinct
// vertices at one position: io/polygon_source.h). Z-up unless told otherwise
// (UpAxis, io/mesh_io.h).
#include <bit>
#include <cmath>
#include <cstring>

#include "dlfl/geometry.h"
#include "io/export.h"
#include "io/polygon_source.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

static_assert(std::endian::native == std::endian::little, "the binary writers assume a little-endian machine");

namespace {

void put_f32(std::string& out, double v) {
  const float f = float(v);
  char b[4];
  std::memcpy(b, &f, 4);
  out.append(b, 4);
}

float get_f32(const char* p) {
  float f;
  std::memcpy(&f, p, 4);
  return f;
}

// Calls emit(normal, p0, p1, p2) for every triangle of every exported face: d-2 a face,
// as the binary header counts them; in the file's axes.
template <class Emit>
void for_each_triangle(const Mesh& mesh, UpAxis up, Emit&& emit) {
  FaceTriangulator tri;
  for (FaceId f : mesh.faces()) {
    if (!is_exported_face(mesh, f)) continue;
    const Vec3 n = to_file_axes(face_normal(mesh, f), up);
    tri.run(mesh, f);
    const std::vector<Vec3>& p = tri.points();
    for (size_t k = 0; k < tri.num_triangles(); ++k) {
      const LocalTriangle t = tri.triangle(k);
      emit(n, to_file_axes(p[t[0]], up), to_file_axes(p[t[1]], up), to_file_axes(p[t[2]], up));
    }
  }
}

}  // namespace

std::string write_stl_bytes(const Mesh& mesh, bool ascii, std::vector<std::string>* warnings, UpAxis up) {
  if (warnings) add_exactness_warnings(mesh, "STL", *warnings);
  if (ascii) {
    OutBuffer out(mesh.num_faces() * 400 + 64);
    out.append("solid topmod\n");
    auto vec = [&](const Vec3& v) {
      out.put_double(v.x);
      out.put_char(' ');
      out.put_double(v.y);
      out.put_char(' ');
      out.put_double(v.z);
      out.put_char('\n');
    };
    for_each_triangle(mesh, up, [&](const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c) {
      out.append("  facet normal ");
      vec(n);
      out.append("    outer loop\n      vertex ");
      vec(a);
      out.append("      vertex ");
      vec(b);
      out.append("      vertex ");
      vec(c);
      out.append("    endloop\n  endfacet\n");
    });
    out.append("endsolid topmod\n");
    return out.take();
  }
  std::string out;
  size_t triangles = 0;
  for (FaceId f : mesh.faces())
    if (is_exported_face(mesh, f)) triangles += mesh.degree(f) - 2;
  if (triangles > 0xffffffffu)
    throw IoError("STL: " + std::to_string(triangles) + " triangles are more than binary STL can count");
  out.reserve(84 + 50 * triangles);
  // The header must not start with "solid", which would mark an ASCII file.
  std::string header = "TopMod binary STL";
  header.resize(80, ' ');
  out += header;
  const uint32_t count = uint32_t(triangles);
  out.append(reinterpret_cast<const char*>(&count), 4);
  for_each_triangle(mesh, up, [&](const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c) {
    for (const Vec3* v : {&n, &a, &b, &c}) {
      put_f32(out, v->x);
      put_f32(out, v->y);
      put_f32(out, v->z);
    }
    out.append(2, '\0');  // attribute byte count
  });
  return out;
}

namespace {

bool looks_binary(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  return uint64_t(bytes.size()) == 84 + 50 * uint64_t(count);
}

// The ASCII grammar: solid NAME { facet normal X Y Z outer loop (vertex X Y Z){3}
// endloop endfacet } endsolid NAME. Keywords are matched case-insensitively.
class AsciiStl {
 public:
  AsciiStl(std::string_view text, const std::string& name) : lines_(text), name_(name) {}

  std::vector<StlTriangle> parse(std::vector<uint64_t>* facet_lines) {
    std::vector<StlTriangle> out;
    expect_word("solid");
    rest_ = {};  // the solid's name
    while (true) {
      const std::string w = word();
      if (w == "endsolid") break;
      if (w != "facet") fail(name_, line_, "expected 'facet' or 'endsolid', found " + quote(w));
      const uint64_t facet_line = line_;
      StlTriangle t;
      expect_word("normal");
      t.normal = vec();
      expect_word("outer");
      expect_word("loop");
      for (auto& p : t.p) {
        expect_word("vertex");
        p = vec();
      }
      expect_word("endloop");
      expect_word("endfacet");
      out.push_back(t);
      if (facet_lines) facet_lines->push_back(facet_line);
    }
    return out;
  }

 private:
  // The next whitespace-separated token, lower-cased; "" at the end of the file.
  std::string word() {
    while (true) {
      while (!rest_.empty() && (rest_.front() == ' ' || rest_.front() == '\t')) rest_.remove_prefix(1);
      if (!rest_.empty()) break;
      if (!lines_.next(rest_)) return "";
      line_ = lines_.line_number();
    }
    size_t n = 0;
    while (n < rest_.size() && rest_[n] != ' ' && rest_[n] != '\t') ++n;
    std::string w(rest_.substr(0, n));
    rest_.remove_prefix(n);
    for (char& c : w) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return w;
  }
  void expect_word(const char* w) {
    const std::string got = word();
    if (got != w)
      fail(name_, line_,
           std::string("expected '") + w + "', found " + (got.empty() ? "the end of the file" : quote(got)));
  }
  Vec3 vec() {
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const std::string w = word();
      const char* b = w.data();
      double d = 0;
      const auto r = std::from_chars(b, b + w.size(), d);
      if (w.empty() || r.ec != std::errc() || r.ptr != b + w.size() || !std::isfinite(d))
        fail(name_, line_, "expected a number, found " + (w.empty() ? std::string("the end of the file") : quote(w)));
      v[i] = d;
    }
    return v;
  }

  LineReader lines_;
  std::string_view rest_;
  const std::string& name_;
  uint64_t line_ = 0;
};

std::vector<StlTriangle> read_binary(std::string_view bytes, const std::string& name) {
  uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  std::vector<StlTriangle> out(count);
  for (uint32_t i = 0; i < count; ++i) {
    const char* p = bytes.data() + 84 + 50 * size_t(i);
    StlTriangle& t = out[i];
    Vec3* v[4] = {&t.normal, &t.p[0], &t.p[1], &t.p[2]};
    for (int k = 0; k < 4; ++k) {
      *v[k] = Vec3(get_f32(p + 12 * k), get_f32(p + 12 * k + 4), get_f32(p + 12 * k + 8));
      if (k > 0 && !(std::isfinite(v[k]->x) && std::isfinite(v[k]->y) && std::isfinite(v[k]->z)))
        fail(name, 0, "triangle " + std::to_string(i) + " has a coordinate that is not a finite number");
    }
  }
  return out;
}

}  // namespace

std::vector<StlTriangle> read_stl_triangles(std::string_view bytes, const std::string& name) {
  if (looks_binary(bytes)) return read_binary(bytes, name);
  if (bytes.size() >= 5 && bytes.substr(0, 5) == "solid") {
    const std::string_view text = checked_text(bytes, name, "ASCII STL");
    return AsciiStl(text, name).parse(nullptr);
  }
  if (bytes.size() >= 84)
    fail(name, 0,
         "not an STL file: it does not start with 'solid', and its size (" + std::to_string(bytes.size()) +
             " bytes) does not match the triangle count of a binary STL header");
  fail(name, 0, "not an STL file: too short (" + std::to_string(bytes.size()) + " bytes)");
}

ReadResult read_stl_bytes(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  std::vector<uint64_t> lines;
  std::vector<StlTriangle> tris;
  if (!looks_binary(bytes) && bytes.size() >= 5 && bytes.substr(0, 5) == "solid")
    tris = AsciiStl(checked_text(bytes, name, "ASCII STL"), name).parse(&lines);
  else
    tris = read_stl_triangles(bytes, name);
  PolygonSource src;
  src.file_up = options.up;
  src.input.positions.reserve(3 * tris.size());
  for (size_t i = 0; i < tris.size(); ++i) {
    const uint32_t a = uint32_t(src.input.positions.size());
    for (int k = 0; k < 3; ++k) src.input.positions.push_back(from_file_axes(tris[i].p[k], options.up));
    src.input.add_face({a, a + 1, a + 2});
    src.face_line.push_back(lines.empty() ? 0 : lines[i]);
  }
  // Equal positions become one vertex (but never a pinched one).
  size_t degenerate = 0;
  weld_vertices(src, 0, &degenerate);
  if (degenerate)
    src.warnings.push_back(
        located(name, 0, "dropped " + std::to_string(degenerate) + " triangles with two corners at one position"));
  return build_from_polygons(std::move(src), name, options);
}

}  // namespace topmod
