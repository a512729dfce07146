// Wavefront OBJ: reading (v, vt, vn, f in all four corner forms, relative indices,
// materials, object and group names; s/l/p and the rest tolerated) and writing
// (per-corner vt/vn, usemtl, o/g, shortest round-trip numbers).
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <unordered_map>

#include "io/mesh_io.h"
#include "io/polygon_source.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

namespace {

constexpr uint32_t kNone = Mesh::kNone;

bool is_keyword_byte(char c) { return c > 0x20 && c < 0x7f; }

// Resolves an OBJ index (1-based, or negative = relative to the end) against the
// number of elements defined so far.
uint32_t resolve_index(int64_t i, size_t count, const char* what, const char* plural, const std::string& name,
                       uint64_t line) {
  if (i > 0) {
    if (uint64_t(i) > count)
      fail(name, line,
           std::string(what) + " index " + std::to_string(i) + " is out of range: only " + std::to_string(count) + " " +
               (count == 1 ? what : plural) + (count == 1 ? " is" : " are") + " defined before this line");
    return uint32_t(i - 1);
  }
  if (i == 0) fail(name, line, std::string(what) + " index 0 is not valid: OBJ indices start at 1");
  if (uint64_t(-(i + 1)) >= count)
    fail(name, line,
         std::string("relative ") + what + " index " + std::to_string(i) + " points before the first " + what +
             " (only " + std::to_string(count) + " defined before this line)");
  return uint32_t(int64_t(count) + i);
}

void read_coords(Scanner& s, double* out, int needed, int optional, const char* what, const std::string& name,
                 uint64_t line) {
  for (int i = 0; i < needed + optional; ++i) {
    s.skip_separators();
    if (s.at_end_or_comment()) {
      if (i >= needed) {
        out[i] = 0;
        continue;
      }
      fail(name, line, std::string(what) + " needs " + std::to_string(needed) + " numbers, found " + std::to_string(i));
    }
    const char* at = s.p;
    if (!s.number(out[i]) || !s.at_boundary(',')) {
      s.p = at;
      fail(name, line, std::string(what) + ": " + quote(s.token_here(',')) + " is not a number");
    }
    if (!std::isfinite(out[i])) {
      s.p = at;
      fail(
          name, line,
          std::string(what) + ": coordinate " + quote(s.token_here(',')) + " is not a finite number (NaN or infinity)");
    }
  }
}

}  // namespace

ReadResult read_obj_text(std::string_view text0, const std::string& name, const ReadOptions& options) {
  const std::string_view text = checked_text(text0, name, "OBJ");
  PolygonSource src;
  src.vertex_number_base = 1;
  PolygonMeshInput& in = src.input;
  // A cheap guess that avoids most regrowth on large files.
  // Generous guesses: capacity that is never written costs address space only.
  in.positions.reserve(text.size() / 20);
  in.face_vertices.reserve(text.size() / 5);
  in.face_offsets.reserve(text.size() / 10);
  src.face_line.reserve(text.size() / 10);
  advise_huge_pages(in.positions.data(), in.positions.capacity() * sizeof(Vec3));
  advise_huge_pages(in.face_vertices.data(), in.face_vertices.capacity() * sizeof(uint32_t));
  advise_huge_pages(in.face_offsets.data(), in.face_offsets.capacity() * sizeof(uint32_t));
  advise_huge_pages(src.face_line.data(), src.face_line.capacity() * sizeof(uint64_t));

  std::vector<Vec2> vts;
  std::vector<Vec3> vns;
  std::vector<uint32_t> corner_vt, corner_vn;  // filled once the first corner with vt / vn appears
  bool any_vt = false, any_vn = false;
  bool any_material = false;
  uint32_t material = 0;
  std::unordered_map<std::string, uint32_t> material_index{{"default", 0}};
  in.material_names = {"default"};
  // `o` and `g`: the current (object, group) pair, as an index into src.group_names,
  // looked up when a face first uses it (names no face uses stay out of the table).
  // `s N` / `s off`: the current smoothing group (0: off), recorded once the file has one.
  uint32_t smoothing = 0;
  bool any_smoothing = false;
  Mesh::FaceGroupName current_names;
  uint32_t group = 0;
  bool any_group = false, names_pending = false;
  auto resolve_names = [&]() {
    names_pending = false;
    auto it = std::find(src.group_names.begin(), src.group_names.end(), current_names);
    group = uint32_t(it - src.group_names.begin());
    if (it == src.group_names.end()) src.group_names.push_back(current_names);
    if (group != 0 && !any_group) {
      src.face_groups.assign(in.num_faces(), 0);
      any_group = true;
    }
  };
  auto name_faces = [&](const Mesh::FaceGroupName& names) {
    current_names = names;
    names_pending = true;
  };
  size_t ignored_elements = 0, ignored_unknown = 0, freeform = 0;
  uint64_t first_unknown_line = 0;
  std::string first_unknown;

  // Lines end at "\n" (a "\r" before it is a blank); a file without any "\n" but with
  // "\r" (old Mac text) has its lines end at "\r" (as LineReader).
  const char* p = text.data();
  const char* const end = text.data() + text.size();
  const bool lf = std::memchr(p, '\n', text.size()) != nullptr;
  const char sep = lf ? '\n' : '\r';
  uint64_t ln = 0;
  while (p < end) {
    ++ln;
    // Fast paths for the two statements that make up nearly all of a large file:
    // "v x y z" with short decimals, and "f" with plain positive vertex indices,
    // read in place up to the line's end. Anything unusual falls through to the
    // general code below, which reads the line again and words the errors.
    if (lf && end - p >= 2 && is_blank(p[1])) {
      const char* q = p + 2;
      if (p[0] == 'v') {
        double xyz[3];
        int k = 0;
        for (; k < 3; ++k) {
          while (q < end && (is_blank(*q) || *q == ',')) ++q;
          if (!Scanner::fast_decimal(q, end, xyz[k]) || (q < end && !is_blank(*q) && *q != ',' && *q != '\n')) break;
        }
        if (k == 3) {
          in.positions.push_back({xyz[0], xyz[1], xyz[2]});
          // What follows the third number is not looked at (nor is it below).
          const char* eol = q < end && *q == '\n' ? q : static_cast<const char*>(std::memchr(q, '\n', size_t(end - q)));
          p = eol ? eol + 1 : end;
          continue;
        }
      } else if (p[0] == 'f' && !any_vt && !any_vn) {
        const size_t start = in.face_vertices.size();
        const uint64_t nv = in.positions.size();
        bool plain = true;
        while (true) {
          while (q < end && is_blank(*q)) ++q;
          if (q >= end || *q == '\n') break;
          uint64_t v = 0;
          int digits = 0;
          q = scan_digits(q, end, v, digits);
          if (digits == 0 || digits > 12 || (q < end && !is_blank(*q) && *q != '\n') || v == 0 || v > nv) {
            plain = false;
            break;
          }
          in.face_vertices.push_back(uint32_t(v - 1));
        }
        if (plain && in.face_vertices.size() > start) {
          if (names_pending) resolve_names();
          in.face_offsets.push_back(uint32_t(in.face_vertices.size()));
          src.face_line.push_back(ln);
          if (any_material) in.face_materials.push_back(material);
          if (any_group) src.face_groups.push_back(group);
          if (any_smoothing) src.face_smoothing.push_back(smoothing);
          p = q < end ? q + 1 : end;
          continue;
        }
        in.face_vertices.resize(start);  // read again, in full, below
      }
    }
    const char* eol = static_cast<const char*>(std::memchr(p, sep, size_t(end - p)));
    const char* last = eol ? eol : end;
    if (last > p && last[-1] == '\r') --last;
    const std::string_view line(p, size_t(last - p));
    p = eol ? eol + 1 : end;

    Scanner s(line);
    s.skip_blanks();
    if (s.at_end() || *s.p == '#') continue;
    const char* kw_begin = s.p;
    while (s.p < s.end && is_keyword_byte(*s.p)) ++s.p;
    if (s.p < s.end && !is_blank(*s.p))
      fail(name, ln, "unexpected byte " + quote(std::string_view(s.p, 1)) + ": this is not OBJ text");
    const std::string_view kw(kw_begin, size_t(s.p - kw_begin));

    if (kw == "v") {
      double xyz[3];
      read_coords(s, xyz, 3, 0, "vertex", name, ln);
      in.positions.push_back({xyz[0], xyz[1], xyz[2]});
    } else if (kw == "f") {
      const size_t start = in.face_vertices.size();
      s.skip_blanks();
      while (!s.at_end_or_comment()) {
        const char* at = s.p;
        auto bad = [&]() {
          s.p = at;
          fail(name, ln,
               "bad corner " + quote(s.token_here()) + ": expected v, v/t, v//n or v/t/n with integer indices");
        };
        int64_t vi = 0, ti = 0, ni = 0;
        bool has_t = false, has_n = false;
        if (!s.integer(vi)) bad();
        if (s.p < s.end && *s.p == '/') {
          ++s.p;
          if (s.p < s.end && *s.p != '/' && !s.at_boundary()) {
            if (!s.integer(ti)) bad();
            has_t = true;
          }
          if (s.p < s.end && *s.p == '/') {
            ++s.p;
            if (!s.integer(ni)) bad();
            has_n = true;
          }
        }
        if (!s.at_boundary()) bad();
        in.face_vertices.push_back(resolve_index(vi, in.positions.size(), "vertex", "vertices", name, ln));
        if (has_t || any_vt) {
          if (!any_vt) {
            corner_vt.assign(in.face_vertices.size() - 1, kNone);
            any_vt = true;
          }
          corner_vt.push_back(
              has_t ? resolve_index(ti, vts.size(), "texture coordinate", "texture coordinates", name, ln) : kNone);
        }
        if (has_n || any_vn) {
          if (!any_vn) {
            corner_vn.assign(in.face_vertices.size() - 1, kNone);
            any_vn = true;
          }
          corner_vn.push_back(has_n ? resolve_index(ni, vns.size(), "normal", "normals", name, ln) : kNone);
        }
        s.skip_blanks();
      }
      if (in.face_vertices.size() == start) fail(name, ln, "empty face: 'f' with no vertex indices");
      if (names_pending) resolve_names();
      in.face_offsets.push_back(uint32_t(in.face_vertices.size()));
      src.face_line.push_back(ln);
      if (any_material) in.face_materials.push_back(material);
      if (any_group) src.face_groups.push_back(group);
      if (any_smoothing) src.face_smoothing.push_back(smoothing);
    } else if (kw == "vt") {
      double t[2];
      read_coords(s, t, 1, 1, "texture coordinate", name, ln);
      vts.push_back({t[0], t[1]});
    } else if (kw == "vn") {
      double n[3];
      read_coords(s, n, 3, 0, "normal", name, ln);
      vns.push_back({n[0], n[1], n[2]});
    } else if (kw == "usemtl") {
      std::string_view mat = s.rest_trimmed();
      if (mat.empty()) mat = "default";
      auto [it, added] = material_index.try_emplace(std::string(mat), uint32_t(in.material_names.size()));
      if (added) in.material_names.emplace_back(mat);
      material = it->second;
      if (material != 0 && !any_material) {
        in.face_materials.assign(in.num_faces(), 0);
        any_material = true;
      }
    } else if (kw == "mtllib") {
      if (src.mtllib.empty()) src.mtllib = std::string(s.rest_trimmed());
    } else if (kw == "o") {
      name_faces({std::string(s.rest_trimmed()), ""});  // a new object starts outside any group
    } else if (kw == "g") {
      // A `g` repeating the object's name (as the writer gives Maya) is no group of its own.
      const std::string g(s.rest_trimmed());
      name_faces({current_names.object, g == current_names.object ? std::string() : g});
    } else if (kw == "s") {
      const std::string_view value = s.rest_trimmed();
      uint32_t number = 0;
      if (value != "off") {
        const auto [end_of_number, error] = std::from_chars(value.data(), value.data() + value.size(), number);
        if (error != std::errc() || end_of_number != value.data() + value.size())
          fail(name, ln, "smoothing group: expected a number or 'off', found '" + std::string(value) + "'");
      }
      smoothing = number;
      if (!any_smoothing) {
        src.face_smoothing.assign(in.num_faces(), 0);
        any_smoothing = true;
      }
    } else if (kw == "mg" || kw == "lod" || kw == "usemap" || kw == "maplib" || kw == "shadow_obj" ||
               kw == "trace_obj" || kw == "bevel" || kw == "c_interp" || kw == "d_interp") {
      // Grouping and display statements: nothing in them changes the mesh.
    } else if (kw == "l" || kw == "p") {
      ++ignored_elements;
    } else if (kw == "vp" || kw == "cstype" || kw == "deg" || kw == "bmat" || kw == "step" || kw == "curv" ||
               kw == "curv2" || kw == "surf" || kw == "parm" || kw == "trim" || kw == "hole" || kw == "scrv" ||
               kw == "sp" || kw == "end" || kw == "con" || kw == "ctech" || kw == "stech") {
      ++freeform;
    } else {
      if (!ignored_unknown++) {
        first_unknown = std::string(kw);
        first_unknown_line = ln;
      }
    }
  }

  const size_t nc = in.face_vertices.size();
  if (any_vt) {
    in.texcoords.resize(nc);
    for (size_t c = 0; c < nc; ++c) in.texcoords[c] = corner_vt[c] == kNone ? Vec2{} : vts[corner_vt[c]];
  }
  if (any_vn) {
    in.normals.resize(nc);
    for (size_t c = 0; c < nc; ++c) in.normals[c] = corner_vn[c] == kNone ? Vec3{} : vns[corner_vn[c]];
  }
  if (!any_material) in.material_names.resize(1);
  if (ignored_elements)
    src.warnings.push_back(located(
        name, 0,
        "ignored " + std::to_string(ignored_elements) + " line and point elements (l, p): only faces make the mesh"));
  if (freeform)
    src.warnings.push_back(located(
        name, 0,
        "ignored " + std::to_string(freeform) + " free-form curve and surface statements: only polygons are read"));
  if (ignored_unknown)
    src.warnings.push_back(
        located(name, first_unknown_line,
                "ignored unknown statement " + quote(first_unknown) +
                    (ignored_unknown > 1 ? " (and " + std::to_string(ignored_unknown - 1) + " more)" : "")));
  return build_from_polygons(std::move(src), name, options);
}

namespace {

// The face slots in the order an OBJ lists them when the mesh names objects and groups:
// each object's faces together (readers such as Blender and Maya make one object per
// `o` or `g` run, so an object split into runs would come back as several), its groups
// together within it, objects and groups in the order of their first face, and faces in
// storage order within a group. Empty (storage order) for a mesh without names.
std::vector<uint32_t> faces_by_object(const Mesh& mesh) {
  if (!mesh.has_face_groups()) return {};
  const auto& names = mesh.face_group_names();
  const auto& slots = mesh.face_records();
  constexpr uint32_t kUnseen = Mesh::kNone;
  std::vector<uint32_t> entry_rank(names.size(), kUnseen), object_rank(names.size(), kUnseen);
  std::vector<std::vector<uint32_t>> by_entry(names.size());
  uint32_t entries = 0, objects = 0;
  for (uint32_t f = 0; f < slots.size(); ++f) {
    const uint32_t e = slots[f].first == Mesh::kNone ? 0 : mesh.face_group(FaceId(f));
    if (entry_rank[e] == kUnseen) {
      entry_rank[e] = entries++;
      // The object's rank: that of an earlier entry of the same object, else a new one.
      for (uint32_t other = 0; other < names.size() && object_rank[e] == kUnseen; ++other)
        if (other != e && object_rank[other] != kUnseen && names[other].object == names[e].object)
          object_rank[e] = object_rank[other];
      if (object_rank[e] == kUnseen) object_rank[e] = objects++;
    }
    by_entry[e].push_back(f);
  }
  std::vector<uint32_t> used;
  for (uint32_t e = 0; e < names.size(); ++e)
    if (entry_rank[e] != kUnseen) used.push_back(e);
  std::sort(used.begin(), used.end(), [&](uint32_t a, uint32_t b) {
    return std::pair(object_rank[a], entry_rank[a]) < std::pair(object_rank[b], entry_rank[b]);
  });
  std::vector<uint32_t> order;
  order.reserve(slots.size());
  for (uint32_t e : used) order.insert(order.end(), by_entry[e].begin(), by_entry[e].end());
  return order;
}

// Per-corner values (texture coordinates or normals) shared by equal value, numbered
// in order of first use so the output is deterministic.
template <int N>
struct ValueTable {
  struct Key {
    uint64_t bits[N];
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      uint64_t h = 0x243F6A8885A308D3ull;
      for (int i = 0; i < N; ++i) h = (h ^ k.bits[i]) * 0x100000001B3ull + (h >> 29);
      return size_t(h);
    }
  };
  std::unordered_map<Key, uint32_t, Hash> index;
  std::vector<std::array<double, N>> values;
  uint32_t id(const std::array<double, N>& v) {
    Key k;
    std::array<double, N> norm = v;
    for (int i = 0; i < N; ++i) {
      if (norm[i] == 0) norm[i] = 0;  // -0 prints as 0: one entry for both
      std::memcpy(&k.bits[i], &norm[i], 8);
    }
    auto [it, added] = index.try_emplace(k, uint32_t(values.size()));
    if (added) values.push_back(norm);
    return it->second;
  }
};

}  // namespace

void io_detail::write_obj(ChunkWriter& out, const Mesh& mesh, const WriteOptions& options,
                          std::vector<std::string>* warnings, const std::string& mtllib) {
  const VertexNumbers vnum(mesh);
  const bool tex = options.texcoords && mesh.has_texcoords();
  const bool nrm = options.normals != NormalsMode::none;
  ShadingNormals shading;
  if (nrm) shading = shading_normals(mesh, normals_crease(options));
  const RecordArray<Mesh::FaceRecord>& faces = mesh.face_records();
  const Mesh::CornerRecord* corners = mesh.corner_records().data();

  auto written = [&](FaceId f) { return !mesh.is_boundary(f) && !mesh.is_point_sphere(f); };

  // Numbers of the per-corner values, by corner slot.
  ValueTable<2> vt_table;
  ValueTable<3> vn_table;
  std::vector<uint32_t> corner_vt, corner_vn;
  if (tex || nrm) {
    if (tex) corner_vt.assign(mesh.corner_capacity(), 0);
    if (nrm) corner_vn.assign(mesh.corner_capacity(), 0);
    for (FaceId f : mesh.faces()) {
      if (!written(f)) continue;
      for (CornerId c : mesh.face_corners(f)) {
        if (tex) {
          const Vec2 t = mesh.texcoord(c);
          corner_vt[c.idx] = vt_table.id({t.u, t.v});
        }
        if (nrm) {
          const Vec3& n = shading.corner[c.idx];
          corner_vn[c.idx] = vn_table.id({n.x, n.y, n.z});
        }
      }
    }
  }

  if (!mtllib.empty()) {
    out.append("mtllib ");
    out.append(mtllib);
    out.put_char('\n');
  }
  const std::vector<Vec3>& positions = mesh.positions();
  const std::vector<uint32_t>& vertex_corner = mesh.vertex_corner_records();
  for (uint32_t v = 0; v < vertex_corner.size(); ++v) {
    if (vertex_corner[v] == kNone) continue;
    const Vec3& p = positions[v];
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
  for (const auto& t : vt_table.values) {
    char* c = out.room(2 * 32 + 8);
    *c++ = 'v';
    *c++ = 't';
    *c++ = ' ';
    c = format_double(c, t[0]);
    *c++ = ' ';
    c = format_double(c, t[1]);
    *c++ = '\n';
    out.commit(c);
  }
  for (const auto& n : vn_table.values) {
    char* c = out.room(3 * 32 + 8);
    *c++ = 'v';
    *c++ = 'n';
    *c++ = ' ';
    c = format_double(c, n[0]);
    *c++ = ' ';
    c = format_double(c, n[1]);
    *c++ = ' ';
    c = format_double(c, n[2]);
    *c++ = '\n';
    out.commit(c);
  }
  // The check for what OBJ cannot carry rides on this pass over the faces (it needs
  // every live face, the ones not written too).
  std::optional<ExactnessScan> scan;
  if (warnings) scan.emplace(mesh);
  // A textured OBJ names every face group's material, the default one too.
  // So does one with a material library.
  const bool names_every_material = !options.texture_image.empty() || !mtllib.empty();
  uint32_t material = names_every_material ? kNone : 0;
  // `o` when the object changes, `g` when the group does (Mesh::face_group_names).
  const std::vector<Mesh::FaceGroupName>& group_names = mesh.face_group_names();
  uint32_t group = 0;
  int64_t smoothing = -1;  // the group of the last `s` written (0: off), or none yet
  const std::vector<uint32_t> order = faces_by_object(mesh);
  const size_t face_slots = order.empty() ? faces.size() : order.size();
  for (size_t i = 0; i < face_slots; ++i) {
    const uint32_t fi = order.empty() ? uint32_t(i) : order[i];
    const Mesh::FaceRecord& fr = faces[fi];
    if (fr.first == kNone) continue;
    const FaceId f(fi);
    if (!written(f)) {
      if (scan) scan->face(fi);
      continue;
    }
    if (scan) scan->begin_face(fi);  // (a written face is no point-sphere)
    if (mesh.face_group(f) != group) {
      const Mesh::FaceGroupName &was = group_names[group], &now = group_names[mesh.face_group(f)];
      group = mesh.face_group(f);
      if (now.object != was.object) {
        out.append(now.object.empty() ? "o" : "o ");
        out.append(now.object);
        out.put_char('\n');
      }
      // Maya makes its objects from `g` and ignores `o`: a face of a named object with no
      // group of its own gets the object's name as its `g` (the reader takes a `g` that
      // repeats the object's name as no group, so the names round-trip).
      const std::string& g = now.group.empty() ? now.object : now.group;
      if (now.group != was.group || now.object != was.object) {
        out.append(g.empty() ? "g" : "g ");
        out.append(g);
        out.put_char('\n');
      }
      if (names_every_material)
        material = kNone;  // each object names its material (readers such as Blender split by object)
    }
    if (mesh.material(f) != material) {
      material = mesh.material(f);
      out.append("usemtl ");
      out.append(mesh.material_names()[material]);
      out.put_char('\n');
    }
    // The mesh's own smoothing groups, when it has them; otherwise a hint for readers that
    // drop `vn` (1 where a corner is smoothed with another face). The normals say the same.
    if (mesh.has_smoothing_groups()) {
      if (int64_t(mesh.smoothing_group(f)) != smoothing) {
        smoothing = mesh.smoothing_group(f);
        if (smoothing == 0) {
          out.append("s off\n");
        } else {
          out.append("s ");
          out.commit(format_uint(out.room(24), uint64_t(smoothing)));
          out.put_char('\n');
        }
      }
    } else if (nrm && int64_t(shading.face_smooth[fi]) != smoothing) {
      smoothing = shading.face_smooth[fi];
      out.append(smoothing ? "s 1\n" : "s off\n");
    }
    out.put_char('f');
    uint32_t k = fr.first;
    if (!tex && !nrm) {
      do {
        const uint32_t v = corners[k].vertex, next = corners[k].next;
        if (scan) scan->side(k, v, corners[next].vertex);
        char* c = out.room(16);
        *c++ = ' ';
        out.commit(format_index(c, vnum[v] + 1));
        k = next;
      } while (k != fr.first);
    } else {
      do {
        const uint32_t v = corners[k].vertex;
        if (scan) scan->side(k, v, corners[corners[k].next].vertex);
        char* c = out.room(3 * 12 + 4);
        *c++ = ' ';
        c = format_index(c, vnum[v] + 1);
        *c++ = '/';
        if (tex) c = format_index(c, corner_vt[k] + 1);
        if (nrm) {
          *c++ = '/';
          c = format_index(c, corner_vn[k] + 1);
        }
        out.commit(c);
        k = corners[k].next;
      } while (k != fr.first);
    }
    out.put_char('\n');
  }
  if (scan) add_exactness_warnings(scan->report(), "OBJ", *warnings);
}

std::string write_obj_text(const Mesh& mesh, const WriteOptions& options, std::vector<std::string>* warnings,
                           const std::string& mtllib) {
  // Room for the usual text (shortest numbers of up to 17 digits): reserving only
  // claims address space; a mesh that needs more grows the string.
  std::string text;
  const bool attrs = (options.texcoords && mesh.has_texcoords()) || options.normals != NormalsMode::none;
  text.reserve(mesh.num_vertices() * 64 + mesh.num_corners() * (attrs ? 24 : 9) + mesh.num_faces() * 4 + 4096);
  advise_huge_pages(text.data(), text.capacity());
  ChunkWriter out([&text](std::string_view chunk) { text.append(chunk); });
  write_obj(out, mesh, options, warnings, mtllib);
  out.flush();
  return text;
}

}  // namespace topmod
