#include "gui/dialogs.h"

#include <FL/Fl.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Check_Button.H>
#include <FL/Fl_File_Chooser.H>
#include <FL/Fl_Float_Input.H>
#include <FL/Fl_Group.H>
#include <FL/Fl_Hold_Browser.H>
#include <FL/Fl_Input.H>
#include <FL/Fl_Return_Button.H>
#include <FL/Fl_Round_Button.H>
#include <FL/Fl_Window.H>
#include <FL/filename.H>
#include <FL/fl_ask.H>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ops/registry.h"

namespace topmod {

namespace {

// Centres a dialog over the application's first window (or leaves it where it is).
void centre(Fl_Window& dlg) {
  Fl_Window* main = Fl::first_window();
  if (main && main != &dlg) dlg.position(main->x() + (main->w() - dlg.w()) / 2, main->y() + (main->h() - dlg.h()) / 3);
}

struct PathDialog {
  Fl_Input* input = nullptr;
  const char* pattern = "*";
  const char* title = "";
  bool save = false;
  bool accepted = false;
};

void run_modal(Fl_Window& dlg) {
  dlg.end();
  dlg.set_modal();
  centre(dlg);
  dlg.show();
  while (dlg.shown()) Fl::wait();
}

}  // namespace

std::string ask_path(const char* title, const std::string& initial, const char* pattern, bool save) {
  Fl_Window dlg(560, 100, title);
  PathDialog st;
  st.pattern = pattern;
  st.title = title;
  st.save = save;
  Fl_Input input(60, 15, 490, 26, "Path:");
  input.value(initial.c_str());
  st.input = &input;
  Fl_Button browse(10, 60, 100, 28, "Browse...");
  browse.callback(
      [](Fl_Widget*, void* d) {
        auto* s = static_cast<PathDialog*>(d);
        // The chooser starts in the directory of what is typed.
        char dir[FL_PATH_MAX];
        fl_filename_absolute(dir, sizeof dir, s->input->value());
        Fl_File_Chooser fc(dir, s->pattern, s->save ? Fl_File_Chooser::CREATE : Fl_File_Chooser::SINGLE, s->title);
        fc.preview(0);
        fc.show();
        while (fc.shown()) Fl::wait();
        if (fc.value()) {
          s->input->value(fc.value());
          s->input->take_focus();
        }
      },
      &st);
  Fl_Return_Button ok(340, 60, 100, 28, save ? "Save" : "OK");
  ok.callback(
      [](Fl_Widget* w, void* d) {
        static_cast<PathDialog*>(d)->accepted = true;
        w->window()->hide();
      },
      &st);
  Fl_Button cancel(450, 60, 100, 28, "Cancel");
  cancel.callback([](Fl_Widget* w, void*) { w->window()->hide(); });
  input.take_focus();
  input.position(input.size(), 0);  // all selected: typing replaces it
  run_modal(dlg);
  if (!st.accepted || !*input.value()) return "";
  char expanded[FL_PATH_MAX], absolute[FL_PATH_MAX];
  fl_filename_expand(expanded, sizeof expanded, input.value());
  fl_filename_absolute(absolute, sizeof absolute, expanded);
  return absolute;
}

namespace {

struct ToolDialog {
  const Registry* reg = nullptr;
  Fl_Input* input = nullptr;
  Fl_Hold_Browser* list = nullptr;
  std::vector<const OperatorSpec*> tools;
  bool accepted = false;
};

std::string lowercase(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

// The tool whose label or CLI name begins the typed text (any case), followed by the end,
// a space or ':'; the longest such wins ("Wireframe Modeling 2" over "Wireframe
// Modeling"). `rest` is what follows it: the parameters.
const OperatorSpec* typed_tool(const ToolDialog& st, const std::string& text, std::string* rest = nullptr) {
  const std::string typed = lowercase(text);
  const OperatorSpec* best = nullptr;
  size_t best_size = 0;
  for (const OperatorSpec* s : st.tools)
    for (const std::string& key : {lowercase(s->label), s->name}) {
      if (key.size() <= best_size || typed.compare(0, key.size(), key) != 0) continue;
      if (typed.size() == key.size() || typed[key.size()] == ' ' || typed[key.size()] == ':') {
        best = s;
        best_size = key.size();
      }
    }
  if (best && rest) *rest = text.substr(best_size);
  return best;
}

// The list shows "Label  (cli-name)" for the tools the typed text names or is part of.
void refill(ToolDialog& st) {
  const std::string text = st.input->value();
  const std::string typed = lowercase(text);
  const OperatorSpec* named = typed_tool(st, text);
  st.list->clear();
  for (const OperatorSpec* s : st.tools)
    if (s == named || lowercase(s->label).find(typed) != std::string::npos || s->name.find(typed) != std::string::npos)
      st.list->add((s->label + "  (" + s->name + ")").c_str(), const_cast<OperatorSpec*>(s));
  if (st.list->size() > 0) st.list->select(1);
}

const OperatorSpec* listed_tool(const ToolDialog& st) {
  return st.list->value() > 0 ? static_cast<const OperatorSpec*>(st.list->data(st.list->value())) : nullptr;
}

}  // namespace

// The typed label or CLI name becomes the CLI name, so that "Catmull-Clark levels=2" and
// "catmull-clark levels=2" give the same command; the parameters follow as typed.
std::string ask_tool_command(const Registry& reg) {
  Fl_Window dlg(420, 330, "Tool by name");
  ToolDialog st;
  st.reg = &reg;
  for (const OperatorSpec& s : reg.all())
    if (!s.creates_mesh) st.tools.push_back(&s);
  Fl_Input input(10, 25, 400, 26, "Tool and parameters (e.g. Catmull-Clark levels=2):");
  input.align(FL_ALIGN_TOP_LEFT);
  input.when(FL_WHEN_CHANGED);
  st.input = &input;
  Fl_Hold_Browser list(10, 60, 400, 220);
  st.list = &list;
  input.callback([](Fl_Widget*, void* d) { refill(*static_cast<ToolDialog*>(d)); }, &st);
  list.callback(
      [](Fl_Widget*, void* d) {
        auto* s = static_cast<ToolDialog*>(d);
        const OperatorSpec* picked = listed_tool(*s);
        if (picked && Fl::event_clicks()) {
          s->input->value(picked->name.c_str());
          s->accepted = true;
          s->input->window()->hide();
        }
      },
      &st);
  Fl_Return_Button ok(200, 290, 100, 28, "Open");
  ok.callback(
      [](Fl_Widget* w, void* d) {
        static_cast<ToolDialog*>(d)->accepted = true;
        w->window()->hide();
      },
      &st);
  Fl_Button cancel(310, 290, 100, 28, "Cancel");
  cancel.callback([](Fl_Widget* w, void*) { w->window()->hide(); });
  refill(st);
  input.take_focus();
  run_modal(dlg);
  if (!st.accepted) return "";
  const std::string text = input.value();
  std::string rest;
  if (const OperatorSpec* named = typed_tool(st, text, &rest)) return named->name + rest;
  // Text that names no tool becomes the first one listed, with what follows its first word.
  const OperatorSpec* listed = listed_tool(st);
  if (!listed) return text;
  const size_t end = text.find_first_of(" :");
  return listed->name + (end == std::string::npos ? "" : text.substr(end));
}

namespace {

struct ExportDialog {
  Fl_Round_Button* normals[4] = {};  // in NormalsMode order
  Fl_Float_Input* angle = nullptr;
  bool accepted = false;
};

// The crease angle is asked for only while crease is picked.
void sync_angle(Fl_Widget*, void* d) {
  auto* st = static_cast<ExportDialog*>(d);
  if (st->normals[int(NormalsMode::crease)]->value())
    st->angle->activate();
  else
    st->angle->deactivate();
}

}  // namespace

bool ask_export_options(const std::string& path, WriteOptions& options) {
  const std::string ext = lower_extension(path);
  const bool has_axes = ext == ".stl" || ext == ".ply";
  Fl_Window dlg(380, 230, "Export options");
  ExportDialog st;

  Fl_Group normals_box(10, 25, 360, 70, "Normals");
  normals_box.box(FL_ENGRAVED_BOX);
  normals_box.align(FL_ALIGN_TOP_LEFT);
  static const char* const kNormalsLabels[4] = {"&None", "&Flat", "&Smooth", "C&rease"};
  for (int i = 0; i < 4; ++i) {
    st.normals[i] = new Fl_Round_Button(20 + 85 * i, 32, 80, 24, kNormalsLabels[i]);
    st.normals[i]->type(FL_RADIO_BUTTON);
    st.normals[i]->callback(sync_angle, &st);
  }
  st.normals[int(options.normals)]->setonly();
  char angle_text[32];
  std::snprintf(angle_text, sizeof angle_text, "%g", options.crease_angle);
  Fl_Float_Input angle(200, 62, 80, 24, "crease angle (degrees):");
  angle.value(angle_text);
  st.angle = &angle;
  normals_box.end();
  sync_angle(nullptr, &st);

  Fl_Group axes_box(10, 120, 360, 60, "STL and PLY");
  axes_box.box(FL_ENGRAVED_BOX);
  axes_box.align(FL_ALIGN_TOP_LEFT);
  Fl_Round_Button up_y(20, 127, 80, 24, "&Y up");
  Fl_Round_Button up_z(105, 127, 80, 24, "&Z up");
  up_y.type(FL_RADIO_BUTTON);
  up_z.type(FL_RADIO_BUTTON);
  (options.up == UpAxis::y ? up_y : up_z).setonly();
  Fl_Check_Button ascii(20, 152, 120, 24, "&ASCII");
  ascii.value(options.ascii ? 1 : 0);
  axes_box.end();
  if (!has_axes) axes_box.deactivate();

  Fl_Return_Button ok(160, 192, 100, 28, "Export");
  ok.callback(
      [](Fl_Widget* w, void* d) {
        static_cast<ExportDialog*>(d)->accepted = true;
        w->window()->hide();
      },
      &st);
  Fl_Button cancel(270, 192, 100, 28, "Cancel");
  cancel.callback([](Fl_Widget* w, void*) { w->window()->hide(); });
  ok.take_focus();  // letters reach the buttons' shortcuts, not the angle field
  run_modal(dlg);
  if (!st.accepted) return false;

  // The picked buttons (owned by normals_box, which frees them).
  WriteOptions answer = options;
  for (int i = 0; i < 4; ++i)
    if (st.normals[i]->value()) answer.normals = NormalsMode(i);
  if (answer.normals == NormalsMode::crease) {
    char* end = nullptr;
    const double deg = std::strtod(angle.value(), &end);
    if (end == angle.value() || *end != 0 || !(deg >= 0 && deg <= 180)) {
      fl_alert("The crease angle must be a number of degrees from 0 to 180, not '%s'.", angle.value());
      return false;
    }
    answer.crease_angle = deg;
  }
  if (has_axes) {
    answer.up = up_z.value() ? UpAxis::z : UpAxis::y;
    answer.ascii = ascii.value() != 0;
  }
  options = answer;
  return true;
}

}  // namespace topmod
