#pragma once
// Element numbers drawn on screen (Display > Show IDs): each vertex, edge and face gets
// its number as a small text label at the vertex, the edge's midpoint or the face's
// centroid. The numbers are ranks among the live elements of a kind in storage order
// (rank_of in dlfl/mesh.h), the numbers the operators take (`face=3`) and the writers
// give, not slot indices.
//
// OpenGL's core profile draws no text, so the labels use a 5x7 bitmap font of our own
// (the digits and 'v', 'e', 'f'), drawn by the renderer as screen-aligned quads, each
// font pixel `scale` screen pixels wide. Everything here is plain geometry, testable
// without a GL context: which elements get a label, where, and the quads.
//
// Which labels show: those whose anchor is inside the view volume (in front of the
// camera, between the clip planes, inside the viewport), not on the back side of the
// mesh (a face whose Newell normal faces away from the eye or is seen edge-on; a vertex
// or edge whose summed adjacent unit face normals do), nearest to the eye first, at most
// `max_labels`.
// Labels behind other faces are hidden by the depth test when drawn.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "dlfl/mesh.h"
#include "render/camera.h"

namespace topmod {

enum class LabelKind : uint8_t { Vertex, Edge, Face };

struct LabelOptions {
  bool vertices = true, edges = true, faces = true;
  size_t max_labels = 2000;
  bool skip_back_facing = true;  // leave out labels on the far side of the mesh
  bool prefix = false;           // "v12", "e7", "f3" instead of "12", "7", "3"
  bool operator==(const LabelOptions&) const = default;
};

// Where a label may go, independent of the camera (rebuilt when the mesh changes).
struct LabelAnchor {
  glm::vec3 position;  // vertex, edge midpoint or face centroid
  glm::vec3 normal;    // for the back-side test; zero: never counts as back-facing
  uint32_t number;     // rank among the live elements of its kind
  LabelKind kind;
};

struct Label {
  LabelKind kind;
  uint32_t number;
  // Camera::project of the anchor: pixel x, y (top-left origin); the window depth of
  // the anchor moved toward the eye by a hundredth of the scene radius.
  glm::dvec3 window;
  double distance;  // from the eye
};

// The anchors of every live element of the kinds asked for, vertices first, then edges,
// then faces, each in storage order. Point-sphere faces get no label (their vertex has).
std::vector<LabelAnchor> label_anchors(const Mesh& mesh, const LabelOptions& options);
// The labels the camera shows, nearest first (ties by kind, then number).
std::vector<Label> layout_labels(const std::vector<LabelAnchor>& anchors, const Camera& cam,
                                 const LabelOptions& options);
std::vector<Label> layout_labels(const Mesh& mesh, const Camera& cam, const LabelOptions& options);

// ---- the font ---------------------------------------------------------------------
constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
// The rows of a glyph, top first, bit 4 the leftmost column; nullptr for a character the
// font does not have.
const uint8_t* glyph_rows(char c);
// The characters of a label.
std::string label_text(const Label& label, bool prefix);

// The font as one single-channel texture: a cell per glyph plus a solid cell (for the
// labels' backgrounds), each cell the glyph with a pixel of empty border all round.
struct FontAtlas {
  int width = 0, height = 0;
  std::vector<uint8_t> texels;  // 255 ink, 0 empty; rows bottom first (as GL reads them)
};
FontAtlas font_atlas();

// Screen-aligned quads for the labels, two triangles each, 9 floats a vertex: pixel x,
// pixel y (top-left origin), window depth, texture u, v (into font_atlas()), RGBA.
// Every label is a dark background box (a font pixel of margin) then its glyphs,
// centred on the anchor and snapped to whole pixels.
struct LabelColors {
  glm::vec3 vertex{0.55f, 0.75f, 1.00f};
  glm::vec3 edge{0.55f, 1.00f, 0.55f};
  glm::vec3 face{1.00f, 0.85f, 0.25f};
  glm::vec4 background{0.0f, 0.0f, 0.0f, 0.6f};
  bool operator==(const LabelColors&) const = default;
};
void label_quads(const std::vector<Label>& labels, int scale, bool prefix, const LabelColors& colors,
                 std::vector<float>& out);
// Width and height in pixels of a label's text box (glyphs and their one-pixel gaps,
// without the background margin).
glm::ivec2 label_size(const std::string& text, int scale);

}  // namespace topmod
