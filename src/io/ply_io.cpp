// PLY (Turk 1994): vertices (float x y z) and polygon faces, binary little-endian or
// ASCII, optionally with one normal per vertex (io/export.h says which). Texture
// coordinates are not written (PLY has no standard per-corner layout for them; OBJ and
// glTF carry them). The reader takes any PLY of
// vertices and faces (io/export.h); every count in the file is checked against the
// bytes left before anything is allocated for it.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "io/export.h"
#include "io/polygon_source.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

std::string write_ply_bytes(const Mesh& mesh, bool ascii, std::vector<std::string>* warnings, UpAxis up, bool normals) {
  if (warnings) add_exactness_warnings(mesh, "PLY", *warnings);
  const VertexNumbers vnum(mesh);
  size_t faces = 0;
  uint32_t max_degree = 0;
  for (FaceId f : mesh.faces())
    if (is_exported_face(mesh, f)) {
      ++faces;
      max_degree = std::max(max_degree, mesh.degree(f));
    }
  // The count type of the index list: uchar is what most readers expect; wider only
  // when a face needs it.
  const bool wide = max_degree > 255;
  OutBuffer out(mesh.num_vertices() * (ascii ? 40 : 12) + mesh.num_corners() * (ascii ? 8 : 4) + 512);
  out.append("ply\n");
  out.append(ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n");
  out.append("comment written by TopMod\n");
  out.append("element vertex ");
  out.put_uint(mesh.num_vertices());
  out.append("\nproperty float x\nproperty float y\nproperty float z\n");
  if (normals) out.append("property float nx\nproperty float ny\nproperty float nz\n");
  out.append("element face ");
  out.put_uint(faces);
  out.append(wide ? "\nproperty list uint int vertex_indices\nend_header\n"
                  : "\nproperty list uchar int vertex_indices\nend_header\n");
  auto put_bytes = [&](const void* p, size_t n) {
    char* c = out.room(n);
    std::memcpy(c, p, n);
    out.commit(c + n);
  };
  // A vertex's normal: the smooth one, which every corner at the vertex has with no crease.
  ShadingNormals shading;
  if (normals) shading = shading_normals(mesh, 180);
  for (VertexId v : mesh.vertices()) {
    const Vec3 p = to_file_axes(mesh.position(v), up);
    Vec3 n(0, 0, 1);  // for a vertex of no written face
    if (normals && !mesh.is_point_sphere(v))
      for (CornerId c : mesh.vertex_corners(v))
        if (is_exported_face(mesh, mesh.face(c))) {
          n = shading.corner[c.idx];
          break;
        }
    n = to_file_axes(n, up);
    for (int k = 0; k < (normals ? 6 : 3); ++k) {
      const float f = float(k < 3 ? p[k] : n[k - 3]);
      if (ascii) {
        if (k) out.put_char(' ');
        out.put_double(double(f));  // the float's exact value, shortest
      } else {
        put_bytes(&f, 4);
      }
    }
    if (ascii) out.put_char('\n');
  }
  for (FaceId f : mesh.faces()) {
    if (!is_exported_face(mesh, f)) continue;
    const uint32_t d = mesh.degree(f);
    if (ascii) {
      out.put_uint(d);
    } else if (wide) {
      put_bytes(&d, 4);
    } else {
      const uint8_t d8 = uint8_t(d);
      put_bytes(&d8, 1);
    }
    for (CornerId c : mesh.face_corners(f)) {
      const int32_t i = int32_t(vnum[mesh.vertex(c)]);
      if (ascii) {
        out.put_char(' ');
        out.put_uint(uint64_t(i));
      } else {
        put_bytes(&i, 4);
      }
    }
    if (ascii) out.put_char('\n');
  }
  return out.take();
}

namespace {

enum class Scalar : uint8_t { i8, u8, i16, u16, i32, u32, f32, f64 };
enum class Format : uint8_t { ascii, little, big };

size_t scalar_size(Scalar t) {
  switch (t) {
    case Scalar::i8:
    case Scalar::u8:
      return 1;
    case Scalar::i16:
    case Scalar::u16:
      return 2;
    case Scalar::i32:
    case Scalar::u32:
    case Scalar::f32:
      return 4;
    case Scalar::f64:
      return 8;
  }
  return 8;
}

bool is_integer_type(Scalar t) { return t != Scalar::f32 && t != Scalar::f64; }

// Both the names of the 1994 paper and the sized ones later writers use.
bool parse_scalar_type(std::string_view w, Scalar& t) {
  static constexpr std::pair<std::string_view, Scalar> kNames[] = {
      {"char", Scalar::i8},   {"int8", Scalar::i8},     {"uchar", Scalar::u8},   {"uint8", Scalar::u8},
      {"short", Scalar::i16}, {"int16", Scalar::i16},   {"ushort", Scalar::u16}, {"uint16", Scalar::u16},
      {"int", Scalar::i32},   {"int32", Scalar::i32},   {"uint", Scalar::u32},   {"uint32", Scalar::u32},
      {"float", Scalar::f32}, {"float32", Scalar::f32}, {"double", Scalar::f64}, {"float64", Scalar::f64}};
  for (const auto& [n, k] : kNames)
    if (n == w) {
      t = k;
      return true;
    }
  return false;
}

const char* scalar_name(Scalar t) {
  static constexpr const char* kNames[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double"};
  return kNames[size_t(t)];
}

// The range an integer type holds (for ASCII values, which could say anything).
void integer_range(Scalar t, double& lo, double& hi) {
  switch (t) {
    case Scalar::i8:
      lo = -128, hi = 127;
      return;
    case Scalar::u8:
      lo = 0, hi = 255;
      return;
    case Scalar::i16:
      lo = -32768, hi = 32767;
      return;
    case Scalar::u16:
      lo = 0, hi = 65535;
      return;
    case Scalar::i32:
      lo = -2147483648.0, hi = 2147483647.0;
      return;
    default:
      lo = 0, hi = 4294967295.0;
      return;
  }
}

struct Property {
  std::string name;
  bool list = false;
  Scalar count_type = Scalar::u8;  // lists only
  Scalar type = Scalar::f32;       // the value's, or each item's
};

struct Element {
  std::string name;
  uint64_t count = 0;
  uint64_t line = 0;  // of its declaration
  std::vector<Property> props;
  // Bytes a record takes at the least: binary, its scalars and list counts; ASCII, a
  // character and a separator for each of them.
  uint64_t min_record_bytes(Format f) const {
    uint64_t n = 0;
    for (const Property& p : props) n += f == Format::ascii ? 2 : scalar_size(p.list ? p.count_type : p.type);
    return n;
  }
  int find(std::string_view n) const {
    for (size_t i = 0; i < props.size(); ++i)
      if (props[i].name == n) return int(i);
    return -1;
  }
};

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  size_t data_offset = 0;
  uint64_t lines = 0;  // the header's lines (the data's first line is lines + 1)
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> w;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const size_t b = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > b) w.push_back(line.substr(b, i - b));
  }
  return w;
}

Header parse_header(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) fail(name, 0, "the file is empty: expected a PLY header");
  Header h;
  bool have_format = false;
  size_t pos = 0;
  while (true) {
    const size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos)
      fail(name, h.lines + 1,
           h.lines == 0 ? "not a PLY file: it does not start with a line 'ply'"
                        : "the header ends without an 'end_header' line (the file is cut short or not a PLY file)");
    std::string_view line = bytes.substr(pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = nl + 1;
    const uint64_t ln = ++h.lines;
    if (ln == 1) {
      if (line != "ply") fail(name, 1, "not a PLY file: it does not start with a line 'ply'");
      continue;
    }
    const std::vector<std::string_view> w = split_words(line);
    if (w.empty()) continue;  // a blank line says nothing
    const std::string_view kw = w[0];
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "end_header") {
      if (w.size() != 1) fail(name, ln, "unexpected words after 'end_header'");
      if (!have_format) fail(name, ln, "the header has no 'format' line");
      h.data_offset = pos;
      return h;
    }
    if (kw == "format") {
      if (have_format) fail(name, ln, "a second 'format' line");
      if (w.size() != 3) fail(name, ln, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (w[1] == "ascii")
        h.format = Format::ascii;
      else if (w[1] == "binary_little_endian")
        h.format = Format::little;
      else if (w[1] == "binary_big_endian")
        h.format = Format::big;
      else
        fail(name, ln,
             "unknown PLY format " + quote(w[1]) + " (known: ascii, binary_little_endian, binary_big_endian)");
      if (w[2] != "1.0") fail(name, ln, "unsupported PLY version " + quote(w[2]) + " (known: 1.0)");
      have_format = true;
      continue;
    }
    if (kw == "element") {
      if (w.size() != 3) fail(name, ln, "expected 'element NAME COUNT'");
      Scanner s(w[2]);
      int64_t n = 0;
      if (!s.integer(n) || !s.at_end())
        fail(name, ln, "element " + quote(w[1]) + ": the count " + quote(w[2]) + " is not a whole number");
      if (n < 0) fail(name, ln, "element " + quote(w[1]) + ": the count " + std::string(w[2]) + " is negative");
      for (const Element& e : h.elements)
        if (e.name == w[1]) fail(name, ln, "element " + quote(w[1]) + " is declared twice");
      h.elements.push_back({std::string(w[1]), uint64_t(n), ln, {}});
      continue;
    }
    if (kw == "property") {
      if (h.elements.empty()) fail(name, ln, "a property before any 'element' line");
      Element& e = h.elements.back();
      Property p;
      auto type_of = [&](std::string_view t) {
        Scalar k;
        if (!parse_scalar_type(t, k))
          fail(name, ln,
               "unknown property type " + quote(t) +
                   " (known: char, uchar, short, ushort, int, uint, float, double, int8 .. float64)");
        return k;
      };
      if (w.size() >= 2 && w[1] == "list") {
        if (w.size() != 5) fail(name, ln, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        p.list = true;
        p.count_type = type_of(w[2]);
        p.type = type_of(w[3]);
        if (!is_integer_type(p.count_type))
          fail(name, ln, "the count type of list " + quote(w[4]) + " is " + quote(w[2]) + ", not an integer type");
        p.name = std::string(w[4]);
      } else {
        if (w.size() != 3) fail(name, ln, "expected 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME'");
        p.type = type_of(w[1]);
        p.name = std::string(w[2]);
      }
      if (e.find(p.name) >= 0)
        fail(name, ln, "property " + quote(p.name) + " is declared twice in element " + quote(e.name));
      e.props.push_back(std::move(p));
      continue;
    }
    fail(name, ln, "unknown header line " + quote(kw) + " (known: format, element, property, comment, end_header)");
  }
}

// Which value is being read, for messages (worded only when one is needed).
struct What {
  enum Kind { property, length, item, index } kind;
  const Property* p;
  uint64_t i = 0;
  std::string text() const {
    switch (kind) {
      case property:
        return "property " + quote(p->name);
      case length:
        return "the length of list " + quote(p->name);
      case item:
        return "an item of list " + quote(p->name);
      case index:
        return "vertex index " + std::to_string(i);
    }
    return "";
  }
};

// The data after the header, value by value, in either encoding. Messages name the
// record being read ("face 3: ...") and, for ASCII, its line.
class Body {
 public:
  Body(std::string_view data, Format f, const std::string& name, uint64_t first_line)
      : p_(data.data()), end_(data.data() + data.size()), format_(f), name_(name), line_(first_line) {}

  size_t remaining() const { return size_t(end_ - p_); }
  uint64_t line() const { return format_ == Format::ascii ? line_ : 0; }
  void set_record(const Element* e, uint64_t index) {
    element_ = e;
    index_ = index;
  }
  // Goes past blanks, so that line() is the line of the next value.
  void skip_space() {
    if (format_ != Format::ascii) return;
    while (p_ < end_ && is_space(*p_)) line_ += *p_++ == '\n';
  }

  [[noreturn]] void fail_here(const std::string& what) const {
    fail(name_, line(), element_->name + " " + std::to_string(index_) + ": " + what);
  }

  // One value of type t; `what` names it in messages.
  double value(Scalar t, const What& what) {
    if (format_ == Format::ascii) return text_value(t, what);
    const size_t n = scalar_size(t);
    if (remaining() < n) truncated(what);
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if (format_ == Format::big) std::reverse(b, b + n);
    switch (t) {
      case Scalar::i8:
        return double(int8_t(b[0]));
      case Scalar::u8:
        return double(b[0]);
      case Scalar::i16:
        return double(std::bit_cast<int16_t>(load<uint16_t>(b)));
      case Scalar::u16:
        return double(load<uint16_t>(b));
      case Scalar::i32:
        return double(std::bit_cast<int32_t>(load<uint32_t>(b)));
      case Scalar::u32:
        return double(load<uint32_t>(b));
      case Scalar::f32:
        return double(std::bit_cast<float>(load<uint32_t>(b)));
      case Scalar::f64:
        return std::bit_cast<double>(load<uint64_t>(b));
    }
    return 0;
  }

  // A list's length, checked against the bytes left (so that no list claims more items
  // than the file holds).
  uint64_t list_length(const Property& p) {
    const double d = value(p.count_type, What{What::length, &p});
    if (d < 0) fail_here("list " + quote(p.name) + " has a negative length (" + std::to_string(int64_t(d)) + ")");
    const uint64_t n = uint64_t(d);
    const uint64_t item = format_ == Format::ascii ? 2 : scalar_size(p.type);
    if (n > (uint64_t(remaining()) + (format_ == Format::ascii ? 1 : 0)) / item)
      fail_here("list " + quote(p.name) + " claims " + std::to_string(n) + " items, more than the " +
                std::to_string(remaining()) + " bytes left in the file can hold");
    return n;
  }

 private:
  template <class T>
  static T load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }

  [[noreturn]] void truncated(const What& what) const {
    fail_here("the file ends before " + what.text() + " (" + element_->name + " " + std::to_string(index_) + " of " +
              std::to_string(element_->count) + ")");
  }

  double text_value(Scalar t, const What& what) {
    skip_space();
    if (p_ >= end_) truncated(what);
    const char* b = p_;
    while (p_ < end_ && !is_space(*p_)) ++p_;
    const std::string_view tok(b, size_t(p_ - b));
    Scanner s(tok);
    if (is_integer_type(t)) {
      int64_t v = 0;
      if (!s.integer(v) || !s.at_end())
        fail_here(what.text() + ": " + quote(tok) + " is not a whole number (declared " + scalar_name(t) + ")");
      double lo, hi;
      integer_range(t, lo, hi);
      if (double(v) < lo || double(v) > hi)
        fail_here(what.text() + ": " + std::string(tok) + " does not fit the declared type " + scalar_name(t));
      return double(v);
    }
    double d = 0;
    if (!s.number(d) || !s.at_end()) fail_here(what.text() + ": " + quote(tok) + " is not a number");
    return d;
  }

  const char* p_;
  const char* end_;
  Format format_;
  const std::string& name_;
  uint64_t line_;
  const Element* element_ = nullptr;
  uint64_t index_ = 0;
};

// The vertex properties the reader keeps, by their index in the element (-1: absent).
struct VertexLayout {
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
  int uv[2] = {-1, -1};
};

VertexLayout vertex_layout(const Element& e, const std::string& name) {
  VertexLayout l;
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    l.xyz[k] = e.find(axes[k]);
    if (l.xyz[k] < 0) fail(name, e.line, "element 'vertex' has no property '" + std::string(axes[k]) + "'");
  }
  const char* normals[3] = {"nx", "ny", "nz"};
  for (int k = 0; k < 3; ++k) l.normal[k] = e.find(normals[k]);
  if (l.normal[0] < 0 || l.normal[1] < 0 || l.normal[2] < 0) l.normal[0] = l.normal[1] = l.normal[2] = -1;
  static constexpr std::pair<const char*, const char*> kUv[] = {
      {"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  for (const auto& [u, v] : kUv)
    if (e.find(u) >= 0 && e.find(v) >= 0) {
      l.uv[0] = e.find(u);
      l.uv[1] = e.find(v);
      break;
    }
  for (int i : {l.xyz[0], l.xyz[1], l.xyz[2], l.normal[0], l.normal[1], l.normal[2], l.uv[0], l.uv[1]})
    if (i >= 0 && e.props[size_t(i)].list)
      fail(name, e.line, "property '" + e.props[size_t(i)].name + "' of element 'vertex' is a list, not a number");
  return l;
}

}  // namespace

ReadResult read_ply_bytes(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  const Header h = parse_header(bytes, name);
  Body body(bytes.substr(h.data_offset), h.format, name, h.lines + 1);

  uint64_t num_vertices = 0;
  for (const Element& e : h.elements)
    if (e.name == "vertex") num_vertices = e.count;

  PolygonSource src;
  src.file_up = options.up;
  PolygonMeshInput& in = src.input;
  std::vector<Vec3> normals;  // per vertex, when the file has them
  std::vector<Vec2> uvs;      // per vertex, when the file has them
  std::vector<double> values;
  for (const Element& e : h.elements) {
    if (e.props.empty() || e.count == 0) continue;  // a record of no properties takes no bytes
    // Every record takes at least min_record_bytes: a count the rest of the file cannot
    // hold is refused before anything is allocated for it.
    const uint64_t least = e.min_record_bytes(h.format);
    const uint64_t room = uint64_t(body.remaining()) + (h.format == Format::ascii ? 1 : 0);
    if (e.count > room / least)
      fail(name, e.line,
           "element " + quote(e.name) + " declares " + std::to_string(e.count) + " records of at least " +
               std::to_string(least) + " bytes" + (h.format == Format::ascii ? " (as text)" : "") + ", more than the " +
               std::to_string(body.remaining()) + " bytes left in the file");
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    VertexLayout vl;
    int index_list = -1;
    if (is_vertex) {
      if (e.count > uint64_t(Mesh::kNone) - 1)
        fail(name, e.line,
             "element 'vertex' declares " + std::to_string(e.count) + " vertices, more than TopMod can number");
      vl = vertex_layout(e, name);
      in.positions.reserve(e.count);
      if (vl.normal[0] >= 0) normals.reserve(e.count);
      if (vl.uv[0] >= 0) uvs.reserve(e.count);
    } else if (is_face) {
      index_list = e.find("vertex_indices");
      if (index_list < 0) index_list = e.find("vertex_index");
      if (index_list < 0 || !e.props[size_t(index_list)].list)
        fail(name, e.line, "element 'face' has no list property 'vertex_indices' (or 'vertex_index')");
      in.face_offsets.reserve(e.count + 1);
      src.face_line.reserve(e.count);
    }
    values.assign(e.props.size(), 0.0);
    for (uint64_t r = 0; r < e.count; ++r) {
      body.set_record(&e, r);
      body.skip_space();
      const uint64_t record_line = body.line();
      for (size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        if (!p.list) {
          values[k] = body.value(p.type, What{What::property, &p});
          continue;
        }
        const uint64_t n = body.list_length(p);
        if (int(k) != index_list) {
          for (uint64_t i = 0; i < n; ++i) body.value(p.type, What{What::item, &p, i});
          continue;
        }
        if (n < 3) body.fail_here("a face needs at least 3 vertices, this one has " + std::to_string(n));
        if (in.face_vertices.size() + n >= uint64_t(Mesh::kNone))
          body.fail_here("more face corners than TopMod can number");
        for (uint64_t i = 0; i < n; ++i) {
          const double d = body.value(p.type, What{What::index, &p, i});
          if (d != std::floor(d)) body.fail_here("vertex index " + std::to_string(d) + " is not a whole number");
          if (d < 0) body.fail_here("vertex index " + std::to_string(int64_t(std::max(d, -9.2e18))) + " is negative");
          if (!(d < double(num_vertices)))
            body.fail_here("vertex index " + std::to_string(uint64_t(std::min(d, 1.8e19))) + " is out of range: " +
                           (num_vertices ? "the file has " + std::to_string(num_vertices) + " vertices (0 to " +
                                               std::to_string(num_vertices - 1) + ")"
                                         : std::string("the file has no vertices")));
          in.face_vertices.push_back(uint32_t(d));
        }
      }
      if (is_vertex) {
        auto vec = [&](const int(&idx)[3], const char* what) {
          const Vec3 v(values[size_t(idx[0])], values[size_t(idx[1])], values[size_t(idx[2])]);
          if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
            body.fail_here(std::string(what) + " has a coordinate that is not a finite number (NaN or infinity)");
          return from_file_axes(v, options.up);
        };
        in.positions.push_back(vec(vl.xyz, "the position"));
        if (vl.normal[0] >= 0) normals.push_back(vec(vl.normal, "the normal"));
        if (vl.uv[0] >= 0) {
          const Vec2 t(values[size_t(vl.uv[0])], values[size_t(vl.uv[1])]);
          if (!std::isfinite(t.u) || !std::isfinite(t.v))
            body.fail_here("the texture coordinate is not a finite number (NaN or infinity)");
          uvs.push_back(t);
        }
      } else if (is_face) {
        in.face_offsets.push_back(uint32_t(in.face_vertices.size()));
        src.face_line.push_back(record_line);
      }
    }
  }
  // Per-vertex attributes become per-corner ones: every corner takes its vertex's.
  if (!uvs.empty()) {
    in.texcoords.reserve(in.face_vertices.size());
    for (uint32_t v : in.face_vertices) in.texcoords.push_back(uvs[v]);
  }
  if (!normals.empty()) {
    in.normals.reserve(in.face_vertices.size());
    for (uint32_t v : in.face_vertices) in.normals.push_back(normals[v]);
  }
  return build_from_polygons(std::move(src), name, options);
}

}  // namespace topmod
