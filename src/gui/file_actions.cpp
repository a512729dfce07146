// File actions of the modeler: new, open, recent files, save, save as, export,
// screenshot, quit; the recovery file and autosave.
#include <FL/Fl.H>
#include <FL/filename.H>
#include <FL/fl_ask.H>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "gui/dialogs.h"
#include "gui/main_window.h"
#include "io/export.h"
#include "io/mesh_io.h"
#include "ops/primitives.h"
#include "render/texture_image.h"

namespace topmod {

namespace {

bool trace() { return std::getenv("TOPMOD_TRACE") != nullptr; }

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

}  // namespace

bool MainWindow::open_file(const std::string& path) {
  close_tool();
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
  refresh_view();
  view_->frame_all();
  return true;
}

void MainWindow::new_from_primitive(const OperatorSpec& spec) {
  if (!confirm_discard()) return;
  try {
    Mesh m;
    run_operator(spec, m, parse_params(spec, m, {}));
    close_tool();
    doc_.reset(std::move(m));
    set_message("new " + spec.name);
    refresh_view();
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
    doc_.save();  // without a pending preview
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
  if (!ask_export_options(f, export_options_)) return;
  try {
    // The document as committed: a pending preview is not part of it.
    auto w = export_mesh(f, doc_.base_mesh(), export_options_);
    set_message(std::string("exported ") + f + (w.empty() ? "" : " (" + w.front() + ")"));
    if (trace()) {
      static const char* const kNormals[] = {"none", "flat", "smooth", "crease"};
      std::fprintf(stderr, "exported %s normals=%s crease=%g up=%s ascii=%d warnings=%zu\n", f.c_str(),
                   kNormals[int(export_options_.normals)], export_options_.crease_angle,
                   export_options_.up == UpAxis::y ? "y" : "z", export_options_.ascii ? 1 : 0, w.size());
    }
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

// ---- recovery and autosave ---------------------------------------------------------------------

void MainWindow::offer_recovery() {
  const std::string rec = recovery_path();
  std::FILE* f = std::fopen(rec.c_str(), "r");
  if (!f) return;
  std::fclose(f);
  if (trace()) std::fprintf(stderr, "recovery offered %s\n", rec.c_str());
  fl_message_title("Restore unsaved work");
  if (fl_choice("A previous session ended without saving.\nRestore its work?", "Discard", "Restore", nullptr) == 1) {
    try {
      close_tool();
      doc_.restore_recovery(rec);
      set_message("restored the unsaved work of the previous session");
      if (trace())
        std::fprintf(stderr, "restored V=%zu E=%zu F=%zu file=%s\n", doc_.mesh().num_vertices(),
                     doc_.mesh().num_edges(), doc_.mesh().num_faces(), doc_.file_name().c_str());
      refresh_view();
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
      w->doc_.write_recovery(w->recovery_path());  // without a pending preview
      w->autosaved_revision_ = w->doc_.revision();
      if (trace())
        std::fprintf(stderr, "autosaved %s V=%zu E=%zu F=%zu\n", w->recovery_path().c_str(),
                     w->doc_.base_mesh().num_vertices(), w->doc_.base_mesh().num_edges(),
                     w->doc_.base_mesh().num_faces());
    } catch (const Error& e) {
      w->set_message(std::string("autosave failed: ") + e.what(), true);
    }
  }
  w->schedule_autosave();
}

}  // namespace topmod
