#pragma once
// The OpenGL viewport: an Fl_Gl_Window with a 3.3+ core context, drawing through the
// shared renderer; camera gestures, hover picking, clicks and rectangle selection.
#include <FL/Fl_Gl_Window.H>

#include <functional>

#include "dlfl/mesh.h"
#include "doc/selection.h"
#include "image/image.h"
#include "render/camera.h"
#include "render/gl.h"  // GL prototypes before FLTK's gl.h
#include "render/picking.h"
#include "render/renderer.h"

namespace topmod {

enum class CameraPreset { Maya, Blender };  // Alt + left/middle/right, or middle / shift / ctrl

class Viewport : public Fl_Gl_Window {
 public:
  Viewport(int x, int y, int w, int h);
  ~Viewport() override;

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
  // The pick hierarchy of the mesh shown, refitted to the faces changed since the last
  // pick (rebuilt only when the draw arrays were, or when refits have piled up).
  const PickBvh& bvh();

  // While an orbit, pan or dolly drag is under way, or a wheel zoom happened in the last
  // kStillDelay seconds, the viewport draws interactive frames (FrameKind::Interactive:
  // no edge lines, back faces culled; see RenderStyle) and a full frame once the view is
  // still. Off: every frame is a full one (a preference for fast hardware).
  void set_interactive_frames(bool on) { interactive_frames_ = on; }
  bool interactive_frames() const { return interactive_frames_; }
  static constexpr double kStillDelay = 0.2;
  // Whether the frame being drawn now is an interactive one.
  bool view_moving() const;

  // What the viewport reports to the application.
  std::function<void(const PickHit&, bool shift)> on_click;
  std::function<void(double x0, double y0, double x1, double y1, bool shift)> on_rectangle;
  std::function<void(const PickHit&)> on_hover;
  // Dragging selected vertices: start (returns false to refuse), move by a world offset, end.
  std::function<bool(const PickHit&)> on_drag_start;
  std::function<void(const glm::dvec3& offset)> on_drag_move;
  std::function<void()> on_drag_end;

  // The current view as an image (for File > Screenshot).
  RgbaImage screenshot();
  const UploadStats& last_upload() const { return renderer_.last_upload(); }

 protected:
  void draw() override;
  int handle(int event) override;

 private:
  bool camera_gesture(int button, int state) const;
  // The CPU side of bringing the draw arrays up to date (no GL); the faces it finds
  // changed are queued for the pick hierarchy.
  void update_mesh_data();
  void wheel_moved();
  static void still_timeout(void* self);
  glm::dvec3 view_plane_offset(int x0, int y0, int x1, int y1) const;

  Renderer renderer_;
  RenderStyle pending_style_;
  bool style_dirty_ = true;
  Camera camera_;
  const Mesh* mesh_ = nullptr;
  bool mesh_dirty_ = true;             // the mesh may differ from what the draw arrays hold
  bool upload_pending_ = false;        // the draw arrays hold changes not yet on the GPU
  bool bvh_rebuild_ = true;            // the hierarchy must be built from scratch
  std::vector<uint32_t> bvh_touched_;  // faces to refit before the next pick
  PickBvh bvh_;
  bool interactive_frames_ = true;
  bool wheel_active_ = false;  // a wheel zoom less than kStillDelay ago
  Highlight highlight_;
  bool highlight_dirty_ = false;
  CameraPreset preset_ = CameraPreset::Maya;

  enum class Drag { Idle, Orbit, Pan, Dolly, Select, Vertices } drag_ = Drag::Idle;
  int press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  bool moved_ = false;
  bool gl_failed_ = false;
};

}  // namespace topmod
