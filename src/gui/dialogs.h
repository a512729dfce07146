#pragma once
// Small modal dialogs of the modeler.
#include <string>

#include "io/mesh_io.h"

namespace topmod {

class Registry;

// Asks for a file path in a plain text field, prefilled with `initial` and selected so
// that typing replaces it. Typed text is taken literally (FLTK's file chooser completes
// file names while one types, which garbles a path typed quickly); a Browse button opens
// that chooser for those who prefer it. "~" is expanded, relative paths are taken from
// the current directory. Empty when cancelled (Esc or the Cancel button).
// `save`: the chooser may name a new file.
std::string ask_path(const char* title, const std::string& initial, const char* pattern, bool save);

// Asks for an operator by name, optionally with parameters as on the command line
// ("catmull-clark levels=3" or "catmull-clark:levels=3"); a list shows the operators
// whose names contain what is typed. Empty when cancelled.
std::string ask_tool_command(const Registry& reg);

// Asks how to export `path`: normals (none, flat, smooth, crease with its angle) and, for
// STL and PLY, the up axis and ASCII. Starts from `options` and writes the answer back
// into it; false (options untouched) when cancelled. Keys: Alt+N/F/S/R pick the normals,
// Alt+Y/Z the up axis, Alt+A toggles ASCII, Enter exports, Esc cancels.
bool ask_export_options(const std::string& path, WriteOptions& options);

}  // namespace topmod
