#pragma once
// The OpenGL 3.3 core renderer: reads a const Mesh&, keeps its vertex buffers in step
// with it by uploading only the slots that changed (see draw_data.h), and draws faces
// (smooth, flat or textured), edges, vertices, the highlight of the selection and of
// the element under the cursor, and optional overlays (normals, face centroids, axes,
// grid). The same code draws in the modeler's window and off screen (offscreen.h).
//
// Every call needs the GL context it was initialised in to be current.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "dlfl/mesh.h"
#include "image/image.h"
#include "render/camera.h"
#include "render/draw_data.h"
#include "render/label_layer.h"

namespace topmod {

enum class ShadeMode { Smooth, Flat, Wire, Textured };
// "smooth", "flat", "wire" (or "wireframe"), "textured"; false when unknown.
bool parse_shade_mode(const std::string& name, ShadeMode* out);

enum class CullMode { Never, WhileMoving, Always };

// A full frame is the exact picture; an interactive frame is what the window draws while
// an orbit, pan or dolly is under way: cheaper (no edge lines, no face normals or
// centroids, back faces culled, see RenderStyle), and followed by a full frame once the
// view is still.
enum class FrameKind { Full, Interactive };

struct RenderStyle {
  ShadeMode mode = ShadeMode::Flat;
  bool show_edges = true;      // edges over the shaded faces (always drawn in Wire mode)
  bool show_vertices = false;  // all vertices as points (selected/hovered ones always show)
  bool show_normals = false;   // face normals as short lines from the centroids
  bool show_centroids = false;
  bool show_axes = false;
  bool show_grid = false;
  // Skipping back-facing triangles saves about a third of a frame in software rendering
  // and changes nothing on a closed, embedded, outward mesh seen from outside (every
  // back face is behind a front face). It does change the picture where a mesh
  // intersects itself, is inside out or is cut by the near plane (the back colour goes
  // missing), so by default only frames drawn while the view moves cull.
  CullMode cull = CullMode::WhileMoving;
  // Frames drawn while the view moves (FrameKind::Interactive) leave the edge lines out
  // (selected and hovered edges still show), unless this is set.
  bool edges_while_moving = false;
  // The resolution of interactive frames, as a fraction of the window's (drawn smaller
  // and scaled up): 0 chooses 0.5 on a software rasteriser, whose cost follows the
  // pixels, and 1 (full) on a GPU.
  float moving_resolution = 0.0f;
  float point_size = 7.0f;
  glm::vec3 background{0.20f, 0.21f, 0.24f};
  glm::vec3 face_color{0.74f, 0.77f, 0.82f};
  glm::vec3 back_color{0.62f, 0.36f, 0.36f};  // the inside of a face (seen through a hole)
  glm::vec3 edge_color{0.06f, 0.06f, 0.08f};
  glm::vec3 vertex_color{0.10f, 0.10f, 0.55f};
  glm::vec3 selected_color{1.00f, 0.55f, 0.10f};
  glm::vec3 hover_color{0.25f, 0.85f, 1.00f};
  glm::vec3 corner_color{0.95f, 0.15f, 0.60f};
  // Textured mode samples this image (texture_image.h: the material's map_Kd) with the
  // mesh's texture coordinates, v = 0 at the image's bottom row; without one it draws a
  // checker pattern of the coordinates. Shared, so copying a style copies no pixels.
  std::shared_ptr<const RgbaImage> texture;
  // Element numbers as text labels (labels.h): Display > Show IDs.
  bool show_ids = false;
  bool show_vertex_ids = true, show_edge_ids = true, show_face_ids = true;
  bool id_prefixes = false;  // "v3", "e7", "f1" rather than the bare numbers
  size_t max_ids = 2000;     // the nearest ones in view
  int id_scale = 2;          // screen pixels per font pixel (the font is 5 x 7)
  LabelColors id_colors;
};

struct UploadStats {
  bool full = false;  // every buffer was (re)allocated and filled
  size_t bytes = 0;   // bytes handed to glBufferSubData / glBufferData
  size_t calls = 0;   // number of those calls
  size_t corner_slots = 0, vertex_slots = 0;
};

class Renderer {
 public:
  Renderer() = default;
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Compiles the shaders; false (with the log in *error) when the context cannot.
  bool init(std::string* error);
  bool initialized() const { return program_faces_ != 0; }
  // Frees the GL objects (with the context current).
  void release();

  // Brings the GPU buffers in line with the mesh, uploading only what changed:
  // update_data() then upload_changes().
  UploadStats sync(const Mesh& mesh);
  // The CPU half of sync(): compares the mesh with the one seen last and rewrites the
  // slots that changed (no GL calls, so it may run without a current context, e.g. for
  // a pick before the next frame). data().touched_faces() lists the faces it found.
  DrawUpdateStats update_data(const Mesh& mesh);
  // The GL half: uploads what update_data() and set_highlight() rewrote since the last
  // upload, and the overlays that depend on the mesh.
  UploadStats upload_changes(const Mesh& mesh);
  // Forgets what was uploaded: the next sync uploads everything (a new mesh).
  void invalidate() { data_.reset(); }
  void set_highlight(const Mesh& mesh, const Highlight& h);
  // Overlays that depend on the mesh (normals, centroids) are rebuilt by sync() while
  // the style asks for them.
  void set_style(const RenderStyle& s) {
    style_ = s;
    overlay_dirty_ = true;
    overlay_uploaded_ = false;
  }
  const RenderStyle& style() const { return style_; }

  // Draws into the current framebuffer, of size cam.width x cam.height.
  void draw(const Camera& cam, FrameKind kind = FrameKind::Full);

  const MeshDrawData& data() const { return data_; }
  const UploadStats& last_upload() const { return last_upload_; }

  // The current framebuffer's pixels as RGBA, top row first.
  static std::vector<uint8_t> read_pixels(int width, int height);

 private:
  struct Buffer {
    unsigned id = 0;
    size_t capacity = 0;  // bytes allocated
  };
  void upload(Buffer& b, unsigned target, const void* data, size_t bytes, size_t stride, const SlotRanges& ranges,
              UploadStats& st);
  void rebuild_overlays(const Mesh& mesh);
  void rebuild_corner_points(const Mesh& mesh);
  void sync_texture();  // uploads style_.texture when it is not the one on the GPU

  MeshDrawData data_;
  RenderStyle style_;
  UploadStats last_upload_;

  unsigned program_faces_ = 0, program_edges_ = 0, program_points_ = 0, program_lines_ = 0;
  unsigned vao_faces_ = 0, vao_edges_ = 0, vao_points_ = 0, vao_overlay_ = 0;
  Buffer vbo_, ebo_triangles_, ebo_lines_, ebo_points_;
  Buffer face_states_, edge_states_, vertex_states_;
  unsigned tex_face_states_ = 0, tex_edge_states_ = 0, tex_vertex_states_ = 0;
  unsigned vbo_overlay_ = 0;
  size_t draw_corners_ = 0, draw_triangles_ = 0, draw_lines_ = 0, draw_vertices_ = 0;

  // Uniform locations, looked up once at init.
  struct FaceUniforms {
    int mvp = -1, view = -1, mode = -1, ortho = -1, front = -1, back = -1, selected = -1, hover = -1, states = -1;
  };
  struct ColorUniforms {
    int mvp = -1, size = -1, show_all = -1, color = -1, selected = -1, hover = -1, states = -1;
  };
  struct LineUniforms {
    int mvp = -1, size = -1, bias = -1, round = -1;
  };
  void draw_faces(unsigned program, const FaceUniforms& u, const Camera& cam, bool cull, bool offset);
  // The frame into the bound framebuffer at the camera's size; point sizes scaled.
  void draw_scene(const Camera& cam, FrameKind kind, float pixel_scale);
  float moving_scale() const;  // resolution fraction of interactive frames

  bool software_ = false;                             // the context rasterises on the CPU
  unsigned fbo_ = 0, fbo_color_ = 0, fbo_depth_ = 0;  // reduced-resolution moving frames
  int fbo_width_ = 0, fbo_height_ = 0;

  unsigned program_flat_ = 0;
  FaceUniforms u_faces_, u_flat_;
  ColorUniforms u_edges_, u_points_;
  LineUniforms u_lines_;
  DrawUpdateStats pending_;  // what update_data() rewrote since the last upload

  // Overlay vertices: position + colour, 6 floats each. Guides (axes, grid) and face
  // normals are lines, centroids and corners points; highlight_lines_ are the selected
  // and hovered edges, drawn on their own in interactive frames (which leave out the
  // edge lines).
  std::vector<float> overlay_lines_, overlay_normals_, overlay_points_, corner_points_, highlight_lines_;
  bool overlay_dirty_ = true;
  bool overlay_uploaded_ = false;  // vbo_overlay_ holds the current overlays
  Bounds bounds_;

  // Element-number labels and the textured mode's image.
  LabelLayer labels_;
  LabelOptions labels_for_;  // the kinds the label anchors were built for
  unsigned texture_ = 0;
  int u_image_ = -1;
  std::shared_ptr<const RgbaImage> texture_uploaded_;
};

}  // namespace topmod
