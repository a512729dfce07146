#include "render/offscreen.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <vector>

#include "dlfl/errors.h"
#include "render/gl.h"

namespace topmod {

bool parse_image_size(const std::string& text, int* width, int* height) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return false;
  char* end = nullptr;
  const std::string a = text.substr(0, x), b = text.substr(x + 1);
  const long w = std::strtol(a.c_str(), &end, 10);
  if (a.empty() || *end) return false;
  const long h = std::strtol(b.c_str(), &end, 10);
  if (b.empty() || *end) return false;
  if (w < 1 || h < 1 || w > 8192 || h > 8192) return false;
  *width = int(w);
  *height = int(h);
  return true;
}

RenderOptions parse_render_options(const std::string& view, const std::string& size, const std::string& mode) {
  RenderOptions o;
  if (!view.empty() && !parse_view_preset(view, &o.view))
    throw InvalidInput("--view " + view + " is invalid: expected front, back, left, right, side, top, bottom or iso");
  if (!size.empty() && !parse_image_size(size, &o.width, &o.height))
    throw InvalidInput("--size " + size + " is invalid: expected WxH with each in 1..8192, e.g. 800x600");
  if (!mode.empty() && !parse_shade_mode(mode, &o.style.mode))
    throw InvalidInput("--mode " + mode + " is invalid: expected smooth, flat, wire or textured");
  return o;
}

struct OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> buffer;  // OSMesa's own colour buffer (the resolve target)
  unsigned fbo = 0, color = 0, depth = 0;
  int samples = 1;
};

OffscreenContext::OffscreenContext(int width, int height, int samples)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw Error("off-screen rendering: OSMesa cannot create an OpenGL 3.3 core context");
  impl_->buffer.resize(size_t(width) * height * 4);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->ctx);
    throw Error("off-screen rendering: OSMesaMakeCurrent failed for " + std::to_string(width) + "x" +
                std::to_string(height));
  }
  // OSMesa's buffer is y-up like any GL framebuffer.
  OSMesaPixelStore(OSMESA_Y_UP, 1);
  impl_->samples = samples > 1 ? samples : 1;
  if (impl_->samples > 1) {
    glGenFramebuffers(1, &impl_->fbo);
    glGenRenderbuffers(1, &impl_->color);
    glGenRenderbuffers(1, &impl_->depth);
    glBindRenderbuffer(GL_RENDERBUFFER, impl_->color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, impl_->samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, impl_->depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, impl_->samples, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, impl_->color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, impl_->depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      // Fall back to the plain buffer rather than fail.
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &impl_->fbo);
      impl_->fbo = 0;
      impl_->samples = 1;
    }
  }
}

OffscreenContext::~OffscreenContext() {
  if (impl_->fbo) {
    glDeleteFramebuffers(1, &impl_->fbo);
    glDeleteRenderbuffers(1, &impl_->color);
    glDeleteRenderbuffers(1, &impl_->depth);
  }
  OSMesaDestroyContext(impl_->ctx);
}

void OffscreenContext::bind() { glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo); }

RgbaImage OffscreenContext::read() {
  if (impl_->fbo) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  RgbaImage img;
  img.width = width_;
  img.height = height_;
  img.rgba = Renderer::read_pixels(width_, height_);
  bind();
  return img;
}

Camera offscreen_camera(const Mesh& mesh, const RenderOptions& options) {
  Camera cam;
  cam.width = options.width;
  cam.height = options.height;
  cam.set_preset(options.view);
  cam.frame(mesh_bounds(mesh));
  return cam;
}

RgbaImage render_image(const Mesh& mesh, const RenderOptions& options, const Highlight* highlight) {
  OffscreenContext ctx(options.width, options.height, options.samples);
  ctx.bind();
  Renderer r;
  std::string err;
  if (!r.init(&err)) throw Error("off-screen rendering: " + err);
  r.set_style(options.style);
  if (highlight) {
    r.sync(mesh);
    r.set_highlight(mesh, *highlight);
  }
  r.sync(mesh);
  r.draw(offscreen_camera(mesh, options));
  RgbaImage img = ctx.read();
  r.release();
  return img;
}

void render_to_png(const Mesh& mesh, const RenderOptions& options, const std::string& path) {
  write_png(path, render_image(mesh, options));
}

}  // namespace topmod
