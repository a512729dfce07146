#include "gui/main_window.h"

#include <FL/Fl.H>
#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Check_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Color_Chooser.H>
#include <FL/Fl_File_Chooser.H>
#include <FL/Fl_Input.H>
#include <FL/Fl_Menu_Bar.H>
#include <FL/Fl_Preferences.H>
#include <FL/Fl_Progress.H>
#include <FL/Fl_Return_Button.H>
#include <FL/Fl_Scroll.H>
#include <FL/Fl_Value_Input.H>
#include <FL/Fl_Value_Slider.H>
#include <FL/filename.H>
#include <FL/fl_ask.H>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "app/operator_table.h"
#include "dlfl/geometry.h"
#include "dlfl/stats.h"
#include "gui/dialogs.h"
#include "gui/drop.h"
#include "io/mesh_io.h"
#include "ops/primitives.h"
#include "render/texture_image.h"

namespace topmod {

namespace {

constexpr int kMenuH = 25, kStatusH = 26, kPanelW = 280;
MainWindow* g_main = nullptr;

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

// The material library a mesh file names (`mtllib` of OBJ and .dlfl), from the head of
// the file where writers put it; empty when none.
std::string mtllib_of(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  std::string head(65536, '\0');
  head.resize(std::fread(head.data(), 1, head.size(), f));
  std::fclose(f);
  for (size_t at = 0; at < head.size();) {
    size_t end = head.find('\n', at);
    if (end == std::string::npos) end = head.size();
    if (head.compare(at, 7, "mtllib ") == 0) {
      std::string name = head.substr(at + 7, end - at - 7);
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      return name;
    }
    at = end + 1;
  }
  return "";
}

// Menu labels treat '/', '&' and '_' specially.
std::string menu_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '/' || c == '&' || c == '_' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

// Keyboard shortcuts of the most used tools, bound when the registry has them.
int tool_shortcut(const std::string& name) {
  static const std::map<std::string, int> keys = {
      {"extrude-cubical", 'e'},      {"insert-edge", 'i'},    {"delete-edge", 'd'},   {"catmull-clark", 'c'},
      {"doo-sabin", FL_SHIFT + 'd'}, {"subdivide-edge", 's'}, {"collapse-edge", 'k'}, {"create-vertex", 'v'},
  };
  auto it = keys.find(name);
  return it == keys.end() ? 0 : it->second;
}

}  // namespace

// ---- the geometry tool ----------------------------------------------------------------

OperatorSpec geometry_tool_spec() {
  OperatorSpec s;
  s.name = "transform";
  s.category = "Geometry";
  s.description = "Move, rotate and scale the selected vertices about their centroid";
  auto vec = [](std::string name, std::string def, std::string desc, double lo, double hi, bool scalar) {
    ParamSpec p;
    p.name = std::move(name);
    p.type = ParamType::Vec3;
    p.default_value = std::move(def);
    p.description = std::move(desc);
    p.min = lo;
    p.max = hi;
    p.scalar_ok = scalar;
    return p;
  };
  ParamSpec vs;
  vs.name = "vertices";
  vs.type = ParamType::Vertices;
  vs.required = true;
  vs.description = "the vertices to transform (the vertices of the selection)";
  s.params = {vs, vec("translate", "0;0;0", "offset x;y;z", -1e6, 1e6, false),
              vec("rotate", "0;0;0", "rotation about x, y, z in degrees (applied in that order)", -360, 360, false),
              vec("scale", "1;1;1", "scale factors x;y;z about the centroid", -100, 100, true)};
  s.run = [](Mesh& m, const ParamValues& v, const OperatorContext&) {
    const auto& verts = v.get_vertices("vertices");
    const Vec3 c = centroid(m, verts), t = v.get_vec3("translate"), r = v.get_vec3("rotate"), k = v.get_vec3("scale");
    const double d = M_PI / 180.0;
    for (VertexId x : verts) {
      Vec3 p = m.position(x) - c;
      p = {p.x * k.x, p.y * k.y, p.z * k.z};
      p = rotate(p, {1, 0, 0}, r.x * d);
      p = rotate(p, {0, 1, 0}, r.y * d);
      p = rotate(p, {0, 0, 1}, r.z * d);
      m.set_position(x, p + c + t);
    }
    OperatorResult res;
    res.vertices = verts;
    return res;
  };
  return s;
}

// ---- construction -------------------------------------------------------------------------

MainWindow::MainWindow(int W, int H) : Fl_Double_Window(W, H, "TopMod") {
  const int w = W, h = H;
  g_main = this;
  geometry_spec_ = std::make_unique<OperatorSpec>(geometry_tool_spec());
  begin();
  menu_ = new Fl_Menu_Bar(0, 0, w, kMenuH);
  view_ = new Viewport(0, kMenuH, w - kPanelW, h - kMenuH - kStatusH);
  panel_ = new Fl_Group(w - kPanelW, kMenuH, kPanelW, h - kMenuH - kStatusH);
  panel_->box(FL_FLAT_BOX);
  panel_title_ = new Fl_Box(w - kPanelW + 5, kMenuH + 5, kPanelW - 10, 60);
  panel_title_->align(FL_ALIGN_INSIDE | FL_ALIGN_TOP_LEFT | FL_ALIGN_WRAP);
  panel_title_->labelsize(13);
  panel_scroll_ = new Fl_Scroll(w - kPanelW, kMenuH + 70, kPanelW, h - kMenuH - kStatusH - 110);
  panel_scroll_->type(Fl_Scroll::VERTICAL);
  panel_scroll_->end();
  apply_ = new Fl_Return_Button(w - kPanelW + 10, h - kStatusH - 35, 120, 28, "Apply");
  apply_->callback([](Fl_Widget*, void*) { g_main->apply_tool(); });
  close_ = new Fl_Button(w - kPanelW + 140, h - kStatusH - 35, 120, 28, "Close (Esc)");
  close_->callback([](Fl_Widget*, void*) { g_main->cancel_tool(); });
  panel_->end();
  panel_->resizable(panel_scroll_);
  status_ = new Fl_Box(0, h - kStatusH, w - 260, kStatusH);
  status_->box(FL_THIN_DOWN_BOX);
  status_->align(FL_ALIGN_INSIDE | FL_ALIGN_LEFT | FL_ALIGN_CLIP);
  status_->labelsize(12);
  progress_ = new Fl_Progress(w - 255, h - kStatusH + 3, 170, kStatusH - 6);
  progress_->minimum(0);
  progress_->maximum(100);
  progress_->hide();
  cancel_ = new Fl_Button(w - 80, h - kStatusH + 2, 75, kStatusH - 4, "Cancel");
  cancel_->callback([](Fl_Widget*, void*) {
    g_main->cancel_requested_ = true;
    if (trace()) std::fprintf(stderr, "cancel requested\n");
  });
  cancel_->hide();
  end();
  resizable(view_);
  size_range(640, 420);
  callback([](Fl_Widget*, void*) {
    if (Fl::event() == FL_SHORTCUT && Fl::event_key() == FL_Escape) return;  // Esc cancels tools, not the window
    if (g_main->running_) {
      g_main->cancel_requested_ = true;  // closing while an operation runs cancels it first
      return;
    }
    g_main->action_quit();
  });

  view_->on_click = [this](const PickHit& hit, bool shift) { handle_click(hit, shift); };
  view_->on_hover = [this](const PickHit& hit) { handle_hover(hit); };
  view_->on_rectangle = [this](double a, double b, double c, double d, bool s) { handle_rectangle(a, b, c, d, s); };
  view_->on_drag_start = [this](const PickHit& hit) {
    const Selection& s = doc_.selection();
    if (s.mode != SelectionMode::Vertices || tool_ || !hit.vertex.valid() || !s.contains(hit.vertex)) return false;
    drag_vertices_ = s.vertices;
    drag_start_.clear();
    for (VertexId v : drag_vertices_) drag_start_.push_back(doc_.mesh().position(v));
    return true;
  };
  view_->on_drag_move = [this](const glm::dvec3& d) {
    if (drag_vertices_.empty()) return;
    preview_ = doc_.mesh();
    for (size_t ix = 0; ix < drag_vertices_.size(); ++ix)
      preview_->set_position(drag_vertices_[ix], drag_start_[ix] + Vec3(d.x, d.y, d.z));
    preview_selection_ = doc_.selection();
    refresh_view(true);
  };
  view_->on_drag_end = [this]() {
    if (preview_ && !drag_vertices_.empty()) {
      std::vector<Vec3> to;
      for (VertexId v : drag_vertices_) to.push_back(preview_->position(v));
      preview_.reset();
      doc_.move_vertices("move vertices", drag_vertices_, to);
      set_message("moved " + std::to_string(to.size()) + " vertices");
      if (trace()) std::fprintf(stderr, "moved %zu vertices\n", to.size());
    }
    drag_vertices_.clear();
    refresh_view(true);
  };

  load_preferences();
  build_menus();
  close_panel();
  doc_.set_history_limits(doc_.history_limits());
  schedule_autosave();
}

MainWindow::~MainWindow() { g_main = nullptr; }

void MainWindow::resize(int x, int y, int w, int h) {
  Fl_Double_Window::resize(x, y, w, h);
  layout();
}

void MainWindow::layout() {
  const int W = w(), H = h();
  menu_->resize(0, 0, W, kMenuH);
  view_->resize(0, kMenuH, W - kPanelW, H - kMenuH - kStatusH);
  panel_->resize(W - kPanelW, kMenuH, kPanelW, H - kMenuH - kStatusH);
  panel_title_->resize(W - kPanelW + 5, kMenuH + 5, kPanelW - 10, 60);
  panel_scroll_->resize(W - kPanelW, kMenuH + 70, kPanelW, H - kMenuH - kStatusH - 110);
  apply_->resize(W - kPanelW + 10, H - kStatusH - 35, 120, 28);
  close_->resize(W - kPanelW + 140, H - kStatusH - 35, 120, 28);
  status_->resize(0, H - kStatusH, W - 260, kStatusH);
  progress_->resize(W - 255, H - kStatusH + 3, 170, kStatusH - 6);
  cancel_->resize(W - 80, H - kStatusH + 2, 75, kStatusH - 4);
}

// ---- menus ----------------------------------------------------------------------------------

void MainWindow::build_menus() {
  menu_->clear();
  auto cb = [](void (*f)(MainWindow*)) { return f; };
  struct Item {
    const char* label;
    int key;
    void (*fn)(MainWindow*);
    int flags;
  };
  // Static actions: the function pointer travels as user data.
  auto add = [this](const std::string& label, int key, void (*fn)(MainWindow*), int flags = 0) {
    menu_->add(
        label.c_str(), key, [](Fl_Widget*, void* d) { reinterpret_cast<void (*)(MainWindow*)>(d)(g_main); },
        reinterpret_cast<void*>(fn), flags);
  };
  (void)cb;
  const Registry& reg = operator_registry();
  for (const auto& s : reg.all())
    if (s.creates_mesh)
      menu_->add(("File/New/" + menu_escape(s.name)).c_str(), 0,
                 [](Fl_Widget*, void* d) { g_main->new_from_primitive(*static_cast<const OperatorSpec*>(d)); },
                 const_cast<OperatorSpec*>(&s));
  add("File/Open...", FL_CTRL + 'o', [](MainWindow* m) { m->action_open(); });
  add(
      "File/Open Recent/(none)", 0, [](MainWindow*) {}, FL_MENU_INACTIVE);
  add("File/Save", FL_CTRL + 's', [](MainWindow* m) { m->action_save(); });
  add("File/Save As...", FL_CTRL + FL_SHIFT + 's', [](MainWindow* m) { m->action_save_as(); });
  add("File/Export...", FL_CTRL + 'e', [](MainWindow* m) { m->action_export(); });
  add(
      "File/Screenshot...", FL_CTRL + 'p', [](MainWindow* m) { m->action_screenshot(); }, FL_MENU_DIVIDER);
  add("File/Quit", FL_CTRL + 'q', [](MainWindow* m) { m->action_quit(); });

  add("Edit/Undo", FL_CTRL + 'z', [](MainWindow* m) { m->action_undo(); });
  add("Edit/Redo", FL_CTRL + FL_SHIFT + 'z', [](MainWindow* m) { m->action_redo(); });
  add(
      "Edit/Redo (alternative)", FL_CTRL + 'y', [](MainWindow* m) { m->action_redo(); }, FL_MENU_DIVIDER);
  add(
      "Edit/Delete Selected", FL_Delete, [](MainWindow* m) { m->action_delete_selected(); }, FL_MENU_DIVIDER);
  add("Edit/Preferences...", FL_CTRL + ',', [](MainWindow* m) { m->action_preferences(); });

  const int radio = FL_MENU_RADIO;
  add(
      "Display/Wireframe", FL_F + 5, [](MainWindow* m) { m->action_shade(ShadeMode::Wire); },
      radio | (style_.mode == ShadeMode::Wire ? FL_MENU_VALUE : 0));
  add(
      "Display/Flat", FL_F + 6, [](MainWindow* m) { m->action_shade(ShadeMode::Flat); },
      radio | (style_.mode == ShadeMode::Flat ? FL_MENU_VALUE : 0));
  add(
      "Display/Smooth", FL_F + 7, [](MainWindow* m) { m->action_shade(ShadeMode::Smooth); },
      radio | (style_.mode == ShadeMode::Smooth ? FL_MENU_VALUE : 0));
  add(
      "Display/Textured", FL_F + 8, [](MainWindow* m) { m->action_shade(ShadeMode::Textured); },
      radio | FL_MENU_DIVIDER | (style_.mode == ShadeMode::Textured ? FL_MENU_VALUE : 0));
  const int tog = FL_MENU_TOGGLE;
  add(
      "Display/Show Edges", 0, [](MainWindow* m) { m->action_toggle("edges"); },
      tog | (style_.show_edges ? FL_MENU_VALUE : 0));
  add(
      "Display/Show Vertices", 0, [](MainWindow* m) { m->action_toggle("vertices"); },
      tog | (style_.show_vertices ? FL_MENU_VALUE : 0));
  add(
      "Display/Show Normals", 0, [](MainWindow* m) { m->action_toggle("normals"); },
      tog | (style_.show_normals ? FL_MENU_VALUE : 0));
  add(
      "Display/Show Face Centroids", 0, [](MainWindow* m) { m->action_toggle("centroids"); },
      tog | (style_.show_centroids ? FL_MENU_VALUE : 0));
  add(
      "Display/Show Axes", 0, [](MainWindow* m) { m->action_toggle("axes"); },
      tog | (style_.show_axes ? FL_MENU_VALUE : 0));
  add(
      "Display/Show Grid", 0, [](MainWindow* m) { m->action_toggle("grid"); },
      tog | (style_.show_grid ? FL_MENU_VALUE : 0));
  add(
      "Display/Show IDs", 0, [](MainWindow* m) { m->action_toggle("ids"); },
      tog | (style_.show_ids ? FL_MENU_VALUE : 0));
  add(
      "Display/ID Labels/Vertices", 0, [](MainWindow* m) { m->action_toggle("ids vertices"); },
      tog | (style_.show_vertex_ids ? FL_MENU_VALUE : 0));
  add(
      "Display/ID Labels/Edges", 0, [](MainWindow* m) { m->action_toggle("ids edges"); },
      tog | (style_.show_edge_ids ? FL_MENU_VALUE : 0));
  add(
      "Display/ID Labels/Faces", 0, [](MainWindow* m) { m->action_toggle("ids faces"); },
      tog | (style_.show_face_ids ? FL_MENU_VALUE : 0));
  add(
      "Display/ID Labels/With Prefixes (v3, e7, f1)", 0, [](MainWindow* m) { m->action_toggle("ids prefixes"); },
      tog | FL_MENU_DIVIDER | (style_.id_prefixes ? FL_MENU_VALUE : 0));
  add("Display/Texture Image...", 0, [](MainWindow* m) { m->action_texture_image(); });
  add(
      "Display/No Texture Image (checker)", 0, [](MainWindow* m) { m->action_clear_texture(); }, FL_MENU_DIVIDER);
  add(
      "Display/Back Faces/Always Drawn", 0, [](MainWindow* m) { m->action_cull(CullMode::Never); },
      radio | (style_.cull == CullMode::Never ? FL_MENU_VALUE : 0));
  add(
      "Display/Back Faces/Culled While Moving", 0, [](MainWindow* m) { m->action_cull(CullMode::WhileMoving); },
      radio | (style_.cull == CullMode::WhileMoving ? FL_MENU_VALUE : 0));
  add(
      "Display/Back Faces/Always Culled", 0, [](MainWindow* m) { m->action_cull(CullMode::Always); },
      radio | (style_.cull == CullMode::Always ? FL_MENU_VALUE : 0));
  add(
      "Display/Interactive Frames While Moving", 0, [](MainWindow* m) { m->action_toggle("interactive"); },
      tog | (view_->interactive_frames() ? FL_MENU_VALUE : 0));
  add(
      "Display/Edges While Moving", 0, [](MainWindow* m) { m->action_toggle("edges moving"); },
      tog | (style_.edges_while_moving ? FL_MENU_VALUE : 0));
  auto res = [this](float r) { return FL_MENU_RADIO | (style_.moving_resolution == r ? FL_MENU_VALUE : 0); };
  add(
      "Display/Resolution While Moving/Automatic", 0, [](MainWindow* m) { m->action_moving_resolution(0.0f); },
      res(0.0f));
  add(
      "Display/Resolution While Moving/Half", 0, [](MainWindow* m) { m->action_moving_resolution(0.5f); }, res(0.5f));
  add(
      "Display/Resolution While Moving/Full", 0, [](MainWindow* m) { m->action_moving_resolution(1.0f); },
      res(1.0f) | FL_MENU_DIVIDER);
  add("Display/Front View", '1', [](MainWindow* m) { m->action_view(ViewPreset::Front); });
  add("Display/Side View", '3', [](MainWindow* m) { m->action_view(ViewPreset::Right); });
  add("Display/Top View", '7', [](MainWindow* m) { m->action_view(ViewPreset::Top); });
  add(
      "Display/Perspective View", '5', [](MainWindow* m) { m->action_view(ViewPreset::Iso); }, FL_MENU_DIVIDER);
  add("Display/Frame Selection", 'f', [](MainWindow* m) { m->action_frame_selection(); });
  add("Display/Frame All", FL_Home, [](MainWindow* m) { m->action_reset_camera(); });

  add(
      "Selection/Mode/Faces", FL_CTRL + '1', [](MainWindow* m) { m->action_select_mode(SelectionMode::Faces); },
      radio | FL_MENU_VALUE);
  add(
      "Selection/Mode/Edges", FL_CTRL + '2', [](MainWindow* m) { m->action_select_mode(SelectionMode::Edges); }, radio);
  add(
      "Selection/Mode/Vertices", FL_CTRL + '3', [](MainWindow* m) { m->action_select_mode(SelectionMode::Vertices); },
      radio);
  add(
      "Selection/Mode/Corners", FL_CTRL + '4', [](MainWindow* m) { m->action_select_mode(SelectionMode::Corners); },
      radio);
  add("Selection/All", FL_CTRL + 'a', [](MainWindow* m) { m->action_select("all"); });
  add("Selection/None", FL_CTRL + FL_SHIFT + 'a', [](MainWindow* m) { m->action_select("none"); });
  add(
      "Selection/Inverse", FL_CTRL + 'i', [](MainWindow* m) { m->action_select("inverse"); }, FL_MENU_DIVIDER);
  add("Selection/Grow", FL_CTRL + '=', [](MainWindow* m) { m->action_select("grow"); });
  add("Selection/Shrink", FL_CTRL + '-', [](MainWindow* m) { m->action_select("shrink"); });
  add(
      "Selection/Connected", FL_CTRL + 'l', [](MainWindow* m) { m->action_select("connected"); }, FL_MENU_DIVIDER);
  add("Selection/Edge Loop", FL_ALT + 'l', [](MainWindow* m) { m->action_select("edge loop"); });
  add("Selection/Edge Ring", FL_ALT + 'r', [](MainWindow* m) { m->action_select("edge ring"); });
  add(
      "Selection/Face Loop", FL_ALT + 'f', [](MainWindow* m) { m->action_select("face loop"); }, FL_MENU_DIVIDER);
  add("Selection/Similar", FL_SHIFT + 'g', [](MainWindow* m) { m->action_select("similar"); });
  add("Selection/Checkerboard", 0, [](MainWindow* m) { m->action_select("checkerboard"); });

  // Tools and Remeshing, generated from the registry: one item per operator, in the
  // registry's order, under its category (and group).
  for (const auto& s : reg.all()) {
    if (s.creates_mesh) continue;
    std::string path = s.category == "Remeshing" ? "Remeshing/" : "Tools/" + menu_escape(s.category) + "/";
    if (!s.group.empty()) path += menu_escape(s.group) + "/";
    path += menu_escape(s.name);
    menu_->add(
        path.c_str(), tool_shortcut(s.name),
        [](Fl_Widget*, void* d) {
          const bool quick = Fl::event() == FL_SHORTCUT || Fl::event() == FL_KEYBOARD;
          g_main->action_tool(static_cast<const OperatorSpec*>(d), quick);
        },
        const_cast<OperatorSpec*>(&s));
  }
  add("Tools/Geometry (move, rotate, scale)", 't', [](MainWindow* m) { m->action_geometry_tool(); });
  add("Tools/Tool by Name...", FL_F + 3, [](MainWindow* m) { m->action_tool_by_name(); });
  add("Help/Shortcuts", FL_F + 1, [](MainWindow* m) { m->action_shortcuts(); });
  add("Help/About TopMod", 0, [](MainWindow* m) { m->action_about(); });
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  int idx = menu_->find_index("File/Open Recent");
  if (idx < 0) return;
  // Remove the old entries, then add one per recent file.
  while (true) {
    const Fl_Menu_Item* sub = menu_->menu() + idx + 1;
    if (!sub->label()) break;
    menu_->remove(idx + 1);
  }
  if (recent_.empty()) {
    menu_->add("File/Open Recent/(none)", 0, nullptr, nullptr, FL_MENU_INACTIVE);
    return;
  }
  for (size_t ix = 0; ix < recent_.size(); ++ix)
    menu_->add(("File/Open Recent/" + menu_escape(recent_[ix])).c_str(), 0,
               [](Fl_Widget*, void* d) { g_main->action_open_recent(int(reinterpret_cast<intptr_t>(d))); },
               reinterpret_cast<void*>(intptr_t(ix)));
}

// ---- files -----------------------------------------------------------------------------------

bool MainWindow::open_file(const std::string& path) {
  cancel_tool();
  if (path.empty()) {
    // The bundled mesh: the project's cube when installed beside us, else the primitive.
    doc_.reset(make_cube());
    set_message("new cube");
  } else {
    try {
      auto warnings = doc_.open(path);
      update_recent(path);
      std::string note = warnings.empty() ? "" : " (" + warnings.front() + ")";
      // Textured mode shows the image of the file's material, when it has one.
      style_.texture.reset();
      texture_path_.clear();
      if (const std::string lib = mtllib_of(path); !lib.empty()) {
        MeshTexture t = load_mesh_texture(doc_.mesh(), path, lib);
        style_.texture = t.image;
        if (t.image) texture_path_ = t.image_path;
        if (!t.message.empty()) note += "; " + t.message;
      }
      view_->set_style(style_);
      set_message("opened " + path + note);
      if (trace())
        std::fprintf(stderr, "opened %s V=%zu E=%zu F=%zu\n", path.c_str(), doc_.mesh().num_vertices(),
                     doc_.mesh().num_edges(), doc_.mesh().num_faces());
    } catch (const Error& e) {
      set_message(e.what(), true);
      std::fprintf(stderr, "topmod: %s\n", e.what());
      return false;
    }
  }
  view_->camera().set_preset(ViewPreset::Iso);
  view_->camera().orthographic = false;
  refresh_view(true);
  view_->frame_all();
  return true;
}

void MainWindow::new_from_primitive(const OperatorSpec& spec) {
  if (!confirm_discard()) return;
  try {
    Mesh m;
    run_operator(spec, m, parse_params(spec, m, {}));
    cancel_tool();
    doc_.reset(std::move(m));
    set_message("new " + spec.name);
    refresh_view(true);
    view_->frame_all();
  } catch (const Error& e) {
    set_message(e.what(), true);
  }
}

void MainWindow::action_open() {
  if (!confirm_discard()) return;
  const std::string f = ask_path("Open a mesh", doc_.file_name(), "Meshes (*.{obj,off,dlfl})\tAll files (*)", false);
  if (!f.empty()) open_file(f);
}

void MainWindow::action_open_recent(int ix) {
  if (ix < 0 || size_t(ix) >= recent_.size() || !confirm_discard()) return;
  open_file(recent_[size_t(ix)]);
}

bool MainWindow::action_save() {
  if (doc_.file_name().empty()) return action_save_as();
  try {
    doc_.save();
    Document::remove_recovery(recovery_path());
    set_message("saved " + doc_.file_name());
    if (trace()) std::fprintf(stderr, "saved %s\n", doc_.file_name().c_str());
    return true;
  } catch (const Error& e) {
    set_message(e.what(), true);
    fl_alert("%s", e.what());
    return false;
  }
}

bool MainWindow::action_save_as() {
  std::string path =
      ask_path("Save As (.obj, .off or .dlfl)", doc_.file_name().empty() ? "untitled.dlfl" : doc_.file_name(),
               "Meshes (*.{obj,off,dlfl})", true);
  if (path.empty()) return false;
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) path += ".dlfl";
  if (path != doc_.file_name() && fl_filename_isdir(path.c_str())) {
    set_message(path + " is a directory", true);
    return false;
  }
  std::FILE* existing = path != doc_.file_name() ? std::fopen(path.c_str(), "r") : nullptr;
  if (existing) {
    std::fclose(existing);
    fl_message_title("Replace file");
    if (fl_choice("%s already exists.\nReplace it?", "Cancel", "Replace", nullptr, path.c_str()) != 1) return false;
  }
  try {
    doc_.save(path);
    update_recent(path);
    Document::remove_recovery(recovery_path());
    set_message("saved " + path);
    if (trace()) std::fprintf(stderr, "saved %s\n", path.c_str());
    return true;
  } catch (const Error& e) {
    set_message(e.what(), true);
    fl_alert("%s", e.what());
    return false;
  }
}

void MainWindow::action_export() {
  const std::string f = ask_path("Export (the extension chooses the format)", "export.obj", "*", true);
  if (f.empty()) return;
  try {
    auto w = write_mesh(f, doc_.mesh());
    set_message(std::string("exported ") + f + (w.empty() ? "" : " (" + w.front() + ")"));
  } catch (const Error& e) {
    set_message(e.what(), true);
  }
}

void MainWindow::action_screenshot() {
  const std::string f = ask_path("Screenshot (PNG)", "screenshot.png", "*.png", true);
  if (f.empty()) return;
  try {
    write_png(f, view_->screenshot());
    set_message(std::string("wrote ") + f);
  } catch (const Error& e) {
    set_message(e.what(), true);
  }
}

void MainWindow::action_quit() {
  if (!confirm_discard()) return;
  Document::remove_recovery(recovery_path());
  save_preferences();
  hide();
}

bool MainWindow::confirm_discard() {
  if (!doc_.dirty()) return true;
  const int r = fl_choice("The mesh has unsaved changes.", "Cancel", "Save", "Discard");
  if (r == 0) return false;
  if (r == 1) return action_save();
  return true;
}

void MainWindow::update_recent(const std::string& path) {
  std::erase(recent_, path);
  recent_.insert(recent_.begin(), path);
  if (recent_.size() > 8) recent_.resize(8);
  rebuild_recent_menu();
  save_preferences();
}

// ---- edit -------------------------------------------------------------------------------------

void MainWindow::action_undo() { travel_history(false); }

void MainWindow::action_redo() { travel_history(true); }

void MainWindow::travel_history(bool forward) {
  cancel_tool();
  const std::string label = forward ? doc_.redo_label() : doc_.undo_label();
  const bool done = forward ? doc_.redo() : doc_.undo();
  if (done)
    set_message((forward ? "redid " : "undid ") + label);
  else
    set_message(forward ? "nothing to redo" : "nothing to undo");
  if (trace()) std::fprintf(stderr, "%s %s\n", forward ? "redo" : "undo", label.c_str());
  refresh_view(true);
}

void MainWindow::action_delete_selected() {
  cancel_tool();
  const Selection& s = doc_.selection();
  Mesh m = doc_.mesh();
  try {
    size_t n = 0;
    if (s.mode == SelectionMode::Edges) {
      for (EdgeId e : s.edges)
        if (m.is_alive(e)) m.delete_edge(e), ++n;
    } else if (s.mode == SelectionMode::Vertices) {
      for (VertexId v : s.vertices) {
        if (!m.is_alive(v)) continue;
        if (!m.is_point_sphere(v))
          throw InvalidInput("vertex slot " + std::to_string(v.idx) + " still has edges: delete them first");
        m.delete_vertex(v), ++n;
      }
    } else {
      throw InvalidInput("select edges (or isolated vertices) to delete");
    }
    if (n == 0) throw InvalidInput("nothing selected to delete");
    Selection empty;
    empty.mode = s.mode;
    doc_.commit("delete", std::move(m), empty);
    set_message("deleted " + std::to_string(n));
  } catch (const Error& e) {
    set_message(e.what(), true);
  }
  refresh_view(true);
}

// ---- display -----------------------------------------------------------------------------------

void MainWindow::action_shade(ShadeMode m) {
  style_.mode = m;
  view_->set_style(style_);
  save_preferences();
}

void MainWindow::action_toggle(const char* what) {
  const std::string w = what;
  if (w == "interactive") {
    view_->set_interactive_frames(!view_->interactive_frames());
    save_preferences();
    return;
  }
  bool* flag = w == "edges"          ? &style_.show_edges
               : w == "vertices"     ? &style_.show_vertices
               : w == "normals"      ? &style_.show_normals
               : w == "centroids"    ? &style_.show_centroids
               : w == "axes"         ? &style_.show_axes
               : w == "ids"          ? &style_.show_ids
               : w == "ids vertices" ? &style_.show_vertex_ids
               : w == "ids edges"    ? &style_.show_edge_ids
               : w == "ids faces"    ? &style_.show_face_ids
               : w == "ids prefixes" ? &style_.id_prefixes
               : w == "edges moving" ? &style_.edges_while_moving
                                     : &style_.show_grid;
  *flag = !*flag;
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
  const Selection& s = doc_.selection();
  Bounds b;
  auto add = [&](VertexId v) {
    const Vec3& p = m.position(v);
    b.add({p.x, p.y, p.z});
  };
  for (FaceId f : s.faces)
    for (CornerId c : m.face_corners(f)) add(m.vertex(c));
  for (EdgeId e : s.edges) add(m.edge_vertex(e, 0)), add(m.edge_vertex(e, 1));
  for (VertexId v : s.vertices) add(v);
  for (CornerId c : s.corners) add(m.vertex(c));
  if (b.empty())
    b = mesh_bounds(m);
  else if (b.radius() < 1e-9)
    b.add(b.min + glm::dvec3(0.1));
  view_->frame(b);
}

void MainWindow::action_reset_camera() { view_->frame_all(); }

// ---- selection -----------------------------------------------------------------------------------

void MainWindow::action_select_mode(SelectionMode m) {
  if (tool_ && tool_picks(*tool_).count > 0 && tool_picks(*tool_).mode != m) cancel_tool();
  doc_.set_selection_mode(m);
  const char* names[] = {"Selection/Mode/Faces", "Selection/Mode/Edges", "Selection/Mode/Vertices",
                         "Selection/Mode/Corners"};
  const Fl_Menu_Item* it = menu_->find_item(names[int(m)]);
  if (it) const_cast<Fl_Menu_Item*>(it)->setonly();
  refresh_view(false);
}

void MainWindow::action_select(const std::string& what) {
  const Mesh& m = doc_.mesh();
  const Selection& s = doc_.selection();
  Selection r;
  if (what == "all")
    r = select_all(m, s);
  else if (what == "none")
    r = select_none(s);
  else if (what == "inverse")
    r = select_inverse(m, s);
  else if (what == "grow")
    r = select_grow(m, s);
  else if (what == "shrink")
    r = select_shrink(m, s);
  else if (what == "connected")
    r = select_connected(m, s);
  else if (what == "edge loop")
    r = select_edge_loop(m, s);
  else if (what == "edge ring")
    r = select_edge_ring(m, s);
  else if (what == "face loop")
    r = select_face_loop(m, s);
  else if (what == "similar")
    r = select_similar(m, s);
  else
    r = select_checkerboard(m, s);
  if (r.mode != s.mode) action_select_mode(r.mode);
  doc_.set_selection(r);
  set_message(what + ": " + std::to_string(doc_.selection().size()) + " selected");
  if (tool_) update_preview();
  refresh_view(false);
}

void MainWindow::handle_click(const PickHit& hit_in, bool shift) {
  PickHit h = hit_in;
  if (preview_ && !drag_vertices_.empty()) return;
  if (preview_) {
    // Picks refer to the document's mesh, not to a preview of a change to it.
    preview_.reset();
    refresh_view(true);
    h = view_->pick(Fl::event_x() - view_->x(), Fl::event_y() - view_->y());
  }
  Selection s = doc_.selection();
  const ToolPicks tp = tool_ ? tool_picks(*tool_) : ToolPicks{};
  const bool picking = tool_ && tp.count > 0;
  if (!h.hit) {
    if (!shift && !picking) s = select_none(s);
  } else {
    auto apply = [&](auto id) {
      if (picking) {
        s.add(id);
      } else if (shift) {
        s.toggle(id);
      } else {
        const SelectionMode mode = s.mode;
        s = Selection{};
        s.mode = mode;
        s.add(id);
      }
    };
    switch (s.mode) {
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
  doc_.set_selection(s);
  if (trace() && h.hit)
    std::fprintf(stderr, "pick face=%u corner=%u vertex=%u edge=%u selected=%zu\n", h.face.idx, h.corner.idx,
                 h.vertex.idx, h.edge.idx, s.size());
  if (tool_) update_preview();
  if (tool_) {
    // A pick tool whose picks are complete and that has nothing else to set applies at once.
    bool other_params = false;
    for (const auto& p : tool_->params)
      if (p.type != ParamType::Corner && p.type != ParamType::Face && p.type != ParamType::Edge &&
          p.type != ParamType::Vertex)
        other_params = true;
    if (picking && picks_complete() && !other_params && preview_) apply_tool();
  }
  refresh_view(false);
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
  if (preview_) return;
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
    return;
  }
  doc_.set_selection(s);
  set_message(std::to_string(s.size()) + " selected");
  if (tool_) update_preview();
  refresh_view(false);
}

Highlight MainWindow::highlight() const {
  Highlight h;
  const Selection& s = preview_ ? preview_selection_ : doc_.selection();
  h.faces = s.faces;
  h.edges = s.edges;
  h.vertices = s.vertices;
  h.corners = s.corners;
  if (hover_.hit && !preview_) {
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

// ---- tools ----------------------------------------------------------------------------------------

void MainWindow::action_tool(const OperatorSpec* spec, bool quick, const std::map<std::string, std::string>& values) {
  if (!spec) return;
  cancel_tool();
  open_panel(spec);
  for (const auto& [k, v] : values) {
    if (!set_panel_value(k, v)) {
      set_message(spec->name + ": no parameter '" + k + "' that the panel sets (see its tooltips)", true);
      quick = false;
    }
  }
  const ToolPicks tp = tool_picks(*spec);
  if (tp.count > 0 && doc_.selection().mode != tp.mode) {
    action_select_mode(tp.mode);
  } else if (tp.count > 0) {
    // Start the picks afresh.
    doc_.set_selection(select_none(doc_.selection()));
  }
  update_preview();
  if (quick && tp.count == 0 && preview_) apply_tool();
  refresh_view(false);
}

void MainWindow::action_geometry_tool() { action_tool(geometry_spec_.get(), false); }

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
  auto [name, values] = split_op_argument(text);
  const OperatorSpec* spec = operator_registry().find(name);
  if (!spec || spec->creates_mesh) {
    set_message("no tool named '" + name + "'", true);
    return;
  }
  action_tool(spec, false, values);
}

bool MainWindow::set_panel_value(const std::string& name, const std::string& text) {
  for (ParamWidget& pw : widgets_) {
    const ParamSpec& p = *pw.spec;
    if (p.name != name) continue;
    switch (p.type) {
      case ParamType::Int:
      case ParamType::Double: {
        auto* v = static_cast<Fl_Valuator*>(pw.widget);
        v->value(v->clamp(std::atof(text.c_str())));
        return true;
      }
      case ParamType::Bool:
        static_cast<Fl_Check_Button*>(pw.widget)->value(text == "true" || text == "1" || text == "yes");
        return true;
      case ParamType::Choice:
        for (size_t ix = 0; ix < p.choices.size(); ++ix)
          if (p.choices[ix] == text) static_cast<Fl_Choice*>(pw.widget)->value(int(ix));
        return true;
      case ParamType::String:
        static_cast<Fl_Input*>(pw.widget)->value(text.c_str());
        return true;
      case ParamType::Vec3: {
        double d[3] = {0, 0, 0};
        const int n = std::sscanf(text.c_str(), "%lf;%lf;%lf", &d[0], &d[1], &d[2]);
        if (n == 1) d[1] = d[2] = d[0];
        static_cast<Fl_Value_Input*>(pw.widget)->value(d[0]);
        static_cast<Fl_Value_Input*>(pw.extra[0])->value(d[1]);
        static_cast<Fl_Value_Input*>(pw.extra[1])->value(d[2]);
        return true;
      }
      default:
        return false;  // elements come from the picks
    }
  }
  return false;
}

void MainWindow::open_panel(const OperatorSpec* spec) {
  tool_ = spec;
  widgets_.clear();
  labels_.clear();
  panel_scroll_->clear();
  panel_title_text_ = spec->name + "\n" + spec->description;
  panel_title_->label(panel_title_text_.c_str());
  panel_scroll_->begin();
  const int x = panel_scroll_->x() + 10, w = panel_scroll_->w() - 30;
  int y = panel_scroll_->y() + 20;
  const bool big = doc_.mesh().num_faces() > 50000;
  auto keep = [this](std::string s) {
    labels_.push_back(std::make_unique<std::string>(std::move(s)));
    return labels_.back()->c_str();
  };
  for (const ParamSpec& p : spec->params) {
    std::ostringstream tip;
    tip << p.description;
    if ((p.type == ParamType::Int || p.type == ParamType::Double) && p.min > -1e299)
      tip << " (" << p.min << " .. " << p.max << ")";
    if (!p.default_value.empty()) tip << ", default " << p.default_value;
    const char* tooltip = keep(tip.str());
    const char* label = keep(p.type == ParamType::Corner ? p.face_key + "/" + p.name : p.name);
    ParamWidget pw{&p, nullptr};
    const double lo = p.min, hi = p.max;
    const bool finite = lo > -1e299 && hi < 1e299;
    switch (p.type) {
      case ParamType::Int:
      case ParamType::Double: {
        Fl_Valuator* v;
        if (finite) {
          auto* s = new Fl_Value_Slider(x, y, w, 22, label);
          s->type(FL_HOR_NICE_SLIDER);
          s->bounds(lo, hi);
          v = s;
        } else {
          v = new Fl_Value_Input(x, y, w, 22, label);
        }
        v->step(p.type == ParamType::Int ? 1.0 : (finite ? (hi - lo) / 1000.0 : 0.001));
        v->value(p.default_value.empty() ? (finite ? lo : 0.0) : std::atof(p.default_value.c_str()));
        pw.widget = v;
        break;
      }
      case ParamType::Bool: {
        auto* b = new Fl_Check_Button(x, y, w, 22, label);
        b->value(p.default_value == "true" || p.default_value == "1");
        pw.widget = b;
        break;
      }
      case ParamType::Choice: {
        auto* c = new Fl_Choice(x, y, w, 22, label);
        for (const auto& ch : p.choices) c->add(menu_escape(ch).c_str());
        for (size_t ix = 0; ix < p.choices.size(); ++ix)
          if (p.choices[ix] == p.default_value) c->value(int(ix));
        if (c->value() < 0 && !p.choices.empty()) c->value(0);
        pw.widget = c;
        break;
      }
      case ParamType::String: {
        auto* in = new Fl_Input(x, y, w, 22, label);
        in->value(p.default_value.c_str());
        pw.widget = in;
        break;
      }
      case ParamType::Vec3: {
        double d[3] = {0, 0, 0};
        std::sscanf(p.default_value.c_str(), "%lf;%lf;%lf", &d[0], &d[1], &d[2]);
        if (p.default_value.find(';') == std::string::npos) d[1] = d[2] = d[0];
        const int cw = (w - 10) / 3;
        Fl_Value_Input* in[3];
        for (int k = 0; k < 3; ++k) {
          in[k] = new Fl_Value_Input(x + k * (cw + 5), y, cw, 22, k == 0 ? label : nullptr);
          in[k]->value(d[k]);
          in[k]->step(0.01);
          in[k]->tooltip(tooltip);
          in[k]->when(FL_WHEN_CHANGED | FL_WHEN_ENTER_KEY);
          in[k]->callback(panel_changed_cb);
        }
        pw.widget = in[0];
        pw.extra[0] = in[1];
        pw.extra[1] = in[2];
        break;
      }
      default: {
        // Element parameters come from picks and the selection.
        auto* b = new Fl_Box(x, y, w, 22, label);
        b->box(FL_BORDER_BOX);
        b->labelsize(12);
        pw.widget = b;
        break;
      }
    }
    pw.widget->align(FL_ALIGN_TOP_LEFT);
    pw.widget->tooltip(tooltip);
    if (p.type != ParamType::Vec3 && p.type < ParamType::Face) {
      pw.widget->when(big ? FL_WHEN_RELEASE : FL_WHEN_CHANGED);
      pw.widget->callback(panel_changed_cb);
    }
    widgets_.push_back(pw);
    y += 44;
  }
  if (spec->params.empty()) {
    auto* b = new Fl_Box(x, y, w, 22, "(no parameters)");
    b->align(FL_ALIGN_INSIDE | FL_ALIGN_LEFT);
  }
  panel_scroll_->end();
  apply_->activate();
  close_->activate();
  panel_->redraw();
}

void MainWindow::close_panel() {
  tool_ = nullptr;
  widgets_.clear();
  panel_scroll_->clear();
  panel_title_text_ = "No tool.\nChoose one in the Tools or Remeshing menu.";
  panel_title_->label(panel_title_text_.c_str());
  apply_->deactivate();
  close_->deactivate();
  panel_->redraw();
}

void MainWindow::panel_changed_cb(Fl_Widget*, void*) {
  if (g_main) {
    g_main->update_preview();
    g_main->refresh_view(false);
  }
}

std::map<std::string, std::string> MainWindow::panel_values() const {
  std::map<std::string, std::string> out;
  char buf[64];
  for (const ParamWidget& pw : widgets_) {
    const ParamSpec& p = *pw.spec;
    switch (p.type) {
      case ParamType::Int:
        out[p.name] = std::to_string(long(std::lround(static_cast<Fl_Valuator*>(pw.widget)->value())));
        break;
      case ParamType::Double:
        std::snprintf(buf, sizeof buf, "%.12g", static_cast<Fl_Valuator*>(pw.widget)->value());
        out[p.name] = buf;
        break;
      case ParamType::Bool:
        out[p.name] = static_cast<Fl_Check_Button*>(pw.widget)->value() ? "true" : "false";
        break;
      case ParamType::Choice: {
        auto* c = static_cast<Fl_Choice*>(pw.widget);
        if (c->value() >= 0) out[p.name] = p.choices[size_t(c->value())];
        break;
      }
      case ParamType::String:
        out[p.name] = static_cast<Fl_Input*>(pw.widget)->value();
        break;
      case ParamType::Vec3:
        std::snprintf(buf, sizeof buf, "%.10g;%.10g;%.10g", static_cast<Fl_Value_Input*>(pw.widget)->value(),
                      static_cast<Fl_Value_Input*>(pw.extra[0])->value(),
                      static_cast<Fl_Value_Input*>(pw.extra[1])->value());
        out[p.name] = buf;
        break;
      default:
        break;
    }
  }
  return out;
}

bool MainWindow::picks_complete() const {
  if (!tool_) return false;
  const ToolPicks tp = tool_picks(*tool_);
  const Selection& s = doc_.selection();
  if (tp.count == 0) return true;
  switch (tp.mode) {
    case SelectionMode::Corners:
      return int(s.corners.size()) >= tp.count;
    case SelectionMode::Faces:
      return int(s.faces.size()) >= tp.count;
    case SelectionMode::Edges:
      return int(s.edges.size()) >= tp.count;
    case SelectionMode::Vertices:
      return int(s.vertices.size()) >= tp.count;
  }
  return false;
}

OperatorContext MainWindow::progress_context() {
  cancel_requested_ = false;
  progress_shown_ = false;
  running_ = true;
  progress_started_ = now_seconds();
  OperatorContext ctx;
  ctx.progress = [this](double f) {
    if (!progress_shown_ && now_seconds() - progress_started_ >= progress_delay()) {
      progress_shown_ = true;
      if (trace()) std::fprintf(stderr, "progress shown at %.3f\n", f);
      progress_->show();
      cancel_->show();
      menu_->deactivate();
      view_->deactivate();
      panel_->deactivate();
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

void MainWindow::end_progress() {
  running_ = false;
  if (!progress_shown_) return;
  progress_->hide();
  cancel_->hide();
  menu_->activate();
  view_->activate();
  panel_->activate();
  progress_shown_ = false;
}

void MainWindow::update_preview() {
  preview_.reset();
  preview_error_.clear();
  if (!tool_) return;
  // Describe the picks in the element boxes.
  const Selection& sel = doc_.selection();
  for (ParamWidget& pw : widgets_) {
    if (pw.spec->type < ParamType::Face) continue;
    std::string text = "from the selection: " + std::to_string(sel.size()) + " " + selection_mode_name(sel.mode);
    labels_.push_back(std::make_unique<std::string>(text));
    pw.widget->copy_label(
        (pw.spec->type == ParamType::Corner ? pw.spec->face_key + "/" + pw.spec->name : pw.spec->name).c_str());
    pw.widget->copy_tooltip(text.c_str());
  }
  if (!picks_complete()) return;
  const Mesh& m = doc_.mesh();
  Selection s = doc_.selection();
  if (tool_ == geometry_spec_.get()) {
    // The geometry tool moves the vertices of whatever is selected.
    Selection v;
    v.mode = SelectionMode::Vertices;
    for (FaceId f : s.faces)
      for (CornerId c : m.face_corners(f)) v.add(m.vertex(c));
    for (EdgeId e : s.edges) v.add(m.edge_vertex(e, 0)), v.add(m.edge_vertex(e, 1));
    for (VertexId x : s.vertices) v.add(x);
    for (CornerId c : s.corners) v.add(m.vertex(c));
    s = v;
  }
  std::map<std::string, std::string> args = selection_arguments(*tool_, m, s);
  for (const auto& [k, v] : panel_values()) args[k] = v;
  try {
    ParamValues values = parse_params(*tool_, m, args);
    Mesh work = m;
    OperatorContext ctx = progress_context();
    OperatorResult r = run_operator(*tool_, work, values, ctx);
    end_progress();
    preview_selection_ = selection_from_result(work, r, doc_.selection().mode);
    if (tool_ == geometry_spec_.get()) preview_selection_ = doc_.selection();
    preview_ = std::move(work);
    if (trace())
      std::fprintf(stderr, "preview %s V=%zu E=%zu F=%zu\n", tool_->name.c_str(), preview_->num_vertices(),
                   preview_->num_edges(), preview_->num_faces());
    if (!r.message.empty()) set_message(r.message);
  } catch (const Cancelled& e) {
    // The mesh is as it was (the work was on a copy); the panel stays for another try.
    end_progress();
    preview_error_ = e.what();
    set_message("cancelled: no change (Apply runs it again, Esc closes the tool)");
    if (trace()) std::fprintf(stderr, "cancelled %s\n", tool_->name.c_str());
  } catch (const Error& e) {
    end_progress();
    preview_error_ = e.what();
    set_message(e.what(), true);
  }
}

void MainWindow::apply_tool() {
  if (!tool_) return;
  if (!preview_) update_preview();
  if (!preview_) {
    if (!preview_error_.empty())
      set_message(preview_error_, true);
    else
      set_message(tool_->name + ": pick " + std::string(selection_mode_name(tool_picks(*tool_).mode)) + " first", true);
    refresh_view(false);
    return;
  }
  const std::string name = tool_->name;
  doc_.commit(name, std::move(*preview_), preview_selection_);
  preview_.reset();
  const MeshStats st = compute_stats(doc_.mesh());
  set_message(name + " applied: V " + std::to_string(st.vertices) + ", E " + std::to_string(st.edges) + ", F " +
              std::to_string(st.faces));
  if (trace()) std::fprintf(stderr, "applied %s V=%zu E=%zu F=%zu\n", name.c_str(), st.vertices, st.edges, st.faces);
  const ToolPicks tp = tool_picks(*tool_);
  if (tp.count > 0) {
    // Pick tools stay active for the next picks.
    doc_.set_selection(select_none(doc_.selection()));
  } else {
    close_panel();
  }
  refresh_view(true);
}

void MainWindow::cancel_tool() {
  if (!tool_ && !preview_) return;
  preview_.reset();
  close_panel();
  refresh_view(true);
}

// ---- view and status ---------------------------------------------------------------------------

void MainWindow::refresh_view(bool mesh_changed) {
  view_->show_mesh(preview_ ? &*preview_ : &doc_.mesh(), mesh_changed);
  view_->set_highlight(highlight());
  update_status();
}

void MainWindow::set_message(const std::string& m, bool error) {
  message_ = m;
  message_is_error_ = error;
  update_status();
}

void MainWindow::update_status() {
  const Mesh& m = preview_ ? *preview_ : doc_.mesh();
  const MeshStats st = compute_stats(m);
  std::ostringstream o;
  o << "Mode: " << selection_mode_name(doc_.selection().mode);
  if (tool_) {
    o << "  |  Tool: " << tool_->name;
    const ToolPicks tp = tool_picks(*tool_);
    const Selection& s = doc_.selection();
    const size_t have = tp.mode == SelectionMode::Corners ? s.corners.size()
                        : tp.mode == SelectionMode::Faces ? s.faces.size()
                        : tp.mode == SelectionMode::Edges ? s.edges.size()
                                                          : s.vertices.size();
    std::string kind = selection_mode_name(tp.mode);
    kind.pop_back();  // singular
    if (kind == "vertice") kind = "vertex";
    if (tp.count > 0 && int(have) < tp.count)
      o << ", pick " << kind << " " << have + 1 << " of " << tp.count;
    else if (preview_)
      o << " (preview: Apply or Esc)";
  }
  o << "  |  V " << st.vertices << "  E " << st.edges << "  F " << st.faces << "  |  components " << st.components
    << ", genus " << st.genus;
  if (doc_.dirty()) o << "  |  modified";
  if (!message_.empty()) o << "  |  " << (message_is_error_ ? "error: " : "") << message_;
  status_text_ = o.str();
  status_->label(status_text_.c_str());
  status_->labelcolor(message_is_error_ ? FL_DARK_RED : FL_FOREGROUND_COLOR);
  status_->redraw();
  std::string title = "TopMod - " + (doc_.file_name().empty() ? std::string("untitled") : doc_.file_name()) +
                      (doc_.dirty() ? " *" : "");
  copy_label(title.c_str());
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
    if (tool_ || preview_) {
      cancel_tool();
      set_message("cancelled");
    } else {
      doc_.set_selection(select_none(doc_.selection()));
      refresh_view(false);
    }
    return 1;
  }
  if (event == FL_SHORTCUT && (Fl::event_key() == FL_Enter || Fl::event_key() == FL_KP_Enter) && tool_) {
    apply_tool();
    return 1;
  }
  return Fl_Double_Window::handle(event);
}

// ---- preferences, autosave -------------------------------------------------------------------

namespace {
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

void MainWindow::load_preferences() {
  Fl_Preferences& p = prefs();
  int mode = int(ShadeMode::Flat), undo = int(doc_.history_limits().max_steps);
  p.get("camera_preset", camera_preset_, 0);
  camera_preset_ = std::clamp(camera_preset_, 0, 1);
  p.get("shade_mode", mode, mode);
  p.get("autosave_minutes", autosave_minutes_, 3);
  p.get("undo_limit", undo, undo);
  get_color(p, "face_color", style_.face_color);
  get_color(p, "background", style_.background);
  get_color(p, "edge_color", style_.edge_color);
  get_color(p, "selected_color", style_.selected_color);
  style_.mode = ShadeMode(std::clamp(mode, 0, 3));
  auto get_flag = [&p](const char* key, bool& flag) {
    int v = flag;
    p.get(key, v, v);
    flag = v != 0;
  };
  get_flag("show_edges", style_.show_edges);
  get_flag("show_vertices", style_.show_vertices);
  get_flag("show_normals", style_.show_normals);
  get_flag("show_centroids", style_.show_centroids);
  get_flag("show_axes", style_.show_axes);
  get_flag("show_grid", style_.show_grid);
  get_flag("show_ids", style_.show_ids);
  get_flag("show_vertex_ids", style_.show_vertex_ids);
  get_flag("show_edge_ids", style_.show_edge_ids);
  get_flag("show_face_ids", style_.show_face_ids);
  get_flag("id_prefixes", style_.id_prefixes);
  get_flag("edges_while_moving", style_.edges_while_moving);
  int cull = int(style_.cull), interactive = 1;
  p.get("cull", cull, cull);
  float moving_resolution = style_.moving_resolution;
  p.get("moving_resolution", moving_resolution, moving_resolution);
  style_.moving_resolution = moving_resolution == 0.5f || moving_resolution == 1.0f ? moving_resolution : 0.0f;
  p.get("interactive_frames", interactive, 1);
  style_.cull = CullMode(std::clamp(cull, 0, 2));
  view_->set_interactive_frames(interactive != 0);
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
    std::fprintf(stderr, "preferences camera_preset=%d undo_limit=%zu autosave_minutes=%d shade_mode=%d\n",
                 camera_preset_, doc_.history_limits().max_steps, autosave_minutes_, int(style_.mode));
}

void MainWindow::save_preferences() {
  Fl_Preferences& p = prefs();
  p.set("camera_preset", camera_preset_);
  p.set("shade_mode", int(style_.mode));
  p.set("autosave_minutes", autosave_minutes_);
  p.set("undo_limit", int(doc_.history_limits().max_steps));
  set_color(p, "face_color", style_.face_color);
  set_color(p, "background", style_.background);
  set_color(p, "edge_color", style_.edge_color);
  set_color(p, "selected_color", style_.selected_color);
  p.set("show_edges", int(style_.show_edges));
  p.set("show_vertices", int(style_.show_vertices));
  p.set("show_normals", int(style_.show_normals));
  p.set("show_centroids", int(style_.show_centroids));
  p.set("show_axes", int(style_.show_axes));
  p.set("show_grid", int(style_.show_grid));
  p.set("show_ids", int(style_.show_ids));
  p.set("show_vertex_ids", int(style_.show_vertex_ids));
  p.set("show_edge_ids", int(style_.show_edge_ids));
  p.set("show_face_ids", int(style_.show_face_ids));
  p.set("id_prefixes", int(style_.id_prefixes));
  p.set("edges_while_moving", int(style_.edges_while_moving));
  p.set("cull", int(style_.cull));
  p.set("moving_resolution", style_.moving_resolution);
  p.set("interactive_frames", int(view_->interactive_frames()));
  for (int ix = 0; ix < 8; ++ix)
    p.set(("recent" + std::to_string(ix)).c_str(), size_t(ix) < recent_.size() ? recent_[size_t(ix)].c_str() : "");
  p.flush();
}

std::string MainWindow::recovery_path() const {
  char dir[2048] = {0};
  prefs().getUserdataPath(dir, sizeof dir);
  return std::string(dir) + "recovery.dlfl";
}

void MainWindow::offer_recovery() {
  const std::string rec = recovery_path();
  std::FILE* f = std::fopen(rec.c_str(), "r");
  if (!f) return;
  std::fclose(f);
  if (trace()) std::fprintf(stderr, "recovery offered %s\n", rec.c_str());
  fl_message_title("Restore unsaved work");
  if (fl_choice("A previous session ended without saving.\nRestore its work?", "Discard", "Restore", nullptr) == 1) {
    try {
      cancel_tool();
      doc_.restore_recovery(rec);
      set_message("restored the unsaved work of the previous session");
      if (trace())
        std::fprintf(stderr, "restored V=%zu E=%zu F=%zu file=%s\n", doc_.mesh().num_vertices(),
                     doc_.mesh().num_edges(), doc_.mesh().num_faces(), doc_.file_name().c_str());
      refresh_view(true);
      view_->frame_all();
    } catch (const Error& e) {
      fl_alert("The recovery file cannot be read: %s", e.what());
    }
  }
  Document::remove_recovery(rec);
}

double MainWindow::autosave_interval() const {
  // TOPMOD_AUTOSAVE_SECONDS overrides the preference (tests, or a user who wants seconds).
  if (const char* e = std::getenv("TOPMOD_AUTOSAVE_SECONDS")) {
    char* end = nullptr;
    const double v = std::strtod(e, &end);
    if (end != e && v > 0) return v;
  }
  return autosave_minutes_ * 60.0;
}

void MainWindow::schedule_autosave() {
  Fl::remove_timeout(autosave_cb, this);
  const double seconds = autosave_interval();
  if (seconds > 0) Fl::add_timeout(seconds, autosave_cb, this);
}

void MainWindow::autosave_cb(void* d) {
  auto* w = static_cast<MainWindow*>(d);
  if (w->doc_.dirty() && w->doc_.revision() != w->autosaved_revision_) {
    try {
      w->doc_.write_recovery(w->recovery_path());
      w->autosaved_revision_ = w->doc_.revision();
      if (trace())
        std::fprintf(stderr, "autosaved %s V=%zu E=%zu F=%zu\n", w->recovery_path().c_str(),
                     w->doc_.mesh().num_vertices(), w->doc_.mesh().num_edges(), w->doc_.mesh().num_faces());
    } catch (const Error& e) {
      w->set_message(std::string("autosave failed: ") + e.what(), true);
    }
  }
  w->schedule_autosave();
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
  view_->set_style(style_);
  save_preferences();
  schedule_autosave();
}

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
      "Ctrl+Z undo, Ctrl+Shift+Z redo, Ctrl+S save, Ctrl+O open, Delete deletes selected edges.");
}

void MainWindow::action_about() {
  fl_message(
      "TopMod: topological mesh modeling on the doubly linked face list.\n"
      "Every mesh is a valid orientable 2-manifold; every edit goes through four core operators.");
}

}  // namespace topmod
