#pragma once
// Off-screen rendering through OSMesa: an OpenGL 3.3 core context with no window and no
// X server, drawing with the modeler's own renderer. Used by `topmod-cli --render`, the
// tests and the gallery.
#include <memory>
#include <string>

#include "dlfl/mesh.h"
#include "image/image.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace topmod {

struct RenderOptions {
  int width = 800, height = 600;
  ViewPreset view = ViewPreset::Iso;
  RenderStyle style;
  int samples = 4;  // multisampling (1 = none)
};

// Parses "WxH" (each 1..8192); false when malformed.
bool parse_image_size(const std::string& text, int* width, int* height);

// Options from the texts of `topmod-cli --render`: view (front, back, left, right, side,
// top, bottom, iso), size "WxH" and mode (smooth, flat, wire, textured); empty texts keep
// the defaults. Throws InvalidInput naming the bad value and what is accepted.
RenderOptions parse_render_options(const std::string& view, const std::string& size, const std::string& mode);

// A current OSMesa context with a framebuffer of the given size. Throws Error when
// OSMesa cannot make a 3.3 core context.
class OffscreenContext {
 public:
  OffscreenContext(int width, int height, int samples = 4);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Binds the (multisampled) framebuffer the renderer draws into.
  void bind();
  // Resolves the multisampled framebuffer and reads it back.
  RgbaImage read();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

// The camera the off-screen renderer uses for a view preset: framed on the mesh.
Camera offscreen_camera(const Mesh& mesh, const RenderOptions& options);

// Renders the mesh with a fresh context and renderer.
RgbaImage render_image(const Mesh& mesh, const RenderOptions& options, const Highlight* highlight = nullptr);
// The same, written as PNG. Throws IoError when the file cannot be written.
void render_to_png(const Mesh& mesh, const RenderOptions& options, const std::string& path);

}  // namespace topmod
