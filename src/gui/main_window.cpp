#include "gui/main_window.h"

#include <FL/Fl.H>
#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Menu_Bar.H>
#include <FL/Fl_Progress.H>
#include <FL/fl_ask.H>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "app/operator_table.h"
#include "dlfl/stats.h"
#include "gui/dialogs.h"
#include "gui/drop.h"
#include "gui/tool_panel.h"
#include "render/texture_image.h"

namespace topmod {

namespace {

constexpr int kMenuH = 25, kStatusH = 26, kPanelW = 280;
// The progress bar and the Cancel button sit at the right of the status bar while an
// operation runs.
constexpr int kProgressW = 260;

double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

bool trace() { return std::getenv("TOPMOD_TRACE") != nullptr; }

// How long an operation runs before the progress bar and the Cancel button show (and
// events are looked at): short operations should not flash them. TOPMOD_PROGRESS_DELAY
// (seconds) changes it, for tests that cancel at once.
double progress_delay() {
  static const double d = [] {
    const char* e = std::getenv("TOPMOD_PROGRESS_DELAY");
    char* end = nullptr;
    const double v = e ? std::strtod(e, &end) : 0.0;
    return e && end != e && v >= 0 ? v : 0.15;
  }();
  return d;
}

// Meshes above this many faces preview on Enter or release rather than per keystroke.
constexpr size_t kLiveFaces = 50000;

bool only_single_picks(const ToolSession& s) {
  bool any = false;
  for (const PickSlot& p : s.slots()) {
    if (!p.clicked) continue;
    if (p.many) return false;
    any = true;
  }
  return any;
}

// A pick tool with nothing to set but its picks and switches (delete-edge's cleanup, which
// the original's click always used at its default) applies once the picks are complete:
// delete-edge deletes the clicked edge, as in the original.
bool applies_on_picks(const ToolSession& s) {
  if (!only_single_picks(s)) return false;
  for (const ParamSpec& p : s.spec().params)
    if (pick_kind(p.type) == PickKind::None && p.type != ParamType::Bool) return false;
  return true;
}

}  // namespace

// ---- construction -------------------------------------------------------------------------

MainWindow::MainWindow(int W, int H) : Fl_Double_Window(W, H, "TopMod") {
  const int w = W, h = H;
  begin();
  menu_ = new Fl_Menu_Bar(0, 0, w, kMenuH);
  view_ = new Viewport(0, kMenuH, w - kPanelW, h - kMenuH - kStatusH);
  panel_ = new ToolPanel(w - kPanelW, kMenuH, kPanelW, h - kMenuH - kStatusH);
  panel_->on_change = [this](const std::string& k, const std::string& t) { session_changed(k, t); };
  panel_->on_apply = [this]() { apply_tool(); };
  panel_->on_close = [this]() { close_tool(); };
  status_ = new Fl_Box(0, h - kStatusH, w, kStatusH);
  status_->box(FL_THIN_DOWN_BOX);
  status_->align(FL_ALIGN_INSIDE | FL_ALIGN_LEFT | FL_ALIGN_CLIP);
  status_->labelsize(12);
  progress_ = new Fl_Progress(w - 255, h - kStatusH + 3, 170, kStatusH - 6);
  progress_->minimum(0);
  progress_->maximum(100);
  progress_->hide();
  cancel_ = new Fl_Button(w - 80, h - kStatusH + 2, 75, kStatusH - 4, "Cancel");
  cancel_->callback(
      [](Fl_Widget*, void* d) {
        static_cast<MainWindow*>(d)->cancel_requested_ = true;
        if (trace()) std::fprintf(stderr, "cancel requested\n");
      },
      this);
  cancel_->hide();
  end();
  resizable(view_);
  size_range(640, 420);
  callback([](Fl_Widget* win, void*) {
    auto* m = static_cast<MainWindow*>(win);
    if (Fl::event() == FL_SHORTCUT && Fl::event_key() == FL_Escape) return;  // Esc cancels tools, not the window
    if (m->running_) {
      m->cancel_requested_ = true;  // closing while an operation runs cancels it first
      return;
    }
    m->action_quit();
  });

  view_->on_click = [this](const PickHit& hit, bool shift) { handle_click(hit, shift); };
  view_->on_hover = [this](const PickHit& hit) { handle_hover(hit); };
  view_->on_rectangle = [this](double a, double b, double c, double d, bool s) { handle_rectangle(a, b, c, d, s); };
  // Dragging selected vertices: a preview of their positions, moved in place per motion
  // step, one undo step at the end.
  view_->on_drag_start = [this](const PickHit& hit) {
    const Selection& s = doc_.selection();
    if (s.mode != SelectionMode::Vertices || session_ || !hit.vertex.valid() || !s.contains(hit.vertex)) return false;
    drag_ = std::make_unique<VertexDrag>(doc_, s.vertices);
    return true;
  };
  view_->on_drag_move = [this](const glm::dvec3& d) {
    if (!drag_) return;
    drag_->move(Vec3(d.x, d.y, d.z));
    refresh_view();
  };
  view_->on_drag_end = [this]() {
    if (drag_ && drag_->finish()) {
      set_message("moved " + std::to_string(drag_->size()) + " vertices");
      if (trace()) std::fprintf(stderr, "moved %zu vertices\n", drag_->size());
    }
    drag_.reset();
    refresh_view();
  };

  load_preferences();
  build_menus();
  doc_.set_history_limits(doc_.history_limits());
  schedule_autosave();
}

MainWindow::~MainWindow() {
  session_.reset();  // before the document goes
  drag_.reset();
}

void MainWindow::resize(int x, int y, int w, int h) {
  Fl_Double_Window::resize(x, y, w, h);
  layout();
}

void MainWindow::layout() {
  const int W = w(), H = h();
  menu_->resize(0, 0, W, kMenuH);
  view_->resize(0, kMenuH, W - kPanelW, H - kMenuH - kStatusH);
  panel_->resize(W - kPanelW, kMenuH, kPanelW, H - kMenuH - kStatusH);
  // The status bar spans the window, but for the progress bar while one shows.
  status_->resize(0, H - kStatusH, progress_shown_ ? W - kProgressW : W, kStatusH);
  progress_->resize(W - 255, H - kStatusH + 3, 170, kStatusH - 6);
  cancel_->resize(W - 80, H - kStatusH + 2, 75, kStatusH - 4);
}

// ---- view and status ---------------------------------------------------------------------------

void MainWindow::refresh_view() {
  // The document's mesh is shown always (a preview is made in it); the view compares
  // what changed only when its revision moved.
  const bool changed = doc_.revision() != shown_revision_;
  shown_revision_ = doc_.revision();
  view_->show_mesh(&doc_.mesh(), changed);
  view_->set_highlight(highlight());
  if (session_) panel_->refresh();
  update_status();
}

void MainWindow::set_message(const std::string& m, bool error) {
  message_ = m;
  message_is_error_ = error;
  if (!session_) panel_->set_note(error ? m : "", error);
  update_status();
}

void MainWindow::update_status() {
  const MeshStats st = compute_stats(doc_.mesh());
  std::ostringstream o;
  o << "Mode: " << selection_mode_name(doc_.selection().mode);
  bool error = message_is_error_;
  std::string message = message_;
  if (session_) {
    o << "  |  Tool: " << session_->spec().label;
    if (session_->has_preview()) o << " (preview: Apply or Esc)";
    // What the tool says now replaces older messages (they are no longer true).
    if (!session_->message().empty() || session_->has_preview()) {
      message = session_->message();
      error = session_->message_is_error();
    }
  }
  // An error comes before the counts, where a narrow window still shows it.
  if (error && !message.empty()) o << "  |  error: " << message;
  o << "  |  V " << st.vertices << "  E " << st.edges << "  F " << st.faces << "  |  components " << st.components
    << ", genus " << st.genus;
  if (doc_.dirty()) o << "  |  modified";
  if (!error && !message.empty()) o << "  |  " << message;
  status_text_ = o.str();
  status_->label(status_text_.c_str());
  status_->labelcolor(error ? FL_DARK_RED : FL_FOREGROUND_COLOR);
  status_->redraw();
  std::string title = "TopMod - " + (doc_.file_name().empty() ? std::string("untitled") : doc_.file_name()) +
                      (doc_.dirty() ? " *" : "");
  copy_label(title.c_str());
}

// ---- tools ----------------------------------------------------------------------------------------

void MainWindow::action_tool(const OperatorSpec* spec, bool quick, const std::map<std::string, std::string>& values) {
  if (!spec) return;
  close_tool();
  message_.clear();
  message_is_error_ = false;
  session_ = std::make_unique<ToolSession>(doc_, *spec);  // keeps a selection that fits
  std::string unknown;
  for (const auto& [k, v] : values) {
    if (!spec->find_param(k)) {
      unknown += (unknown.empty() ? "" : ", ") + k;
      continue;
    }
    session_->set_value(k, v);
  }
  action_select_mode(doc_.selection().mode);  // the menu shows the mode the tool picks in
  panel_->show_session(session_.get(), doc_.mesh().num_faces() <= kLiveFaces);
  preview_tool();
  if (!unknown.empty()) {
    set_message(spec->name + " has no parameter " + unknown, true);
  } else if (quick && !only_single_picks(*session_) && session_->has_preview()) {
    apply_tool();
  }
}

void MainWindow::action_geometry_tool() {
  // The registry's transform takes vertices or faces: edges and corners become their
  // vertices first.
  const Mesh& m = doc_.mesh();
  Selection s = doc_.selection();
  if (s.mode == SelectionMode::Edges || s.mode == SelectionMode::Corners) {
    Selection v;
    v.mode = SelectionMode::Vertices;
    for (EdgeId e : s.edges) v.add(m.edge_vertex(e, 0)), v.add(m.edge_vertex(e, 1));
    for (CornerId c : s.corners) v.add(m.vertex(c));
    action_select_mode(SelectionMode::Vertices);
    doc_.set_selection(v);
  }
  action_tool(operator_registry().find("transform"), false);
}

void MainWindow::action_repeat_last_tool() {
  if (!last_tool_) {
    set_message("no tool has been applied yet", true);
    return;
  }
  action_tool(last_tool_, /*quick=*/true, last_values_);
}

void MainWindow::action_tool_by_name() {
  std::string text = ask_tool_command(operator_registry());
  if (text.empty()) return;
  // "name k=v k=v" is the command line's "name:k=v,k=v".
  const size_t space = text.find(' ');
  if (space != std::string::npos && text.find(':') == std::string::npos) {
    std::string arg = text.substr(0, space) + ":";
    std::istringstream rest(text.substr(space + 1));
    std::string kv;
    bool first = true;
    while (rest >> kv) arg += (first ? "" : ",") + kv, first = false;
    text = arg;
  }
  try {
    auto [name, values] = split_op_argument(text);
    const OperatorSpec* spec = operator_registry().find(name);
    if (!spec || spec->creates_mesh) {
      set_message("no tool named '" + name + "'", true);
      return;
    }
    action_tool(spec, false, values);
  } catch (const InvalidInput& e) {
    set_message(e.what(), true);
  }
}

void MainWindow::session_changed(const std::string& key, const std::string& text) {
  if (!session_ || running_) return;
  const ParamSpec* p = session_->spec().find_param(key);
  if (text.empty() && p && p->default_value.empty())
    session_->reset_value(key);  // the operator computes it
  else
    session_->set_value(key, text);
  preview_tool();  // every change redraws the preview
}

OperatorContext MainWindow::progress_context() {
  cancel_requested_ = false;
  progress_shown_ = false;
  running_ = true;
  progress_started_ = now_seconds();
  OperatorContext ctx;
  ctx.progress = [this](double f) {
    if (!progress_shown_ && now_seconds() - progress_started_ >= progress_delay()) {
      show_progress(true);
      if (trace()) std::fprintf(stderr, "progress shown at %.3f\n", f);
    }
    if (progress_shown_) {
      progress_->value(float(f * 100));
      Fl::check();
      if (trace()) std::fprintf(stderr, "progress %.3f%s\n", f, cancel_requested_ ? " cancel" : "");
    }
    return !cancel_requested_;
  };
  return ctx;
}

void MainWindow::show_progress(bool on) {
  progress_shown_ = on;
  layout();
  if (on) {
    progress_->show();
    cancel_->show();
    menu_->deactivate();
    view_->deactivate();
    panel_->deactivate();
  } else {
    progress_->hide();
    cancel_->hide();
    menu_->activate();
    view_->activate();
    panel_->activate();
  }
  redraw();
}

void MainWindow::end_progress() {
  running_ = false;
  if (progress_shown_) show_progress(false);
}

void MainWindow::preview_tool() {
  if (!session_) return;
  session_->update(progress_context());
  end_progress();
  if (session_->cancelled() && trace()) std::fprintf(stderr, "cancelled %s\n", session_->spec().name.c_str());
  if (session_->has_preview() && trace())
    std::fprintf(stderr, "preview %s V=%zu E=%zu F=%zu\n", session_->spec().name.c_str(), doc_.mesh().num_vertices(),
                 doc_.mesh().num_edges(), doc_.mesh().num_faces());
  if (trace() && session_->message() != traced_message_)
    std::fprintf(stderr, "tool message %s%s\n", session_->message_is_error() ? "error: " : "",
                 session_->message().c_str());
  traced_message_ = session_->message();
  refresh_view();
}

void MainWindow::new_from_primitive_panel(const OperatorSpec& spec) {
  if (!confirm_discard()) return;
  action_tool(&spec, false);
}

void MainWindow::apply_tool() {
  if (!session_ || running_) return;
  const std::string name = session_->spec().name;
  const Selection picks = doc_.selection();
  const bool applied = session_->apply(progress_context());
  end_progress();
  if (!applied) {
    // The session says why (what to click, or the refusal in the panel's words).
    if (session_->cancelled() && trace()) std::fprintf(stderr, "cancelled %s\n", name.c_str());
    refresh_view();
    return;
  }
  // The geometry tool moves what was selected: it stays selected.
  if (name == "transform") doc_.set_selection(picks);
  // For Repeat Last: the values typed (or suggested) for the parameters no click fills.
  // A primitive is not repeated: it would replace the mesh without asking.
  if (!session_->spec().creates_mesh) {
    last_tool_ = &session_->spec();
    last_values_.clear();
    for (const ParamSpec& p : last_tool_->params) {
      const bool picked = std::any_of(session_->slots().begin(), session_->slots().end(),
                                      [&](const PickSlot& slot) { return slot.param == &p; });
      if (!picked && session_->is_set(p.name)) last_values_[p.name] = session_->value(p.name);
    }
  }
  const MeshStats st = compute_stats(doc_.mesh());
  set_message(name + " applied: V " + std::to_string(st.vertices) + ", E " + std::to_string(st.edges) + ", F " +
              std::to_string(st.faces));
  if (trace()) std::fprintf(stderr, "applied %s V=%zu E=%zu F=%zu\n", name.c_str(), st.vertices, st.edges, st.faces);
  if (session_->spec().creates_mesh) {
    // A primitive from File > New starts a new document: no file name to save over, no
    // history of the mesh it replaced.
    Mesh made = doc_.mesh();
    session_.reset();
    panel_->show_session(nullptr, true);
    doc_.reset(std::move(made));
    refresh_view();
    view_->frame_all();
    return;
  }
  // Tools of single picks stay open for the next picks; the others close.
  if (!only_single_picks(*session_)) {
    session_.reset();
    panel_->show_session(nullptr, true);
  }
  refresh_view();
}

void MainWindow::close_tool() {
  drag_.reset();
  if (!session_) return;
  session_.reset();  // drops the preview
  panel_->show_session(nullptr, true);
  message_.clear();
  message_is_error_ = false;
  refresh_view();
}

// ---- edit -------------------------------------------------------------------------------------

void MainWindow::travel_history(bool forward) {
  close_tool();
  const SelectionMode mode = doc_.selection().mode;
  const std::string label = forward ? doc_.redo_label() : doc_.undo_label();
  const bool done = forward ? doc_.redo() : doc_.undo();
  // The selection of the step's time comes back, in the mode the user is in now.
  if (doc_.selection().mode != mode) doc_.set_selection_mode(mode);
  if (done)
    set_message((forward ? "redid " : "undid ") + label);
  else
    set_message(forward ? "nothing to redo" : "nothing to undo");
  if (trace()) std::fprintf(stderr, "%s %s\n", forward ? "redo" : "undo", label.c_str());
  refresh_view();
}

void MainWindow::action_delete_selected() {
  close_tool();
  try {
    const size_t n = delete_selected(doc_, operator_registry());
    set_message("deleted " + std::to_string(n));
  } catch (const InvalidInput& e) {
    set_message(word_refusal(e, operator_registry().find(e.op), Wording::Panel), true);
  } catch (const Error& e) {
    set_message(e.what(), true);
  }
  refresh_view();
}

// ---- display -----------------------------------------------------------------------------------

void MainWindow::action_shade(ShadeMode m) {
  style_.mode = m;
  view_->set_style(style_);
  save_preferences();
}

void MainWindow::action_toggle(const DisplayFlag& flag) {
  if (flag.field)
    style_.*flag.field = !(style_.*flag.field);
  else
    view_->set_interactive_frames(!view_->interactive_frames());
  view_->set_style(style_);
  save_preferences();
}

void MainWindow::action_moving_resolution(float r) {
  style_.moving_resolution = r;
  view_->set_style(style_);
  save_preferences();
}

void MainWindow::action_cull(CullMode c) {
  style_.cull = c;
  view_->set_style(style_);
  save_preferences();
}

void MainWindow::action_texture_image() {
  const std::string f = ask_path("Texture image (PNG, JPEG, BMP, TGA, ...)", texture_path_,
                                 "Images (*.{png,jpg,jpeg,bmp,tga,gif,ppm,pgm})", false);
  if (f.empty()) return;
  try {
    style_.texture = std::make_shared<const RgbaImage>(read_image(f));
    texture_path_ = f;
    view_->set_style(style_);
    set_message("texture " + f + (style_.mode == ShadeMode::Textured ? "" : " (Display > Textured shows it)"));
  } catch (const Error& e) {
    set_message(e.what(), true);
  }
}

void MainWindow::action_clear_texture() {
  style_.texture.reset();
  texture_path_.clear();
  view_->set_style(style_);
  set_message("textured mode shows the checker pattern of the texture coordinates");
}

void MainWindow::action_view(ViewPreset v) {
  view_->set_view(v);
  if (trace()) std::fprintf(stderr, "view %d\n", int(v));
}

void MainWindow::action_frame_selection() {
  const Mesh& m = doc_.mesh();
  const Selection& s = session_ ? session_->shown_selection() : doc_.selection();
  Bounds b;
  auto add = [&](VertexId v) {
    const Vec3& p = m.position(v);
    b.add({p.x, p.y, p.z});
  };
  for (FaceId f : s.faces)
    if (m.is_alive(f))
      for (CornerId c : m.face_corners(f)) add(m.vertex(c));
  for (EdgeId e : s.edges)
    if (m.is_alive(e)) add(m.edge_vertex(e, 0)), add(m.edge_vertex(e, 1));
  for (VertexId v : s.vertices)
    if (m.is_alive(v)) add(v);
  for (CornerId c : s.corners)
    if (m.is_alive(c)) add(m.vertex(c));
  if (b.empty())
    b = mesh_bounds(m);
  else if (b.radius() < 1e-9)
    b.add(b.min + glm::dvec3(0.1));
  view_->frame(b);
}

void MainWindow::action_reset_camera() { view_->frame_all(); }

// ---- selection -----------------------------------------------------------------------------------

void MainWindow::action_select_mode(SelectionMode m) {
  if (session_ && session_->picks_elements()) {
    // A tool that picks nothing of this kind closes.
    bool takes = false;
    for (const PickSlot& s : session_->slots()) takes = takes || (s.clicked && s.kind == pick_kind_of(m));
    if (!takes) close_tool();
  }
  if (doc_.selection().mode != m) {
    if (session_) {
      Selection none;
      none.mode = m;
      session_->set_picks(none);
    }
    doc_.set_selection_mode(m);
    if (session_) preview_tool();
  }
  const char* names[] = {"Selection/Mode/Faces", "Selection/Mode/Edges", "Selection/Mode/Vertices",
                         "Selection/Mode/Corners"};
  const Fl_Menu_Item* it = menu_->find_item(names[int(m)]);
  if (it) const_cast<Fl_Menu_Item*>(it)->setonly();
  refresh_view();
}

void MainWindow::change_selection(Selection s) {
  if (session_) {
    session_->set_picks(std::move(s));
    preview_tool();
  } else {
    doc_.set_selection(std::move(s));
  }
}

void MainWindow::action_select(const SelectCommand& c) {
  if (session_) session_->cancel();  // the picks name elements of the mesh without a preview
  const Mesh& m = doc_.mesh();
  const Selection r = c.run(m, doc_.selection());
  if (r.mode != doc_.selection().mode) action_select_mode(r.mode);
  change_selection(r);
  set_message(std::string(c.word) + ": " + std::to_string(doc_.selection().size()) + " selected");
  refresh_view();
}

void MainWindow::handle_click(const PickHit& hit_in, bool shift) {
  if (drag_) return;
  PickHit h = hit_in;
  if (session_ && session_->has_preview()) {
    // Picks name elements of the mesh without the preview: drop it, pick again.
    session_->cancel();
    refresh_view();
    h = view_->pick(Fl::event_x() - view_->x(), Fl::event_y() - view_->y());
  }
  const SelectionMode mode = doc_.selection().mode;
  if (session_ && session_->picks_elements()) {
    bool taken = false;
    if (h.hit) {
      switch (mode) {
        case SelectionMode::Faces:
          taken = session_->pick(h.face, shift);
          break;
        case SelectionMode::Edges:
          taken = h.edge.valid() && session_->pick(h.edge, shift);
          break;
        case SelectionMode::Vertices:
          taken = session_->pick(h.vertex, shift);
          break;
        case SelectionMode::Corners:
          taken = session_->pick(h.corner, shift);
          break;
      }
    }
    if (trace() && h.hit)
      std::fprintf(stderr, "pick face=%u corner=%u vertex=%u edge=%u selected=%zu\n", h.face.idx, h.corner.idx,
                   h.vertex.idx, h.edge.idx, doc_.selection().size());
    preview_tool();
    if (taken && session_->picks_complete() && session_->has_preview() && applies_on_picks(*session_)) apply_tool();
    refresh_view();
    return;
  }
  Selection s = doc_.selection();
  if (!h.hit) {
    if (!shift) s = select_none(s);
  } else {
    auto apply = [&](auto id) {
      if (shift) {
        s.toggle(id);
      } else {
        s = Selection{};
        s.mode = mode;
        s.add(id);
      }
    };
    switch (mode) {
      case SelectionMode::Faces:
        apply(h.face);
        break;
      case SelectionMode::Edges:
        if (h.edge.valid()) apply(h.edge);
        break;
      case SelectionMode::Vertices:
        apply(h.vertex);
        break;
      case SelectionMode::Corners:
        apply(h.corner);
        break;
    }
  }
  change_selection(s);
  if (trace() && h.hit)
    std::fprintf(stderr, "pick face=%u corner=%u vertex=%u edge=%u selected=%zu\n", h.face.idx, h.corner.idx,
                 h.vertex.idx, h.edge.idx, doc_.selection().size());
  refresh_view();
}

void MainWindow::handle_hover(const PickHit& h) {
  auto same = [](const PickHit& a, const PickHit& b) {
    return a.hit == b.hit && a.face == b.face && a.edge == b.edge && a.vertex == b.vertex && a.corner == b.corner;
  };
  if (same(h, hover_)) return;
  hover_ = h;
  view_->set_highlight(highlight());
}

void MainWindow::handle_rectangle(double x0, double y0, double x1, double y1, bool shift) {
  if (session_) session_->cancel();  // rectangles pick on the mesh without a preview
  refresh_view();
  const Mesh& m = doc_.mesh();
  Selection s = shift ? doc_.selection() : select_none(doc_.selection());
  Camera cam = view_->camera();
  cam.width = view_->w();
  cam.height = view_->h();
  if (s.mode == SelectionMode::Faces) {
    for (FaceId f : view_->bvh().faces_in_rect(m, cam, x0, y0, x1, y1)) s.add(f);
  } else if (s.mode == SelectionMode::Vertices) {
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    for (VertexId v : m.vertices()) {
      const Vec3& p = m.position(v);
      const glm::dvec3 q = cam.project({p.x, p.y, p.z});
      if (q.x < x0 || q.x > x1 || q.y < y0 || q.y > y1) continue;
      const Ray r = cam.ray(q.x, q.y);
      const PickHit h = view_->bvh().cast(m, r);
      const double d = glm::length(glm::dvec3(p.x, p.y, p.z) - r.origin);
      if (!h.hit || h.t >= d - 1e-6 * (1 + d)) s.add(v);  // nothing in front of it
    }
  } else {
    set_message("rectangle selection picks faces or vertices");
    if (session_) preview_tool();
    return;
  }
  change_selection(s);
  set_message(std::to_string(doc_.selection().size()) + " selected");
  refresh_view();
}

Highlight MainWindow::highlight() const {
  Highlight h;
  const Selection& s = session_ ? session_->shown_selection() : doc_.selection();
  const Mesh& m = doc_.mesh();
  // Only live handles: a preview may have freed what the selection names.
  for (FaceId f : s.faces)
    if (m.is_alive(f)) h.faces.push_back(f);
  for (EdgeId e : s.edges)
    if (m.is_alive(e)) h.edges.push_back(e);
  for (VertexId v : s.vertices)
    if (m.is_alive(v)) h.vertices.push_back(v);
  for (CornerId c : s.corners)
    if (m.is_alive(c)) h.corners.push_back(c);
  const bool previewing = session_ && session_->has_preview();
  if (hover_.hit && !previewing) {
    switch (doc_.selection().mode) {
      case SelectionMode::Faces:
        h.hover_face = hover_.face;
        break;
      case SelectionMode::Edges:
        h.hover_edge = hover_.edge;
        break;
      case SelectionMode::Vertices:
        h.hover_vertex = hover_.vertex;
        break;
      case SelectionMode::Corners:
        h.hover_corner = hover_.corner;
        break;
    }
  }
  return h;
}

// ---- keyboard -------------------------------------------------------------------------------

int MainWindow::handle(int event) {
  if (running_) {
    // An operation runs (events arrive through its progress calls): Esc cancels it,
    // the Cancel button works, everything else waits.
    if ((event == FL_SHORTCUT || event == FL_KEYBOARD) && Fl::event_key() == FL_Escape) {
      cancel_requested_ = true;
      if (trace()) std::fprintf(stderr, "cancel requested\n");
      return 1;
    }
    if (event == FL_SHORTCUT || event == FL_KEYBOARD || event == FL_PASTE ||
        (event >= FL_DND_ENTER && event <= FL_DND_RELEASE))
      return 0;
    return Fl_Double_Window::handle(event);
  }
  switch (event) {
    case FL_DND_ENTER:
    case FL_DND_DRAG:
    case FL_DND_LEAVE:
      // The window takes drops anywhere (and its own FL_PASTE), not its children.
      Fl::belowmouse(this);
      return 1;
    case FL_DND_RELEASE:
      return 1;
    case FL_PASTE: {
      if (panel_->editing()) break;  // a paste into a field
      const std::vector<std::string> paths =
          parse_dropped_paths(std::string(Fl::event_text(), size_t(Fl::event_length())));
      if (trace()) std::fprintf(stderr, "drop %zu path(s)\n", paths.size());
      if (paths.empty()) {
        set_message("the drop held no local file", true);
        return 1;
      }
      if (confirm_discard() && open_file(paths.front()) && paths.size() > 1)
        set_message("opened " + paths.front() + " (the first of " + std::to_string(paths.size()) + " dropped files)");
      return 1;
    }
    default:
      break;
  }
  if (event == FL_SHORTCUT && Fl::event_key() == FL_Escape) {
    if (session_) {
      const bool dropped = session_->has_preview();
      const std::string name = session_->spec().name;
      close_tool();
      if (dropped) set_message("closed " + name + " without applying it");
    } else {
      doc_.set_selection(select_none(doc_.selection()));
      refresh_view();
    }
    return 1;
  }
  if (event == FL_SHORTCUT && (Fl::event_key() == FL_Enter || Fl::event_key() == FL_KP_Enter) && session_) {
    apply_tool();
    return 1;
  }
  // While a field of the panel has the keyboard, keys are its text: no menu shortcut
  // (digits switch views, Ctrl+A selects everything) may fire.
  if (event == FL_SHORTCUT && panel_->editing()) return 0;
  return Fl_Double_Window::handle(event);
}

// ---- help ---------------------------------------------------------------------------------------

void MainWindow::action_shortcuts() {
  fl_message(
      "Camera (TopMod/Maya preset): Alt + left drag orbits, Alt + middle pans, Alt + right dollies;\n"
      "Blender preset: middle drag orbits, Shift + middle pans, Ctrl + middle dollies.\n"
      "Wheel zooms toward the cursor.  F frames the selection, Home frames all.\n"
      "1 front, 3 side, 7 top, 5 perspective.  F5..F8: wireframe, flat, smooth, textured.\n\n"
      "Click selects (Shift toggles), drag draws a selection rectangle (faces, vertices).\n"
      "In vertex mode, dragging a selected vertex moves the selection in the view plane.\n"
      "Ctrl+1..4: face, edge, vertex, corner mode.  Ctrl+A all, Ctrl+I inverse, Ctrl+= grow, Ctrl+- shrink.\n\n"
      "Tools: i insert edge (pick two corners), d delete edge, e extrude (cubical), c Catmull-Clark,\n"
      "t move/rotate/scale.  A tool's panel previews live; Enter or Apply commits, Esc cancels.\n"
      "Number fields take typed values; their sliders move by the step, Shift + drag by a tenth.\n"
      "Ctrl+Z undo, Ctrl+Shift+Z redo, Ctrl+S save, Ctrl+O open, Delete deletes selected edges.");
}

void MainWindow::action_about() {
  fl_message(
      "TopMod: topological mesh modeling on the doubly linked face list.\n"
      "Every mesh is a valid orientable 2-manifold; every edit goes through four core operators.");
}

}  // namespace topmod
