// topmod [FILE]: the modeler. Opens FILE (.obj, .off or .dlfl), or the bundled cube.
// FLTK's standard options (-geometry WxH+X+Y, -display, ...) are accepted too.
#include <FL/Fl.H>
#include <FL/fl_ask.H>

#include <cstdio>
#include <cstring>
#include <string>

#include "dlfl/memory.h"
#include "doc/document.h"
#include "gui/main_window.h"

int main(int argc, char** argv) {
  using namespace topmod;
  retain_freed_memory();  // edits, undo copies and remeshing reuse mapped pages (dlfl/memory.h)
  int first = 0;
  if (Fl::args(argc, argv, first) == 0 && first < argc && argv[first][0] == '-') {
    if (std::strcmp(argv[first], "--help") == 0 || std::strcmp(argv[first], "-h") == 0) {
      std::printf("usage: topmod [FILE]   (FILE: .obj, .off or .dlfl; without one, a cube)\n%s\n", Fl::help);
      return 0;
    }
    std::fprintf(stderr, "topmod: unknown option %s (try --help)\n", argv[first]);
    return 2;
  }
  std::string file = first < argc ? argv[first] : "";
  Fl::use_high_res_GL(1);
  Fl::visual(FL_RGB | FL_DOUBLE);
  MainWindow win(1100, 760);
  win.show(argc, argv);  // applies -geometry and friends
  if (!win.open_file(file) && !file.empty()) {
    win.open_file("");
  }
  // A recovery file means the last session ended without saving: offer it.
  win.offer_recovery();
  return Fl::run();
}
