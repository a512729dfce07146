#pragma once
// The GL side of the element-number labels (labels.h): the font texture, a shader that
// draws screen-aligned quads given in pixels, and the quads of the current view. The
// renderer owns one and calls it; every call needs the renderer's GL context current.
#include <string>
#include <vector>

#include "dlfl/mesh.h"
#include "render/camera.h"
#include "render/labels.h"

namespace topmod {

class LabelLayer {
 public:
  bool init(std::string* error);
  void release();
  bool initialized() const { return program_ != 0; }

  // Anchors from the mesh (after it changed, while labels are shown).
  void set_mesh(const Mesh& mesh, const LabelOptions& options);
  // Forgets the anchors (labels turned off): the memory goes.
  void clear();
  bool has_anchors() const { return anchors_valid_; }
  size_t anchor_count() const { return anchors_valid_ ? anchors_.size() : 0; }

  // Lays the labels out (again, when the camera, the anchors or the options changed)
  // and draws them over the current framebuffer, depth-tested.
  void draw(const Camera& cam, const LabelOptions& options, int scale, const LabelColors& colors);
  size_t drawn() const { return drawn_; }  // labels in the last draw

 private:
  unsigned program_ = 0, vao_ = 0, vbo_ = 0, font_ = 0;
  int u_viewport_ = -1, u_font_ = -1;
  std::vector<LabelAnchor> anchors_;
  bool anchors_valid_ = false;
  // What the uploaded quads were made for.
  bool quads_valid_ = false;
  glm::dmat4 quads_vp_{0.0};
  int quads_w_ = 0, quads_h_ = 0, quads_scale_ = 0;
  LabelOptions quads_options_;
  LabelColors quads_colors_;
  size_t vertices_ = 0, drawn_ = 0;
};

}  // namespace topmod
