#include "gui/viewport.h"

#include <FL/Fl.H>
#include <FL/fl_draw.H>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace topmod {

Viewport::Viewport(int x, int y, int w, int h) : Fl_Gl_Window(x, y, w, h) {
  mode(FL_RGB | FL_DOUBLE | FL_DEPTH | FL_OPENGL3);
  camera_.set_preset(ViewPreset::Iso);
  camera_.orthographic = false;
}

Viewport::~Viewport() { Fl::remove_timeout(still_timeout, this); }

void Viewport::show_mesh(const Mesh* mesh, bool changed) {
  // Another mesh (a preview, the document back) is compared with the one shown like an
  // edit: the draw arrays find the slots that differ, the hierarchy refits those faces.
  if (mesh != mesh_ || changed) mesh_dirty_ = true;
  mesh_ = mesh;
  redraw();
}

void Viewport::update_mesh_data() {
  if (!mesh_ || !mesh_dirty_) return;
  const DrawUpdateStats u = renderer_.update_data(*mesh_);
  mesh_dirty_ = false;
  upload_pending_ = true;
  if (u.full) {
    bvh_rebuild_ = true;
    bvh_touched_.clear();
  } else if (!bvh_rebuild_) {
    const auto& t = renderer_.data().touched_faces();
    bvh_touched_.insert(bvh_touched_.end(), t.begin(), t.end());
    // Edits that touched much of the mesh before any pick: one build instead.
    if (bvh_touched_.size() > mesh_->face_capacity() / 2 + 64) {
      bvh_rebuild_ = true;
      bvh_touched_.clear();
    }
  }
}

void Viewport::set_highlight(const Highlight& h) {
  highlight_ = h;
  highlight_dirty_ = true;
  redraw();
}

void Viewport::set_style(const RenderStyle& s) {
  pending_style_ = s;
  style_dirty_ = true;
  redraw();
}

void Viewport::frame(const Bounds& b) {
  camera_.width = w();
  camera_.height = h();
  if (!b.empty()) camera_.frame(b);
  redraw();
}

void Viewport::frame_all() {
  if (mesh_) frame(mesh_bounds(*mesh_));
}

void Viewport::set_view(ViewPreset v) {
  camera_.set_preset(v);
  frame_all();
}

const PickBvh& Viewport::bvh() {
  if (!mesh_) return bvh_;
  update_mesh_data();
  if (bvh_rebuild_) {
    bvh_.build(*mesh_);
    bvh_rebuild_ = false;
  } else if (!bvh_touched_.empty()) {
    bvh_.refit(*mesh_, bvh_touched_);
  }
  bvh_touched_.clear();
  return bvh_;
}

bool Viewport::view_moving() const {
  if (!interactive_frames_) return false;
  return drag_ == Drag::Orbit || drag_ == Drag::Pan || drag_ == Drag::Dolly || wheel_active_;
}

void Viewport::still_timeout(void* self) {
  auto* v = static_cast<Viewport*>(self);
  v->wheel_active_ = false;
  v->redraw();  // the full frame
}

void Viewport::wheel_moved() {
  wheel_active_ = true;
  Fl::remove_timeout(still_timeout, this);
  Fl::add_timeout(kStillDelay, still_timeout, this);
}

PickHit Viewport::pick(int x, int y) {
  if (!mesh_) return {};
  camera_.width = w();
  camera_.height = h();
  return bvh().cast(*mesh_, camera_.ray(x + 0.5, y + 0.5));
}

void Viewport::draw() {
  if (gl_failed_) return;
  if (!renderer_.initialized()) {
    std::string err;
    if (!renderer_.init(&err)) {
      std::fprintf(stderr, "topmod: OpenGL 3.3 core is not available: %s\n", err.c_str());
      gl_failed_ = true;
      return;
    }
    // init() emptied the draw arrays: the next update is a full one (and rebuilds the
    // pick hierarchy).
    mesh_dirty_ = true;
    highlight_dirty_ = true;
    style_dirty_ = true;
    if (std::getenv("TOPMOD_TRACE"))
      std::fprintf(stderr, "viewport %d %d %d %d GL %s\n", x(), y(), w(), h(), (const char*)glGetString(GL_VERSION));
  }
  if (style_dirty_) {
    renderer_.set_style(pending_style_);
    style_dirty_ = false;
    upload_pending_ = true;  // overlays that depend on the style (IDs, normals) are built there
  }
  camera_.width = pixel_w();
  camera_.height = pixel_h();
  if (mesh_) {
    // One comparison with the mesh per change (a pick may have done it already); a
    // hover that only moves the highlight compares nothing.
    update_mesh_data();
    if (highlight_dirty_) {
      renderer_.set_highlight(*mesh_, highlight_);
      highlight_dirty_ = false;
      upload_pending_ = true;
    }
    if (upload_pending_) {
      renderer_.upload_changes(*mesh_);
      upload_pending_ = false;
    }
  }
  renderer_.draw(camera_, view_moving() ? FrameKind::Interactive : FrameKind::Full);
  if (drag_ == Drag::Select && moved_) {
    // No fixed-function GL in a core context: the rubber band is drawn by FLTK after
    // the swap would be ideal; a scissored clear of a 1-pixel frame does the job.
    glEnable(GL_SCISSOR_TEST);
    glClearColor(1, 1, 1, 1);
    const int x0 = std::min(press_x_, last_x_), x1 = std::max(press_x_, last_x_);
    const int y0 = h() - std::max(press_y_, last_y_), y1 = h() - std::min(press_y_, last_y_);
    const int rects[4][4] = {{x0, y0, x1 - x0, 1}, {x0, y1, x1 - x0, 1}, {x0, y0, 1, y1 - y0}, {x1, y0, 1, y1 - y0}};
    for (const auto& r : rects) {
      glScissor(r[0], r[1], std::max(r[2], 1), std::max(r[3], 1));
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
  }
}

bool Viewport::camera_gesture(int button, int state) const {
  if (preset_ == CameraPreset::Maya) return (state & FL_ALT) != 0;
  return button == FL_MIDDLE_MOUSE;
}

glm::dvec3 Viewport::view_plane_offset(int x0, int y0, int x1, int y1) const {
  const double pixel = 2.0 * camera_.distance * std::tan(camera_.fov_y * 0.5) / std::max(h(), 1);
  return (x1 - x0) * pixel * camera_.right() - (y1 - y0) * pixel * camera_.up();
}

int Viewport::handle(int event) {
  const int ex = Fl::event_x(), ey = Fl::event_y();
  switch (event) {
    case FL_ENTER:
    case FL_FOCUS:
    case FL_UNFOCUS:
      return 1;
    case FL_LEAVE:
      if (on_hover) on_hover(PickHit{});
      return 1;
    case FL_MOVE:
      if (on_hover) on_hover(pick(ex, ey));
      return 1;
    case FL_PUSH: {
      take_focus();
      press_x_ = last_x_ = ex;
      press_y_ = last_y_ = ey;
      moved_ = false;
      const int button = Fl::event_button(), state = Fl::event_state();
      if (camera_gesture(button, state)) {
        if (preset_ == CameraPreset::Maya) {
          drag_ = button == FL_LEFT_MOUSE ? Drag::Orbit : button == FL_MIDDLE_MOUSE ? Drag::Pan : Drag::Dolly;
        } else {
          drag_ = (state & FL_SHIFT) ? Drag::Pan : (state & FL_CTRL) ? Drag::Dolly : Drag::Orbit;
        }
        return 1;
      }
      if (button == FL_LEFT_MOUSE) {
        const PickHit h = pick(ex, ey);
        drag_ = (on_drag_start && h.hit && on_drag_start(h)) ? Drag::Vertices : Drag::Select;
        return 1;
      }
      if (button == FL_MIDDLE_MOUSE) {  // middle without Alt pans in every preset
        drag_ = Drag::Pan;
        return 1;
      }
      return 0;
    }
    case FL_DRAG: {
      const int dx = ex - last_x_, dy = ey - last_y_;
      if (std::abs(ex - press_x_) + std::abs(ey - press_y_) > 3) moved_ = true;
      switch (drag_) {
        case Drag::Orbit:
          camera_.orbit(dx, dy);
          break;
        case Drag::Pan:
          camera_.pan(dx, dy);
          break;
        case Drag::Dolly:
          camera_.dolly(-dy + dx);
          break;
        case Drag::Vertices:
          if (moved_ && on_drag_move) on_drag_move(view_plane_offset(press_x_, press_y_, ex, ey));
          break;
        default:
          break;
      }
      last_x_ = ex;
      last_y_ = ey;
      redraw();
      return 1;
    }
    case FL_RELEASE: {
      const Drag d = drag_;
      drag_ = Drag::Idle;
      const bool shift = (Fl::event_state() & FL_SHIFT) != 0;
      if (d == Drag::Select) {
        if (!moved_) {
          if (on_click) on_click(pick(ex, ey), shift);
        } else if (on_rectangle) {
          on_rectangle(press_x_, press_y_, ex, ey, shift);
        }
      } else if (d == Drag::Vertices) {
        if (moved_) {
          if (on_drag_end) on_drag_end();
        } else if (on_click) {
          if (on_drag_end) on_drag_end();
          on_click(pick(ex, ey), shift);
        }
      }
      redraw();
      return 1;
    }
    case FL_MOUSEWHEEL: {
      camera_.width = w();
      camera_.height = h();
      camera_.zoom_toward(ex + 0.5, ey + 0.5, std::pow(1.12, Fl::event_dy()));
      wheel_moved();
      redraw();
      return 1;
    }
    default:
      return Fl_Gl_Window::handle(event);
  }
}

RgbaImage Viewport::screenshot() {
  make_current();
  draw();
  RgbaImage img;
  img.width = pixel_w();
  img.height = pixel_h();
  img.rgba = Renderer::read_pixels(img.width, img.height);
  for (size_t ix = 3; ix < img.rgba.size(); ix += 4) img.rgba[ix] = 255;
  redraw();
  return img;
}

}  // namespace topmod
