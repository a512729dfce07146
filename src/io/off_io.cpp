// OFF (Geomview, CGAL): "OFF", then "V F E", V vertex lines, F face lines
// "n i0 .. i(n-1) [colour]", 0-based indices, '#' comments. The ST/C/N prefixes add
// values after x y z on a vertex line, which are skipped.
#include <cmath>

#include "io/mesh_io.h"
#include "io/polygon_source.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

namespace {

// The next line with content, without its comment. False at the end of the text.
bool next_content(LineReader& lines, std::string_view& out) {
  std::string_view line;
  while (lines.next(line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    Scanner s(line);
    s.skip_blanks();
    if (!s.at_end()) {
      out = std::string_view(s.p, size_t(s.end - s.p));
      return true;
    }
  }
  return false;
}

uint64_t read_count(Scanner& s, const char* what, const std::string& name, uint64_t line) {
  s.skip_blanks();
  int64_t v = 0;
  const char* at = s.p;
  if (!s.integer(v) || !s.at_boundary()) {
    s.p = at;
    fail(name, line, std::string("expected the number of ") + what + ", found " + quote(s.token_here()));
  }
  if (v < 0) fail(name, line, std::string("the number of ") + what + " is negative (" + std::to_string(v) + ")");
  return uint64_t(v);
}

}  // namespace

ReadResult read_off_text(std::string_view text0, const std::string& name, const ReadOptions& options) {
  const std::string_view text = checked_text(text0, name, "OFF");
  LineReader lines(text);
  std::string_view line;
  if (!next_content(lines, line)) fail(name, 0, "the file is empty: expected an OFF header");
  Scanner s(line);
  const std::string_view kw = s.word();
  uint64_t ln = lines.line_number();
  if (kw.size() < 3 || kw.substr(kw.size() - 3) != "OFF")
    fail(name, ln, "expected the OFF header keyword, found " + quote(kw));
  {
    const std::string_view prefix = kw.substr(0, kw.size() - 3);
    for (char c : prefix) {
      if (c == '4' || c == 'n')
        fail(name, ln,
             "4-dimensional and n-dimensional OFF (" + std::string(kw) + ") is not supported: only 3D meshes");
    }
    std::string_view rest = prefix;
    if (rest.substr(0, 2) == "ST") rest.remove_prefix(2);
    if (!rest.empty() && rest[0] == 'C') rest.remove_prefix(1);
    if (!rest.empty() && rest[0] == 'N') rest.remove_prefix(1);
    if (!rest.empty()) fail(name, ln, "unknown OFF variant " + quote(kw));
  }
  s.skip_blanks();
  if (!s.at_end() && s.token_here() == "BINARY") fail(name, ln, "binary OFF is not supported: only text OFF");
  if (s.at_end()) {  // the counts are on a line of their own
    if (!next_content(lines, line))
      fail(name, ln, "the file ends after the header: expected the vertex and face counts");
    s = Scanner(line);
    ln = lines.line_number();
  }
  const uint64_t nv = read_count(s, "vertices", name, ln);
  const uint64_t nf = read_count(s, "faces", name, ln);
  // Never allocate from a number in the file without a bound: every vertex needs a
  // line of at least "0 0 0" and every face one of at least "1 0".
  const uint64_t room = lines.remaining() + 1;
  if (nv > room / 6 || nf > room / 4 || nv * 6 + nf * 4 > room + 2)
    fail(name, ln,
         "the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
             " faces, more than the rest of the file (" + std::to_string(lines.remaining()) + " bytes) can hold");

  PolygonSource src;
  PolygonMeshInput& in = src.input;
  in.positions.reserve(nv);
  in.face_offsets.reserve(nf + 1);
  src.face_line.reserve(nf);
  for (uint64_t i = 0; i < nv; ++i) {
    if (!next_content(lines, line))
      fail(name, 0,
           "the file ends after " + std::to_string(i) + " of the " + std::to_string(nv) + " vertices it announces");
    ln = lines.line_number();
    Scanner v(line);
    double p[3];
    for (int k = 0; k < 3; ++k) {
      v.skip_blanks();
      const char* at = v.p;
      if (v.at_end()) fail(name, ln, "a vertex needs three coordinates, found " + std::to_string(k));
      if (!v.number(p[k]) || !v.at_boundary()) {
        v.p = at;
        fail(name, ln, "vertex: " + quote(v.token_here()) + " is not a number");
      }
      if (!std::isfinite(p[k])) {
        v.p = at;
        fail(name, ln, "vertex: coordinate " + quote(v.token_here()) + " is not a finite number (NaN or infinity)");
      }
    }
    in.positions.push_back({p[0], p[1], p[2]});
  }
  for (uint64_t i = 0; i < nf; ++i) {
    if (!next_content(lines, line))
      fail(name, 0,
           "the file ends after " + std::to_string(i) + " of the " + std::to_string(nf) + " faces it announces");
    ln = lines.line_number();
    Scanner f(line);
    const uint64_t n = read_count(f, "face corners", name, ln);
    if (n == 0) fail(name, ln, "empty face: a face with 0 vertices");
    for (uint64_t k = 0; k < n; ++k) {
      f.skip_blanks();
      if (f.at_end())
        fail(name, ln, "the face announces " + std::to_string(n) + " vertices but lists " + std::to_string(k));
      const char* at = f.p;
      int64_t idx = 0;
      if (!f.integer(idx) || !f.at_boundary()) {
        f.p = at;
        fail(name, ln, "face: " + quote(f.token_here()) + " is not a vertex index");
      }
      if (idx < 0 || uint64_t(idx) >= nv)
        fail(name, ln,
             "vertex index " + std::to_string(idx) + " is out of range: OFF indices run from 0 to " +
                 std::to_string(nv - 1) + (nv ? "" : " (there are no vertices)"));
      in.face_vertices.push_back(uint32_t(idx));
    }
    // Anything after the indices (a colour) is not ours to read.
    in.face_offsets.push_back(uint32_t(in.face_vertices.size()));
    src.face_line.push_back(ln);
  }
  return build_from_polygons(std::move(src), name, options);
}

std::string write_off_text(const Mesh& mesh, std::vector<std::string>* warnings) {
  if (warnings) {
    add_exactness_warnings(mesh, "OFF", *warnings);
    if (mesh.has_texcoords() || mesh.has_normals() || mesh.has_materials())
      warnings->push_back("OFF keeps no texture coordinates, normals or materials; save as OBJ or .dlfl to keep them");
  }
  const VertexNumbers vnum(mesh);
  auto written = [&](FaceId f) { return !mesh.is_boundary(f) && !mesh.is_point_sphere(f); };
  size_t nf = 0;
  for (FaceId f : mesh.faces()) nf += written(f);
  OutBuffer out(mesh.num_vertices() * 40 + mesh.num_corners() * 9 + mesh.num_faces() * 4 + 64);
  out.append("OFF\n");
  out.put_uint(mesh.num_vertices());
  out.put_char(' ');
  out.put_uint(nf);
  out.put_char(' ');
  out.put_uint(mesh.num_edges());
  out.put_char('\n');
  for (VertexId v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    char* c = out.room(3 * 32 + 4);
    c = format_double(c, p.x);
    *c++ = ' ';
    c = format_double(c, p.y);
    *c++ = ' ';
    c = format_double(c, p.z);
    *c++ = '\n';
    out.commit(c);
  }
  for (FaceId f : mesh.faces()) {
    if (!written(f)) continue;
    out.put_uint(mesh.degree(f));
    for (CornerId k : mesh.face_corners(f)) {
      char* c = out.room(26);
      *c++ = ' ';
      c = format_uint(c, vnum[mesh.vertex(k)]);
      out.commit(c);
    }
    out.put_char('\n');
  }
  return out.take();
}

}  // namespace topmod
