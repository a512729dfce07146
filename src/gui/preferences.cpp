// The modeler's preferences: kept in FLTK's user preferences (camera bindings, shading,
// display flags, colours, autosave, undo steps, recent files), and their dialog.
#include <FL/Fl.H>
#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Color_Chooser.H>
#include <FL/Fl_Preferences.H>
#include <FL/Fl_Return_Button.H>
#include <FL/Fl_Value_Input.H>
#include <FL/Fl_Window.H>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gui/main_window.h"
#include "ops/size_guard.h"

namespace topmod {

namespace {

bool trace() { return std::getenv("TOPMOD_TRACE") != nullptr; }

Fl_Preferences& prefs() {
  static Fl_Preferences p(Fl_Preferences::USER, "topmod", "topmod");
  return p;
}
void get_color(Fl_Preferences& p, const char* key, glm::vec3& c) {
  float v[3] = {c.x, c.y, c.z};
  for (int k = 0; k < 3; ++k) p.get((std::string(key) + char('0' + k)).c_str(), v[k], v[k]);
  c = {v[0], v[1], v[2]};
}
void set_color(Fl_Preferences& p, const char* key, const glm::vec3& c) {
  const float v[3] = {c.x, c.y, c.z};
  for (int k = 0; k < 3; ++k) p.set((std::string(key) + char('0' + k)).c_str(), v[k]);
}

}  // namespace

std::string MainWindow::recovery_path() const {
  char dir[2048] = {0};
  prefs().getUserdataPath(dir, sizeof dir);
  return std::string(dir) + "recovery.dlfl";
}

void MainWindow::load_preferences() {
  Fl_Preferences& p = prefs();
  int mode = int(ShadeMode::Flat), undo = int(doc_.history_limits().max_steps);
  p.get("camera_preset", camera_preset_, 0);
  camera_preset_ = std::clamp(camera_preset_, 0, 1);
  p.get("shade_mode", mode, mode);
  p.get("autosave_minutes", autosave_minutes_, 3);
  p.get("undo_limit", undo, undo);
  double max_faces = kDefaultMaxResultFaces;
  p.get("max_result_faces", max_faces, max_faces);
  set_max_result_faces(std::isfinite(max_faces) && max_faces >= 0 ? std::floor(max_faces) : kDefaultMaxResultFaces);
  get_color(p, "face_color", style_.face_color);
  get_color(p, "background", style_.background);
  get_color(p, "edge_color", style_.edge_color);
  get_color(p, "selected_color", style_.selected_color);
  style_.mode = ShadeMode(std::clamp(mode, 0, 3));
  for (const DisplayFlag& f : display_flags()) {
    int v = f.field ? int(style_.*f.field) : 1;  // interactive frames: on unless set
    p.get(f.pref, v, v);
    if (f.field)
      style_.*f.field = v != 0;
    else
      view_->set_interactive_frames(v != 0);
  }
  int cull = int(style_.cull);
  p.get("cull", cull, cull);
  float moving_resolution = style_.moving_resolution;
  p.get("moving_resolution", moving_resolution, moving_resolution);
  style_.moving_resolution = moving_resolution == 0.5f || moving_resolution == 1.0f ? moving_resolution : 0.0f;
  style_.cull = CullMode(std::clamp(cull, 0, 2));
  view_->set_camera_preset(camera_preset_ ? CameraPreset::Blender : CameraPreset::Maya);
  HistoryLimits l = doc_.history_limits();
  l.max_steps = size_t(std::max(undo, 1));
  doc_.set_history_limits(l);
  recent_.clear();
  for (int ix = 0; ix < 8; ++ix) {
    char* s = nullptr;
    p.get(("recent" + std::to_string(ix)).c_str(), s, "");
    if (s && *s) recent_.push_back(s);
    std::free(s);
  }
  view_->set_style(style_);
  if (trace())
    std::fprintf(
        stderr, "preferences camera_preset=%d undo_limit=%zu autosave_minutes=%d shade_mode=%d max_faces=%.0f\n",
        camera_preset_, doc_.history_limits().max_steps, autosave_minutes_, int(style_.mode), max_result_faces());
}

void MainWindow::save_preferences() {
  Fl_Preferences& p = prefs();
  p.set("camera_preset", camera_preset_);
  p.set("shade_mode", int(style_.mode));
  p.set("autosave_minutes", autosave_minutes_);
  p.set("undo_limit", int(doc_.history_limits().max_steps));
  p.set("max_result_faces", max_result_faces());
  set_color(p, "face_color", style_.face_color);
  set_color(p, "background", style_.background);
  set_color(p, "edge_color", style_.edge_color);
  set_color(p, "selected_color", style_.selected_color);
  for (const DisplayFlag& f : display_flags())
    p.set(f.pref, f.field ? int(style_.*f.field) : int(view_->interactive_frames()));
  p.set("cull", int(style_.cull));
  p.set("moving_resolution", style_.moving_resolution);
  for (int ix = 0; ix < 8; ++ix)
    p.set(("recent" + std::to_string(ix)).c_str(), size_t(ix) < recent_.size() ? recent_[size_t(ix)].c_str() : "");
  p.flush();
}

void MainWindow::action_preferences() {
  Fl_Window dlg(360, 250, "Preferences");
  Fl_Choice camera(150, 15, 190, 25, "Camera bindings");
  camera.add("TopMod / Maya (Alt + drag)");
  camera.add("Blender (middle drag)");
  camera.value(camera_preset_);
  Fl_Value_Input autosave(150, 50, 80, 25, "Autosave (minutes)");
  autosave.value(autosave_minutes_);
  autosave.step(1);
  autosave.bounds(0, 120);
  Fl_Value_Input undo(150, 85, 80, 25, "Undo steps");
  undo.value(double(doc_.history_limits().max_steps));
  undo.step(1);
  // The size guard's limit (ops/size_guard.h): a mistyped level count is refused, not run.
  Fl_Value_Input max_faces(150, 160, 120, 25, "Largest result");
  max_faces.value(max_result_faces());
  max_faces.step(1);
  max_faces.bounds(0, 4e9);
  max_faces.tooltip(
      "An operator whose result would have more faces than this is refused, the mesh unchanged (0: no limit)");
  Fl_Box max_faces_unit(275, 160, 70, 25, "faces");
  max_faces_unit.align(FL_ALIGN_INSIDE | FL_ALIGN_LEFT);
  Fl_Button face(150, 120, 90, 25, "Face colour");
  Fl_Button back(250, 120, 90, 25, "Background");
  face.callback(
      [](Fl_Widget*, void* d) {
        auto* s = static_cast<RenderStyle*>(d);
        double r = s->face_color.x, g = s->face_color.y, b = s->face_color.z;
        if (fl_color_chooser("Face colour", r, g, b)) s->face_color = {float(r), float(g), float(b)};
      },
      &style_);
  back.callback(
      [](Fl_Widget*, void* d) {
        auto* s = static_cast<RenderStyle*>(d);
        double r = s->background.x, g = s->background.y, b = s->background.z;
        if (fl_color_chooser("Background", r, g, b)) s->background = {float(r), float(g), float(b)};
      },
      &style_);
  Fl_Return_Button ok(250, 205, 90, 30, "OK");
  ok.callback([](Fl_Widget* w, void*) { w->window()->hide(); });
  dlg.end();
  dlg.set_modal();
  dlg.show();
  while (dlg.shown()) Fl::wait();
  camera_preset_ = camera.value() ? 1 : 0;
  view_->set_camera_preset(camera_preset_ ? CameraPreset::Blender : CameraPreset::Maya);
  autosave_minutes_ = int(autosave.value());
  HistoryLimits l = doc_.history_limits();
  l.max_steps = size_t(std::max(1.0, undo.value()));
  doc_.set_history_limits(l);
  set_max_result_faces(std::clamp(std::floor(max_faces.value()), 0.0, 4e9));
  view_->set_style(style_);
  save_preferences();
  schedule_autosave();
}

}  // namespace topmod
