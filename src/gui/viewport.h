#pragma once
// The OpenGL viewport: an Fl_Gl_Window with a 3.3+ core context, drawing through the
// shared renderer; camera gestures, hover picking, clicks and rectangle selection.
#include "render/gl.h"  // GL prototypes before FLTK's gl.h

#include <FL/Fl_Gl_Window.H>

#include <functional>

#include "dlfl/mesh.h"
#include "doc/selection.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/picking.h"
#include "render/renderer.h"

namespace topmod {

enum class CameraPreset { Maya, Blender };  // Alt + left/middle/right, or middle / shift / ctrl

class Viewport : public Fl_Gl_Window {
 public:
  Viewport(int x, int y, int w, int h);

  // The mesh shown (the document's or a preview); `changed` when its contents differ
  // from the last one shown, so buffers and the pick hierarchy are brought up to date.
  void show_mesh(const Mesh* mesh, bool changed);
  void set_highlight(const Highlight& h);
  void set_style(const RenderStyle& s);
  const RenderStyle& style() const { return renderer_.style(); }
  void set_camera_preset(CameraPreset p) { preset_ = p; }

  Camera& camera() { return camera_; }
  void frame(const Bounds& b);
  void frame_all();
  void set_view(ViewPreset v);

  // Picks at window coordinates; the mesh shown must be current.
  PickHit pick(int x, int y);
  const PickBvh& bvh();

  // What the viewport reports to the application.
  std::function<void(const PickHit&, bool shift)> on_click;
  std::function<void(double x0, double y0, double x1, double y1, bool shift)> on_rectangle;
  std::function<void(const PickHit&)> on_hover;
  std::function<void(const std::string& path)> on_drop;
  // Dragging selected vertices: start (returns false to refuse), move by a world offset, end.
  std::function<bool(const PickHit&)> on_drag_start;
  std::function<void(const glm::dvec3& offset)> on_drag_move;
  std::function<void()> on_drag_end;

  // The current view as an image (for File > Screenshot).
  Image screenshot();
  const UploadStats& last_upload() const { return renderer_.last_upload(); }

 protected:
  void draw() override;
  int handle(int event) override;

 private:
  bool camera_gesture(int button, int state) const;
  glm::dvec3 view_plane_offset(int x0, int y0, int x1, int y1) const;

  Renderer renderer_;
  RenderStyle pending_style_;
  bool style_dirty_ = true;
  Camera camera_;
  const Mesh* mesh_ = nullptr;
  bool mesh_dirty_ = true;
  bool bvh_dirty_ = true;
  PickBvh bvh_;
  Highlight highlight_;
  bool highlight_dirty_ = false;
  CameraPreset preset_ = CameraPreset::Maya;

  enum class Drag { Idle, Orbit, Pan, Dolly, Select, Vertices } drag_ = Drag::Idle;
  int press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  bool moved_ = false;
  bool gl_failed_ = false;
};

}  // namespace topmod
