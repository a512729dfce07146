// The native .dlfl format (docs/operators.md 0.7), in the original's layout:
//
//   DLFL
//   mtllib NAME.mtl                 (optional)
//   #
//   v x y z                         one line per vertex
//   #
//   fv VERTEX [nx ny nz] [u v]      one line per corner, face by face
//   #
//   e CORNER CORNER                 one line per edge: the corners that start its two sides
//   #
//   usemtl NAME                     (before the faces that use it)
//   f CORNER CORNER ...             one line per face
//   #
//
// The original stops reading at the last '#'; what we add goes after it, one
// statement a line, so that our files still open there:
//
//   attributes [normals] [texcoords] | none
//        which per-corner arrays the mesh has. Written only when the rule a reader
//        uses without it would guess wrong: normals (texture coordinates) are kept
//        when some corner has a non-zero one.
//   material NAME
//        the mesh's material table in order (index 0 first), written only when the
//        order of first use in the usemtl lines would not give the same table.
//   boundary F F ...
//        the faces (numbered from 0 in file order) that close holes of an open mesh.
//   look M R G B [IMAGE]
//        material M (its index in the table) has the diffuse colour R G B and, when
//        given, the image IMAGE (the rest of the line); written for each material whose
//        look is not the default one (Mesh::MaterialLook).
//   facegroup K o NAME | facegroup K g NAME
//        entry K (from 1) of the table of object and group names: its object name, its
//        group name (the rest of the line; a missing one is empty).
//   facegroups G G ...
//        per face in file order, its entry in that table; written when a face has one.
//   smoothing S S ...
//        per face in file order, its smoothing group (OBJ `s`, 0: off); written when the
//        mesh has smoothing groups.
//
// A reader that does not know a statement after the last '#' skips it with a warning,
// so older TopMod versions still read newer files (without what they do not know).
//
// Everything is kept exactly: point-spheres, 2-gons, self-loops, multi-edges, faces
// using both sides of an edge, per-corner normals and texture coordinates,
// materials, boundary marks.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "dlfl/builder.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

namespace {

constexpr uint32_t kNone = Mesh::kNone;

const char* section_name(int s) {
  static const char* names[] = {"header", "vertex", "corner ('fv')", "edge", "face", "extension"};
  return names[s];
}

uint32_t read_index(Scanner& s, size_t bound, const char* what, const char* plural, const std::string& name,
                    uint64_t line) {
  s.skip_blanks();
  const char* at = s.p;
  int64_t v = 0;
  if (s.at_end() || !s.integer(v) || !s.at_boundary()) {
    s.p = at;
    fail(name, line,
         std::string("expected a ") + what + " number, found " +
             (s.at_end() ? "the end of the line" : quote(s.token_here())));
  }
  if (v < 0 || uint64_t(v) >= bound)
    fail(name, line,
         std::string(what) + " " + std::to_string(v) + " is out of range: there " + (bound == 1 ? "is " : "are ") +
             std::to_string(bound) + " " + (bound == 1 ? what : plural) + " (numbered from 0)");
  return uint32_t(v);
}

void read_numbers(Scanner& s, double* out, int n, const char* what, const std::string& name, uint64_t line) {
  for (int i = 0; i < n; ++i) {
    s.skip_blanks();
    const char* at = s.p;
    if (s.at_end() || *s.p == ']')
      fail(name, line, std::string(what) + " needs " + std::to_string(n) + " numbers, found " + std::to_string(i));
    if (!s.number(out[i]) || !s.at_boundary(']', '[')) {
      s.p = at;
      fail(name, line, std::string(what) + ": " + quote(s.token_here(']')) + " is not a number");
    }
    if (!std::isfinite(out[i])) {
      s.p = at;
      fail(name, line,
           std::string(what) + ": " + quote(s.token_here(']')) + " is not a finite number (NaN or infinity)");
    }
  }
}

// "[a b c]" (n numbers) at the cursor, if there is one.
bool read_bracket(Scanner& s, double* out, int n, const char* what, const std::string& name, uint64_t line) {
  s.skip_blanks();
  if (s.at_end() || *s.p != '[') return false;
  ++s.p;
  read_numbers(s, out, n, what, name, line);
  s.skip_blanks();
  if (s.at_end() || *s.p != ']')
    fail(name, line, std::string(what) + ": expected ']' after " + std::to_string(n) + " numbers");
  ++s.p;
  return true;
}

}  // namespace

ReadResult read_dlfl_text(std::string_view text0, const std::string& name) {
  const std::string_view text = checked_text(text0, name, ".dlfl");
  LineReader lines(text);
  std::string_view line;
  if (!lines.next(line) || line.substr(0, 4) != "DLFL")
    fail(name, 1, "not a .dlfl file: the first line must be 'DLFL'");

  ReadResult r;
  enum Section { kHeader, kVertices, kCorners, kEdges, kFaces, kExtension };
  int section = kHeader;
  std::vector<Vec3> positions;
  std::vector<uint64_t> vertex_line;
  std::vector<uint32_t> fv_vertex;
  std::vector<Vec3> fv_normal;
  std::vector<Vec2> fv_texcoord;
  std::vector<uint64_t> fv_line;
  bool nonzero_normal = false, nonzero_texcoord = false;
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  std::vector<uint64_t> edge_line;
  std::vector<uint32_t> face_offsets{0}, face_corners, face_material;
  std::vector<uint64_t> face_line;
  std::vector<std::string> material_names{"default"};
  std::unordered_map<std::string, uint32_t> material_index{{"default", 0}};
  std::vector<std::string> table;  // 'material' lines: the exact material table
  uint32_t material = 0;
  int attributes = -1;  // bit 0 normals, bit 1 texcoords; -1: no 'attributes' line
  std::vector<uint32_t> boundary;
  std::vector<std::pair<uint32_t, Mesh::MaterialLook>> looks;
  std::vector<Mesh::FaceGroupName> group_names{Mesh::FaceGroupName{}};
  std::vector<uint32_t> face_groups, face_smoothing;
  uint64_t face_groups_line = 0, face_smoothing_line = 0;
  size_t unknown_extension = 0;

  auto material_of = [&](std::string_view n) {
    auto [it, added] = material_index.try_emplace(std::string(n), uint32_t(material_names.size()));
    if (added) material_names.emplace_back(n);
    return it->second;
  };

  while (lines.next(line)) {
    const uint64_t ln = lines.line_number();
    if (!line.empty() && line[0] == '#') {
      if (section < kExtension) ++section;
      continue;
    }
    Scanner s(line);
    s.skip_blanks();
    if (s.at_end()) continue;
    const std::string_view kw = s.word();
    auto unexpected = [&](const char* expected) {
      fail(name, ln,
           "unexpected " + quote(kw) + " in the " + section_name(section) + " section (expected " + expected +
               " or '#')");
    };
    switch (section) {
      case kHeader:
        if (kw != "mtllib") unexpected("'mtllib'");
        r.mtllib = std::string(s.rest_trimmed());
        break;
      case kVertices: {
        if (kw != "v") unexpected("'v x y z'");
        double p[3];
        read_numbers(s, p, 3, "vertex", name, ln);
        positions.push_back({p[0], p[1], p[2]});
        vertex_line.push_back(ln);
        break;
      }
      case kCorners: {
        if (kw != "fv") unexpected("'fv VERTEX [nx ny nz] [u v]'");
        fv_vertex.push_back(read_index(s, positions.size(), "vertex", "vertices", name, ln));
        double n[3] = {0, 0, 0}, t[2] = {0, 0};
        if (read_bracket(s, n, 3, "corner normal", name, ln))
          read_bracket(s, t, 2, "corner texture coordinate", name, ln);
        s.skip_blanks();
        if (!s.at_end()) fail(name, ln, "unexpected " + quote(s.token_here()) + " after the corner's data");
        fv_normal.push_back({n[0], n[1], n[2]});
        fv_texcoord.push_back({t[0], t[1]});
        nonzero_normal |= n[0] != 0 || n[1] != 0 || n[2] != 0;
        nonzero_texcoord |= t[0] != 0 || t[1] != 0;
        fv_line.push_back(ln);
        break;
      }
      case kEdges: {
        if (kw != "e") unexpected("'e CORNER CORNER'");
        const uint32_t a = read_index(s, fv_vertex.size(), "corner", "corners", name, ln);
        const uint32_t b = read_index(s, fv_vertex.size(), "corner", "corners", name, ln);
        edges.push_back({a, b});
        edge_line.push_back(ln);
        break;
      }
      case kFaces:
        if (kw == "usemtl") {
          std::string_view m = s.rest_trimmed();
          material = material_of(m.empty() ? std::string_view("default") : m);
        } else if (kw == "f") {
          const size_t start = face_corners.size();
          s.skip_blanks();
          while (!s.at_end()) {
            face_corners.push_back(read_index(s, fv_vertex.size(), "corner", "corners", name, ln));
            s.skip_blanks();
          }
          if (face_corners.size() == start) fail(name, ln, "empty face: 'f' with no corners");
          face_offsets.push_back(uint32_t(face_corners.size()));
          face_material.push_back(material);
          face_line.push_back(ln);
        } else {
          unexpected("'usemtl NAME' or 'f CORNER ...'");
        }
        break;
      default:  // kExtension: what the original never reads
        if (kw == "attributes") {
          attributes = 0;
          while (true) {
            s.skip_blanks();
            if (s.at_end()) break;
            const std::string_view a = s.word();
            if (a == "normals")
              attributes |= 1;
            else if (a == "texcoords")
              attributes |= 2;
            else if (a != "none")
              fail(name, ln, "unknown attribute " + quote(a) + " (known: normals, texcoords, none)");
          }
        } else if (kw == "material") {
          table.emplace_back(s.rest_trimmed());
        } else if (kw == "boundary") {
          s.skip_blanks();
          while (!s.at_end()) {
            int64_t f = 0;
            const char* at = s.p;
            if (!s.integer(f) || !s.at_boundary()) {
              s.p = at;
              fail(name, ln, "boundary: " + quote(s.token_here()) + " is not a face number");
            }
            if (f < 0 || uint64_t(f) >= face_line.size())
              fail(name, ln,
                   "boundary face " + std::to_string(f) + " is out of range: there are " +
                       std::to_string(face_line.size()) + " faces (numbered from 0)");
            boundary.push_back(uint32_t(f));
            s.skip_blanks();
          }
        } else if (kw == "look") {
          const uint32_t m = read_index(s, kNone, "material", "materials", name, ln);
          double rgb[3];
          read_numbers(s, rgb, 3, "look", name, ln);
          Mesh::MaterialLook look;
          look.kd = {rgb[0], rgb[1], rgb[2]};
          look.map_kd = std::string(s.rest_trimmed());
          looks.emplace_back(m, std::move(look));
        } else if (kw == "facegroup") {
          const uint32_t k = read_index(s, group_names.size() + 1, "face group", "face groups", name, ln);
          if (k == 0) fail(name, ln, "face group 0 is the unnamed one: the named ones count from 1");
          s.skip_blanks();
          const std::string_view which = s.word();
          if (which != "o" && which != "g")
            fail(name, ln, "facegroup: expected 'o NAME' or 'g NAME', found " + quote(which));
          if (k == group_names.size()) group_names.emplace_back();
          (which == "o" ? group_names[k].object : group_names[k].group) = std::string(s.rest_trimmed());
        } else if (kw == "smoothing") {
          face_smoothing_line = ln;
          s.skip_blanks();
          while (!s.at_end()) {
            face_smoothing.push_back(read_index(s, kNone, "smoothing group", "smoothing groups", name, ln));
            s.skip_blanks();
          }
        } else if (kw == "facegroups") {
          face_groups_line = ln;
          s.skip_blanks();
          while (!s.at_end()) {
            face_groups.push_back(read_index(s, kNone, "face group", "face groups", name, ln));
            s.skip_blanks();
          }
        } else {
          ++unknown_extension;
        }
        break;
    }
  }
  if (section < kFaces)
    fail(name, 0,
         std::string("the file ends in the ") + section_name(section) +
             " section: a .dlfl file holds vertices, corners, edges and faces, separated by '#' lines");
  if (face_line.empty()) fail(name, 0, "the file holds no faces: there is no mesh to read");
  if (unknown_extension)
    r.warnings.push_back(
        located(name, 0, "ignored " + std::to_string(unknown_extension) + " unknown statements after the last '#'"));

  // Corners are renumbered in face order, so each face owns consecutive corners.
  const size_t nc = fv_vertex.size(), nf = face_line.size();
  std::vector<uint32_t> corner_face(nc, kNone), new_of(nc);
  for (uint32_t f = 0; f < nf; ++f)
    for (uint32_t k = face_offsets[f]; k < face_offsets[f + 1]; ++k) {
      const uint32_t c = face_corners[k];
      if (corner_face[c] != kNone)
        fail(name, face_line[f],
             "corner " + std::to_string(c) + " is already in the face at line " +
                 std::to_string(face_line[corner_face[c]]) + ": every corner belongs to exactly one face");
      corner_face[c] = f;
      new_of[c] = k;
    }
  for (uint32_t c = 0; c < nc; ++c)
    if (corner_face[c] == kNone) fail(name, fv_line[c], "corner " + std::to_string(c) + " is in no face ('f' line)");
  auto next_of = [&](uint32_t c) {  // old numbering
    const uint32_t f = corner_face[c], k = new_of[c] + 1;
    return face_corners[k == face_offsets[f + 1] ? face_offsets[f] : k];
  };

  CornerMeshInput in;
  in.corner_mate.assign(nc, kNone);
  std::vector<uint64_t> mate_line(nc, 0);
  for (size_t i = 0; i < edges.size(); ++i) {
    const auto [a, b] = edges[i];
    const uint64_t ln = edge_line[i];
    if (a == b)
      fail(name, ln, "edge " + std::to_string(a) + " " + std::to_string(b) + ": an edge needs two different corners");
    for (uint32_t c : {a, b})
      if (in.corner_mate[new_of[c]] != kNone)
        fail(name, ln,
             "corner " + std::to_string(c) + " already starts a side of the edge at line " +
                 std::to_string(mate_line[new_of[c]]) + ": every corner starts exactly one side");
    // Side a runs vertex(a) -> vertex(next a); its mate must run back.
    if (fv_vertex[a] != fv_vertex[next_of(b)] || fv_vertex[b] != fv_vertex[next_of(a)])
      fail(name, ln,
           "edge " + std::to_string(a) + " " + std::to_string(b) + ": its sides do not run opposite ways (corner " +
               std::to_string(a) + " runs " + std::to_string(fv_vertex[a]) + "->" +
               std::to_string(fv_vertex[next_of(a)]) + ", corner " + std::to_string(b) + " runs " +
               std::to_string(fv_vertex[b]) + "->" + std::to_string(fv_vertex[next_of(b)]) + ")");
    in.corner_mate[new_of[a]] = new_of[b];
    in.corner_mate[new_of[b]] = new_of[a];
    mate_line[new_of[a]] = mate_line[new_of[b]] = ln;
  }
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t size = face_offsets[f + 1] - face_offsets[f];
    for (uint32_t k = face_offsets[f]; k < face_offsets[f + 1]; ++k)
      if (in.corner_mate[k] == kNone && size != 1)
        fail(name, face_line[f],
             "corner " + std::to_string(face_corners[k]) +
                 " starts no edge ('e' line); only the single corner of a point-sphere may lack one");
  }
  {
    std::vector<uint8_t> used(positions.size(), 0);
    for (uint32_t v : fv_vertex) used[v] = 1;
    for (size_t v = 0; v < positions.size(); ++v)
      if (!used[v]) fail(name, vertex_line[v], "vertex " + std::to_string(v) + " is used by no corner");
  }

  in.positions = std::move(positions);
  in.face_offsets = std::move(face_offsets);
  in.corner_vertex.resize(nc);
  for (uint32_t k = 0; k < nc; ++k) in.corner_vertex[k] = fv_vertex[face_corners[k]];
  const bool keep_normals = attributes >= 0 ? (attributes & 1) != 0 : nonzero_normal;
  const bool keep_texcoords = attributes >= 0 ? (attributes & 2) != 0 : nonzero_texcoord;
  if (keep_normals) {
    in.normals.resize(nc);
    for (uint32_t k = 0; k < nc; ++k) in.normals[k] = fv_normal[face_corners[k]];
  }
  if (keep_texcoords) {
    in.texcoords.resize(nc);
    for (uint32_t k = 0; k < nc; ++k) in.texcoords[k] = fv_texcoord[face_corners[k]];
  }
  if (!table.empty()) {
    // Map the faces' materials into the explicit table.
    std::unordered_map<std::string, uint32_t> index;
    for (uint32_t i = 0; i < table.size(); ++i) index.try_emplace(table[i], i);
    std::vector<uint32_t> remap(material_names.size());
    for (uint32_t i = 0; i < material_names.size(); ++i) {
      auto [it, added] = index.try_emplace(material_names[i], uint32_t(table.size()));
      if (added) table.push_back(material_names[i]);
      remap[i] = it->second;
    }
    for (uint32_t& m : face_material) m = remap[m];
    material_names = std::move(table);
  }
  in.face_materials = std::move(face_material);
  in.material_names = std::move(material_names);
  if (!boundary.empty()) {
    in.face_boundary.assign(nf, 0);
    for (uint32_t f : boundary) in.face_boundary[f] = 1;
  }
  const std::vector<uint8_t> in_boundary = in.face_boundary;
  try {
    r.mesh = build_corner_mesh(std::move(in));
  } catch (const BuildError& e) {
    fail(name, e.face >= 0 && size_t(e.face) < nf ? face_line[size_t(e.face)] : 0, e.what());
  }
  r.boundary_faces = size_t(std::count(in_boundary.begin(), in_boundary.end(), 1));
  // Looks and names go on the built mesh, whose faces are in file order.
  for (auto& [m, look] : looks) {
    if (m >= r.mesh.material_names().size())
      fail(name, 0,
           "look for material " + std::to_string(m) + ", but the table has " +
               std::to_string(r.mesh.material_names().size()) + " materials (numbered from 0)");
    r.mesh.set_material_look(m, look);
  }
  if (!face_groups.empty()) {
    if (face_groups.size() != nf)
      fail(name, face_groups_line,
           "facegroups lists " + std::to_string(face_groups.size()) + " faces, but the file has " + std::to_string(nf));
    for (size_t k = 1; k < group_names.size(); ++k) r.mesh.add_face_group(group_names[k]);
    for (uint32_t f = 0; f < nf; ++f) {
      if (face_groups[f] >= group_names.size())
        fail(name, face_groups_line,
             "face group " + std::to_string(face_groups[f]) + " is out of range: there are " +
                 std::to_string(group_names.size()) + " (numbered from 0)");
      r.mesh.set_face_group(FaceId(f), face_groups[f]);
    }
  }
  if (face_smoothing_line) {
    if (face_smoothing.size() != nf)
      fail(name, face_smoothing_line,
           "smoothing lists " + std::to_string(face_smoothing.size()) + " faces, but the file has " +
               std::to_string(nf));
    for (uint32_t f = 0; f < nf; ++f) r.mesh.set_smoothing_group(FaceId(f), face_smoothing[f]);
  }
  return r;
}

std::string write_dlfl_text(const Mesh& mesh, const std::string& mtllib) {
  const VertexNumbers vnum(mesh);
  // Corners are numbered face by face, from each face's first corner.
  std::vector<uint32_t> cnum(mesh.corner_capacity(), kNone);
  uint32_t next = 0;
  bool nonzero_normal = false, nonzero_texcoord = false;
  for (FaceId f : mesh.faces())
    for (CornerId c : mesh.face_corners(f)) {
      cnum[c.idx] = next++;
      const Vec3 n = mesh.normal(c);
      const Vec2 t = mesh.texcoord(c);
      nonzero_normal |= n.x != 0 || n.y != 0 || n.z != 0;
      nonzero_texcoord |= t.u != 0 || t.v != 0;
    }

  OutBuffer out(mesh.num_vertices() * 40 + mesh.num_corners() * 90 + mesh.num_faces() * 8 + 256);
  out.append("DLFL\n");
  if (!mtllib.empty()) {
    out.append("mtllib ");
    out.append(mtllib);
    out.put_char('\n');
  }
  out.append("#\n");
  for (VertexId v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    char* c = out.room(3 * 32 + 8);
    *c++ = 'v';
    *c++ = ' ';
    c = format_double(c, p.x);
    *c++ = ' ';
    c = format_double(c, p.y);
    *c++ = ' ';
    c = format_double(c, p.z);
    *c++ = '\n';
    out.commit(c);
  }
  out.append("#\n");
  for (FaceId f : mesh.faces())
    for (CornerId k : mesh.face_corners(f)) {
      const Vec3 n = mesh.normal(k);
      const Vec2 t = mesh.texcoord(k);
      char* c = out.room(5 * 32 + 40);
      *c++ = 'f';
      *c++ = 'v';
      *c++ = ' ';
      c = format_uint(c, vnum[mesh.vertex(k)]);
      *c++ = ' ';
      *c++ = '[';
      c = format_double(c, n.x);
      *c++ = ' ';
      c = format_double(c, n.y);
      *c++ = ' ';
      c = format_double(c, n.z);
      *c++ = ']';
      *c++ = ' ';
      *c++ = '[';
      c = format_double(c, t.u);
      *c++ = ' ';
      c = format_double(c, t.v);
      *c++ = ']';
      *c++ = '\n';
      out.commit(c);
    }
  out.append("#\n");
  // Each edge once, from the lower-numbered of its two corners, in corner order.
  for (FaceId f : mesh.faces())
    for (CornerId k : mesh.face_corners(f)) {
      const CornerId m = mesh.mate(k);
      if (!m.valid() || cnum[m.idx] < cnum[k.idx]) continue;
      char* c = out.room(2 * 24 + 4);
      *c++ = 'e';
      *c++ = ' ';
      c = format_uint(c, cnum[k.idx]);
      *c++ = ' ';
      c = format_uint(c, cnum[m.idx]);
      *c++ = '\n';
      out.commit(c);
    }
  out.append("#\n");
  uint32_t material = kNone;
  std::vector<std::string> used_order{"default"};  // the table a reader would gather from the usemtl lines
  for (FaceId f : mesh.faces()) {
    if (mesh.material(f) != material) {
      material = mesh.material(f);
      const std::string& n = mesh.material_names()[material];
      if (std::find(used_order.begin(), used_order.end(), n) == used_order.end()) used_order.push_back(n);
      out.append("usemtl ");
      out.append(n);
      out.put_char('\n');
    }
    out.put_char('f');
    for (CornerId k : mesh.face_corners(f)) {
      char* c = out.room(26);
      *c++ = ' ';
      c = format_uint(c, cnum[k.idx]);
      out.commit(c);
    }
    out.put_char('\n');
  }
  out.append("#\n");

  // Our additions, where the original does not read.
  if (mesh.has_normals() != nonzero_normal || mesh.has_texcoords() != nonzero_texcoord) {
    out.append("attributes");
    if (mesh.has_normals()) out.append(" normals");
    if (mesh.has_texcoords()) out.append(" texcoords");
    if (!mesh.has_normals() && !mesh.has_texcoords()) out.append(" none");
    out.put_char('\n');
  }
  if (used_order != mesh.material_names())
    for (const std::string& n : mesh.material_names()) {
      out.append("material ");
      out.append(n);
      out.put_char('\n');
    }
  bool any_boundary = false;
  uint32_t rank = 0;
  for (FaceId f : mesh.faces()) {
    if (mesh.is_boundary(f)) {
      out.append(any_boundary ? " " : "boundary ");
      out.put_uint(rank);
      any_boundary = true;
    }
    ++rank;
  }
  if (any_boundary) out.put_char('\n');
  for (uint32_t m = 0; m < mesh.material_looks().size(); ++m) {
    const Mesh::MaterialLook& look = mesh.material_looks()[m];
    if (look == Mesh::MaterialLook{}) continue;
    out.append("look ");
    out.put_uint(m);
    for (double x : {look.kd.x, look.kd.y, look.kd.z}) {
      char* c = out.room(40);
      *c++ = ' ';
      out.commit(format_double(c, x));
    }
    if (!look.map_kd.empty()) {
      out.put_char(' ');
      out.append(look.map_kd);
    }
    out.put_char('\n');
  }
  if (mesh.has_face_groups()) {
    const std::vector<Mesh::FaceGroupName>& names = mesh.face_group_names();
    for (uint32_t k = 1; k < names.size(); ++k)
      for (const auto& [which, text] : {std::pair{"o", &names[k].object}, std::pair{"g", &names[k].group}}) {
        out.append("facegroup ");
        out.put_uint(k);
        out.put_char(' ');
        out.append(which);
        if (!text->empty()) {
          out.put_char(' ');
          out.append(*text);
        }
        out.put_char('\n');
      }
    out.append("facegroups");
    for (FaceId f : mesh.faces()) {
      out.put_char(' ');
      out.put_uint(mesh.face_group(f));
    }
    out.put_char('\n');
  }
  if (mesh.has_smoothing_groups()) {
    out.append("smoothing");
    for (FaceId f : mesh.faces()) {
      out.put_char(' ');
      out.put_uint(mesh.smoothing_group(f));
    }
    out.put_char('\n');
  }
  return out.take();
}

}  // namespace topmod
