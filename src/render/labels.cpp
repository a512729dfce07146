#include "render/labels.h"

#include <algorithm>
#include <cmath>

#include "dlfl/geometry.h"

namespace topmod {

namespace {

// 5x7 glyphs, rows top first, bit 4 = leftmost column.
constexpr uint8_t kDigits[10][kGlyphHeight] = {
    {0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110},  // 0
    {0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110},  // 1
    {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111},  // 2
    {0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110},  // 3
    {0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010},  // 4
    {0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110},  // 5
    {0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110},  // 6
    {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000},  // 7
    {0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110},  // 8
    {0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100},  // 9
};
constexpr uint8_t kLetterV[kGlyphHeight] = {0b00000, 0b00000, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100};
constexpr uint8_t kLetterE[kGlyphHeight] = {0b00000, 0b00000, 0b01110, 0b10001, 0b11111, 0b10000, 0b01110};
constexpr uint8_t kLetterF[kGlyphHeight] = {0b00110, 0b01001, 0b01000, 0b11100, 0b01000, 0b01000, 0b01000};
constexpr uint8_t kSolid[kGlyphHeight] = {0b11111, 0b11111, 0b11111, 0b11111, 0b11111, 0b11111, 0b11111};

// Atlas cells: digits 0-9, v, e, f, solid; each glyph inside a one-texel empty border.
constexpr int kCells = 14, kCellW = kGlyphWidth + 2, kCellH = kGlyphHeight + 2;
constexpr int kSolidCell = 13;

int cell_of(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c == 'v') return 10;
  if (c == 'e') return 11;
  if (c == 'f') return 12;
  return -1;
}

const uint8_t* cell_rows(int cell) {
  if (cell < 10) return kDigits[cell];
  if (cell == 10) return kLetterV;
  if (cell == 11) return kLetterE;
  if (cell == 12) return kLetterF;
  return kSolid;
}

glm::vec3 to_glm(const Vec3& v) { return {float(v.x), float(v.y), float(v.z)}; }

}  // namespace

const uint8_t* glyph_rows(char c) {
  const int cell = cell_of(c);
  return cell < 0 ? nullptr : cell_rows(cell);
}

std::string label_text(const Label& label, bool prefix) {
  std::string s = std::to_string(label.number);
  if (prefix) s.insert(s.begin(), label.kind == LabelKind::Vertex ? 'v' : label.kind == LabelKind::Edge ? 'e' : 'f');
  return s;
}

std::vector<LabelAnchor> label_anchors(const Mesh& m, const LabelOptions& o) {
  std::vector<LabelAnchor> out;
  // Unit face normals by face slot, shared by the vertex, edge and face anchors.
  std::vector<Vec3> fn(m.face_capacity());
  for (FaceId f : m.faces()) fn[f.idx] = unit(newell_normal(m, f));
  if (o.vertices) {
    uint32_t rank = 0;
    for (VertexId v : m.vertices()) {
      Vec3 n;
      if (!m.is_point_sphere(v))
        for (CornerId c : m.vertex_corners(v)) n += fn[m.face(c).idx];
      out.push_back({to_glm(m.position(v)), to_glm(unit(n)), rank++, LabelKind::Vertex});
    }
  }
  if (o.edges) {
    uint32_t rank = 0;
    for (EdgeId e : m.edges()) {
      const Vec3 mid = (m.position(m.edge_vertex(e, 0)) + m.position(m.edge_vertex(e, 1))) * 0.5;
      const Vec3 n = fn[m.face(m.side(e, 0)).idx] + fn[m.face(m.side(e, 1)).idx];
      out.push_back({to_glm(mid), to_glm(unit(n)), rank++, LabelKind::Edge});
    }
  }
  if (o.faces) {
    uint32_t rank = 0;
    for (FaceId f : m.faces()) {
      const uint32_t r = rank++;
      if (m.is_point_sphere(f)) continue;
      Vec3 c;
      for (CornerId k : m.face_corners(f)) c += m.position(m.vertex(k));
      out.push_back({to_glm(c / double(m.degree(f))), to_glm(fn[f.idx]), r, LabelKind::Face});
    }
  }
  return out;
}

std::vector<Label> layout_labels(const std::vector<LabelAnchor>& anchors, const Camera& cam, const LabelOptions& o) {
  std::vector<Label> out;
  if (o.max_labels == 0) return out;
  const glm::dmat4 vp = cam.view_projection();
  const glm::dvec3 eye = cam.eye(), forward = cam.forward();
  auto nearer = [](const Label& x, const Label& y) {
    if (x.distance != y.distance) return x.distance < y.distance;
    if (x.kind != y.kind) return x.kind < y.kind;
    return x.number < y.number;
  };
  // The nearest max_labels so far, as a max-heap on `nearer`: a farther anchor is
  // dropped before its window position is worked out.
  for (const LabelAnchor& a : anchors) {
    const glm::dvec3 p(a.position);
    const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
    // Behind the eye, outside the clip planes or outside the viewport.
    if (!(clip.w > 0) || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w || std::abs(clip.z) > clip.w) continue;
    const double dist = glm::length(p - eye);
    Label l{a.kind, a.number, {}, dist};
    if (out.size() == o.max_labels && !nearer(l, out.front())) continue;
    if (o.skip_back_facing && a.normal != glm::vec3(0.0f)) {
      // Facing the eye by more than rounding: a face seen edge-on shows no area, so its
      // label (and those of edges and vertices seen edge-on) would float on nothing.
      const glm::dvec3 to_point = cam.orthographic ? forward : (p - eye) / std::max(dist, 1e-300);
      if (glm::dot(glm::dvec3(a.normal), to_point) > -1e-6) continue;
    }
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    // The depth is the anchor's moved toward the eye, so that the surface the label
    // sits on (and what slopes away around it) does not hide it.
    const glm::dvec3 toward = cam.orthographic ? -forward : (eye - p) / std::max(dist, 1e-300);
    const glm::dvec4 lifted = vp * glm::dvec4(p + toward * (0.01 * cam.scene_radius), 1.0);
    const double z = std::clamp(lifted.w > 0 ? lifted.z / lifted.w : ndc.z, -1.0, 1.0);
    l.window = {(ndc.x + 1.0) * 0.5 * cam.width, (1.0 - ndc.y) * 0.5 * cam.height, (z + 1.0) * 0.5};
    if (out.size() == o.max_labels) {
      std::pop_heap(out.begin(), out.end(), nearer);
      out.back() = l;
    } else {
      out.push_back(l);
    }
    std::push_heap(out.begin(), out.end(), nearer);
  }
  std::sort_heap(out.begin(), out.end(), nearer);
  return out;
}

std::vector<Label> layout_labels(const Mesh& mesh, const Camera& cam, const LabelOptions& options) {
  return layout_labels(label_anchors(mesh, options), cam, options);
}

FontAtlas font_atlas() {
  FontAtlas a;
  a.width = kCells * kCellW;
  a.height = kCellH;
  a.texels.assign(size_t(a.width) * a.height, 0);
  for (int cell = 0; cell < kCells; ++cell) {
    const uint8_t* rows = cell_rows(cell);
    for (int r = 0; r < kGlyphHeight; ++r)
      for (int col = 0; col < kGlyphWidth; ++col) {
        if (!(rows[r] & (1 << (kGlyphWidth - 1 - col)))) continue;
        // Glyph row r (top first) is texture row kCellH - 2 - r (bottom first).
        a.texels[size_t(kCellH - 2 - r) * a.width + size_t(cell * kCellW + 1 + col)] = 255;
      }
  }
  return a;
}

glm::ivec2 label_size(const std::string& text, int scale) {
  const int n = int(text.size());
  return {n == 0 ? 0 : (n * (kGlyphWidth + 1) - 1) * scale, kGlyphHeight * scale};
}

void label_quads(const std::vector<Label>& labels, int scale, bool prefix, const LabelColors& colors,
                 std::vector<float>& out) {
  out.clear();
  scale = std::max(scale, 1);
  const float aw = float(kCells * kCellW), ah = float(kCellH);
  // A quad from pixel (x0, y0) to (x1, y1) showing atlas texels [u0, u1] x [v0, v1].
  auto quad = [&](float x0, float y0, float x1, float y1, float z, float u0, float v0, float u1, float v1,
                  const glm::vec4& c) {
    const float corners[6][4] = {{x0, y0, u0, v1}, {x1, y0, u1, v1}, {x1, y1, u1, v0},
                                 {x0, y0, u0, v1}, {x1, y1, u1, v0}, {x0, y1, u0, v0}};
    for (const auto& k : corners) out.insert(out.end(), {k[0], k[1], z, k[2] / aw, k[3] / ah, c.r, c.g, c.b, c.a});
  };
  // The middle of the solid cell: every sample there is ink.
  const float su = kSolidCell * kCellW + 1 + kGlyphWidth * 0.5f, sv = kCellH * 0.5f;
  for (const Label& l : labels) {
    const std::string text = label_text(l, prefix);
    const glm::ivec2 size = label_size(text, scale);
    const float x = std::floor(float(l.window.x) - size.x * 0.5f), y = std::floor(float(l.window.y) - size.y * 0.5f);
    const float z = float(l.window.z);
    const float m = float(scale);
    quad(x - m, y - m, x + size.x + m, y + size.y + m, z, su, sv, su, sv, colors.background);
    const glm::vec3 c = l.kind == LabelKind::Vertex ? colors.vertex
                        : l.kind == LabelKind::Edge ? colors.edge
                                                    : colors.face;
    float gx = x;
    for (char ch : text) {
      const int cell = cell_of(ch);
      // The glyph's texels: x from cell*kCellW + 1, rows 1..kGlyphHeight (bottom first).
      const float u0 = float(cell * kCellW + 1), u1 = u0 + kGlyphWidth;
      quad(gx, y, gx + kGlyphWidth * m, y + kGlyphHeight * m, z, u0, 1.0f, u1, 1.0f + kGlyphHeight, {c, 1.0f});
      gx += (kGlyphWidth + 1) * m;
    }
  }
}

}  // namespace topmod
