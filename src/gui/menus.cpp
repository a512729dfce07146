// The menu bar: file, edit, display, selection, and the Tools and Remeshing menus
// generated from the operator registry.
#include <FL/Fl.H>
#include <FL/Fl_Menu_Bar.H>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "app/operator_table.h"
#include "gui/main_window.h"

namespace topmod {

namespace {

MainWindow* window_of(Fl_Widget* w) { return static_cast<MainWindow*>(w->window()); }

bool trace() { return std::getenv("TOPMOD_TRACE") != nullptr; }

// With TOPMOD_TRACE, the menu path of a picked operator ("menu Remeshing/Subdivision/
// Catmull-Clark"): scenarios check they reached an item by its label.
void trace_pick(Fl_Widget* menu) {
  char path[512];
  if (trace() && static_cast<Fl_Menu_*>(menu)->item_pathname(path, sizeof path) == 0)
    std::fprintf(stderr, "menu %s\n", path);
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

// The registry's operators in menu order: the Remeshing groups as users look for them
// (the subdivision schemes first, then the conversions by what they make), the rest in
// registry order. Groups the list does not name follow, in registry order.
std::vector<const OperatorSpec*> menu_order(const Registry& reg) {
  static const std::vector<std::string> remesh_groups = {"Subdivision", "Triangles", "Quads", "Pentagons",
                                                         "Hexagons",    "Duals",     "Other"};
  auto rank = [](const OperatorSpec* s) {
    if (s->category != "Remeshing") return size_t(0);
    auto it = std::find(remesh_groups.begin(), remesh_groups.end(), s->group);
    return size_t(1 + (it - remesh_groups.begin()));
  };
  std::vector<const OperatorSpec*> order;
  for (const auto& s : reg.all())
    if (!s.menu_twin) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(),
                   [&](const OperatorSpec* a, const OperatorSpec* b) { return rank(a) < rank(b); });
  return order;
}

}  // namespace

const std::vector<DisplayFlag>& display_flags() {
  static const std::vector<DisplayFlag> flags = {
      {"Display/Show Edges", "show_edges", &RenderStyle::show_edges},
      {"Display/Show Vertices", "show_vertices", &RenderStyle::show_vertices},
      {"Display/Show Normals", "show_normals", &RenderStyle::show_normals},
      {"Display/Show Face Centroids", "show_centroids", &RenderStyle::show_centroids},
      {"Display/Show Axes", "show_axes", &RenderStyle::show_axes},
      {"Display/Show Grid", "show_grid", &RenderStyle::show_grid},
      {"Display/Show IDs", "show_ids", &RenderStyle::show_ids},
      {"Display/ID Labels/Vertices", "show_vertex_ids", &RenderStyle::show_vertex_ids},
      {"Display/ID Labels/Edges", "show_edge_ids", &RenderStyle::show_edge_ids},
      {"Display/ID Labels/Faces", "show_face_ids", &RenderStyle::show_face_ids},
      {"Display/ID Labels/With Prefixes (v3, e7, f1)", "id_prefixes", &RenderStyle::id_prefixes, true},
      {"Display/Interactive Frames While Moving", "interactive_frames", nullptr, false, true},
      {"Display/Edges While Moving", "edges_while_moving", &RenderStyle::edges_while_moving, false, true},
  };
  return flags;
}

const std::vector<SelectCommand>& select_commands() {
  static const std::vector<SelectCommand> commands = {
      {"Selection/All", FL_CTRL + 'a', "all", select_all},
      {"Selection/None", FL_CTRL + FL_SHIFT + 'a', "none",
       [](const Mesh&, const Selection& s) { return select_none(s); }},
      {"Selection/Inverse", FL_CTRL + 'i', "inverse", select_inverse, true},
      {"Selection/Grow", FL_CTRL + '=', "grow", select_grow},
      {"Selection/Shrink", FL_CTRL + '-', "shrink", select_shrink},
      {"Selection/Connected", FL_CTRL + 'l', "connected", select_connected, true},
      {"Selection/Edge Loop", FL_ALT + 'l', "edge loop", select_edge_loop},
      {"Selection/Edge Ring", FL_ALT + 'r', "edge ring", select_edge_ring},
      {"Selection/Face Loop", FL_ALT + 'f', "face loop", select_face_loop, true},
      {"Selection/Similar", FL_SHIFT + 'g', "similar", select_similar},
      {"Selection/Faces of Similar Area", 0, "similar area", select_similar_area},
      {"Selection/Faces of the Same Colour", 0, "same colour", select_same_material},
      {"Selection/Checkerboard", 0, "checkerboard", select_checkerboard},
  };
  return commands;
}

void MainWindow::build_menus() {
  menu_->clear();
  // Static actions: the function pointer travels as user data.
  auto add = [this](const std::string& label, int key, void (*fn)(MainWindow*), int flags = 0) {
    menu_->add(
        label.c_str(), key, [](Fl_Widget* w, void* d) { reinterpret_cast<void (*)(MainWindow*)>(d)(window_of(w)); },
        reinterpret_cast<void*>(fn), flags);
  };
  const std::vector<const OperatorSpec*> operators = menu_order(operator_registry());
  // A primitive without parameters replaces the mesh at once; one with parameters opens
  // its panel, as a tool does.
  for (const OperatorSpec* s : operators)
    if (s->creates_mesh)
      menu_->add(("File/New/" + menu_escape(s->label)).c_str(), 0,
                 [](Fl_Widget* w, void* d) {
                   trace_pick(w);
                   const auto* spec = static_cast<const OperatorSpec*>(d);
                   if (spec->params.empty())
                     window_of(w)->new_from_primitive(*spec);
                   else
                     window_of(w)->new_from_primitive_panel(*spec);
                 },
                 const_cast<OperatorSpec*>(s));
  add("File/Open...", FL_CTRL + 'o', [](MainWindow* m) { m->action_open(); });
  add(
      "File/Open Recent/(none)", 0, [](MainWindow*) {}, FL_MENU_INACTIVE);
  add("File/Save", FL_CTRL + 's', [](MainWindow* m) { m->action_save(); });
  add("File/Save As...", FL_CTRL + FL_SHIFT + 's', [](MainWindow* m) { m->action_save_as(); });
  add("File/Export...", FL_CTRL + 'e', [](MainWindow* m) { m->action_export(); });
  add(
      "File/Screenshot...", FL_CTRL + 'p', [](MainWindow* m) { m->action_screenshot(); }, FL_MENU_DIVIDER);
  add("File/Quit", FL_CTRL + 'q', [](MainWindow* m) { m->action_quit(); });

  add("Edit/Undo", FL_CTRL + 'z', [](MainWindow* m) { m->travel_history(false); });
  add("Edit/Redo", FL_CTRL + FL_SHIFT + 'z', [](MainWindow* m) { m->travel_history(true); });
  add(
      "Edit/Redo (alternative)", FL_CTRL + 'y', [](MainWindow* m) { m->travel_history(true); }, FL_MENU_DIVIDER);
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
  // The display flags, from their table: the view flags here, the while-moving ones with
  // the other while-moving settings below.
  auto add_flags = [this](bool with_moving) {
    for (const DisplayFlag& f : display_flags()) {
      if (f.with_moving != with_moving) continue;
      const bool on = f.field ? style_.*f.field : view_->interactive_frames();
      menu_->add(
          f.menu, 0, [](Fl_Widget* w, void* d) { window_of(w)->action_toggle(*static_cast<const DisplayFlag*>(d)); },
          const_cast<DisplayFlag*>(&f),
          FL_MENU_TOGGLE | (on ? FL_MENU_VALUE : 0) | (f.divider_after ? FL_MENU_DIVIDER : 0));
    }
  };
  add_flags(false);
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
  add_flags(true);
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
  // The same conversions as switching the mode, named by what they give.
  add("Selection/Convert To/Faces", 0, [](MainWindow* m) { m->action_select_mode(SelectionMode::Faces); });
  add("Selection/Convert To/Edges", 0, [](MainWindow* m) { m->action_select_mode(SelectionMode::Edges); });
  add("Selection/Convert To/Vertices", 0, [](MainWindow* m) { m->action_select_mode(SelectionMode::Vertices); });
  add(
      "Selection/Convert To/Corners", 0, [](MainWindow* m) { m->action_select_mode(SelectionMode::Corners); },
      FL_MENU_DIVIDER);
  for (const SelectCommand& c : select_commands())
    menu_->add(
        c.menu, c.shortcut,
        [](Fl_Widget* w, void* d) { window_of(w)->action_select(*static_cast<const SelectCommand*>(d)); },
        const_cast<SelectCommand*>(&c), c.divider_after ? FL_MENU_DIVIDER : 0);

  // Tools and Remeshing, generated from the registry: one item per operator, by its
  // label, under its category (and group).
  for (const OperatorSpec* s : operators) {
    if (s->creates_mesh) continue;
    std::string path = s->category == "Remeshing" ? "Remeshing/" : "Tools/" + menu_escape(s->category) + "/";
    if (!s->group.empty()) path += menu_escape(s->group) + "/";
    path += menu_escape(s->label);
    menu_->add(
        path.c_str(), tool_shortcut(s->name),
        [](Fl_Widget* w, void* d) {
          trace_pick(w);
          const bool quick = Fl::event() == FL_SHORTCUT || Fl::event() == FL_KEYBOARD;
          window_of(w)->action_tool(static_cast<const OperatorSpec*>(d), quick);
        },
        const_cast<OperatorSpec*>(s));
  }
  add("Tools/Geometry (move, rotate, scale)", 't', [](MainWindow* m) { m->action_geometry_tool(); });
  add("Tools/Tool by Name...", FL_F + 3, [](MainWindow* m) { m->action_tool_by_name(); });
  add("Tools/Repeat Last", FL_SHIFT + 'r', [](MainWindow* m) { m->action_repeat_last_tool(); });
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
               [](Fl_Widget* w, void* d) { window_of(w)->action_open_recent(int(reinterpret_cast<intptr_t>(d))); },
               reinterpret_cast<void*>(intptr_t(ix)));
}

}  // namespace topmod
