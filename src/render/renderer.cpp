#include "render/renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include "dlfl/geometry.h"
#include "render/gl.h"
#include "render/gl_program.h"

namespace topmod {

bool parse_shade_mode(const std::string& name, ShadeMode* out) {
  if (name == "smooth")
    *out = ShadeMode::Smooth;
  else if (name == "flat")
    *out = ShadeMode::Flat;
  else if (name == "wire" || name == "wireframe")
    *out = ShadeMode::Wire;
  else if (name == "textured")
    *out = ShadeMode::Textured;
  else
    return false;
  return true;
}

namespace {

// One face shader in two builds: FLAT (normal from the screen-space derivatives of the
// position; reads only the position and face of a vertex) and the general one (smooth
// normals, texture coordinates). The face's selection/hover state is fetched once per
// vertex rather than once per pixel: in software rendering the pixels are the cost.
const char* kFaceVs = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 2) in uint a_face;
#ifndef FLAT
layout(location = 1) in vec4 a_nrm;
layout(location = 3) in vec2 a_uv;
out vec3 v_nrm;
out vec2 v_uv;
#endif
uniform mat4 u_mvp;
uniform mat4 u_view;
uniform usamplerBuffer u_states;
out vec3 v_pos;
flat out uint v_state;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  v_pos = (u_view * vec4(a_pos, 1.0)).xyz;
  v_state = texelFetch(u_states, int(a_face)).r;
#ifndef FLAT
  v_nrm = mat3(u_view) * a_nrm.xyz;
  v_uv = a_uv;
#endif
}
)";

const char* kFaceFs = R"(
in vec3 v_pos;
flat in uint v_state;
#ifndef FLAT
in vec3 v_nrm;
in vec2 v_uv;
uniform int u_mode;  // 0 smooth, 2 textured (checker), 3 textured (image)
uniform sampler2D u_image;
#endif
uniform bool u_ortho;
uniform vec3 u_front, u_back, u_selected, u_hover;
out vec4 o_color;
void main() {
#ifdef FLAT
  vec3 n = normalize(cross(dFdx(v_pos), dFdy(v_pos)));  // faces the eye already
#else
  vec3 n = normalize(v_nrm);
  if (!gl_FrontFacing) n = -n;
#endif
  vec3 to_eye = u_ortho ? vec3(0.0, 0.0, 1.0) : normalize(-v_pos);
  const vec3 key = vec3(-0.3980, 0.5970, 0.6965);  // normalize(-0.4, 0.6, 0.7)
  float diffuse = 0.55 * max(dot(n, to_eye), 0.0) + 0.35 * max(dot(n, key), 0.0);
  vec3 h = normalize(key + to_eye);
  // pow(x, 32) by five squarings: exp/log are slow in software.
  float s = max(dot(n, h), 0.0);
  s *= s; s *= s; s *= s; s *= s; s *= s;
  float spec = 0.18 * s;
  vec3 base = gl_FrontFacing ? u_front : u_back;
#ifndef FLAT
  if (u_mode == 2) {
    float check = mod(floor(v_uv.x * 8.0) + floor(v_uv.y * 8.0), 2.0);
    base *= mix(1.0, 0.55, check);
  } else if (u_mode == 3) {
    // Texture rows are uploaded top first, so v = 0 (the image's bottom) is at t = 1.
    vec3 t = texture(u_image, vec2(v_uv.x, 1.0 - v_uv.y)).rgb;
    base = gl_FrontFacing ? t : 0.6 * t;
  }
#endif
  if ((v_state & 1u) != 0u) base = mix(base, u_selected, 0.8);
  if ((v_state & 2u) != 0u) base = mix(base, u_hover, 0.6);
  o_color = vec4(base * (0.22 + diffuse) + vec3(spec), 1.0);
}
)";

// The edge list is compacted, so the primitive number is not the edge; the edge is the
// line's first index (its primary corner), whose colour is passed on with the
// first-vertex convention. It is looked up per vertex, not per pixel.
const char* kEdgeVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_mvp;
uniform usamplerBuffer u_states;
uniform vec3 u_color, u_selected, u_hover;
flat out vec4 v_color;  // alpha 0: hidden
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  uint st = texelFetch(u_states, gl_VertexID).r;
  vec3 c = u_color;
  if ((st & 1u) != 0u) c = u_selected;
  if ((st & 2u) != 0u) c = u_hover;
  v_color = vec4(c, (st & 128u) != 0u ? 0.0 : 1.0);
}
)";

const char* kEdgeFs = R"(#version 330 core
flat in vec4 v_color;
out vec4 o_color;
void main() {
  if (v_color.a == 0.0) discard;
  o_color = vec4(v_color.rgb, 1.0);
}
)";

const char* kPointVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_mvp;
uniform float u_size;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  gl_Position.z -= 0.002 * gl_Position.w;  // in front of the faces they belong to
  gl_PointSize = u_size;
}
)";

const char* kPointFs = R"(#version 330 core
uniform usamplerBuffer u_states;
uniform vec3 u_color, u_selected, u_hover;
uniform bool u_show_all;
out vec4 o_color;
void main() {
  uint st = texelFetch(u_states, gl_PrimitiveID).r;
  if ((st & 128u) != 0u) discard;
  if (!u_show_all && (st & 3u) == 0u) discard;
  if (length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  vec3 c = u_color;
  if ((st & 1u) != 0u) c = u_selected;
  if ((st & 2u) != 0u) c = u_hover;
  o_color = vec4(c, 1.0);
}
)";

const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_color;
uniform mat4 u_mvp;
uniform float u_size;
uniform float u_bias;
out vec3 v_color;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  gl_Position.z -= u_bias * gl_Position.w;
  gl_PointSize = u_size;
  v_color = a_color;
}
)";

const char* kLineFs = R"(#version 330 core
in vec3 v_color;
uniform bool u_round;
out vec4 o_color;
void main() {
  if (u_round && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  o_color = vec4(v_color, 1.0);
}
)";

void set_vec3(int loc, const glm::vec3& v) { glUniform3fv(loc, 1, glm::value_ptr(v)); }

void push_vertex(std::vector<float>& out, const glm::dvec3& p, const glm::vec3& c) {
  out.insert(out.end(), {float(p.x), float(p.y), float(p.z), c.x, c.y, c.z});
}

glm::dvec3 g(const Vec3& v) { return {v.x, v.y, v.z}; }

LabelOptions id_label_options(const RenderStyle& s) {
  LabelOptions o;
  o.vertices = s.show_vertex_ids;
  o.edges = s.show_edge_ids;
  o.faces = s.show_face_ids;
  o.max_labels = s.max_ids;
  o.prefix = s.id_prefixes;
  return o;
}

std::string face_source(const char* body, bool flat) {
  return std::string("#version 330 core\n") + (flat ? "#define FLAT 1\n" : "") + body;
}

}  // namespace

Renderer::~Renderer() {
  // The context may already be gone; release() is called explicitly by owners that know.
}

bool Renderer::init(std::string* error) {
  std::string log;
  const std::string face_vs = face_source(kFaceVs, false), face_fs = face_source(kFaceFs, false);
  const std::string flat_vs = face_source(kFaceVs, true), flat_fs = face_source(kFaceFs, true);
  program_faces_ = link_program(face_vs.c_str(), face_fs.c_str(), &log);
  program_flat_ = link_program(flat_vs.c_str(), flat_fs.c_str(), &log);
  program_edges_ = link_program(kEdgeVs, kEdgeFs, &log);
  program_points_ = link_program(kPointVs, kPointFs, &log);
  program_lines_ = link_program(kLineVs, kLineFs, &log);
  if (!program_faces_ || !program_flat_ || !program_edges_ || !program_points_ || !program_lines_) {
    if (error) *error = "shader compilation failed: " + log;
    program_faces_ = 0;
    return false;
  }
  auto face_uniforms = [](unsigned p) {
    FaceUniforms u;
    u.mvp = glGetUniformLocation(p, "u_mvp");
    u.view = glGetUniformLocation(p, "u_view");
    u.mode = glGetUniformLocation(p, "u_mode");
    u.ortho = glGetUniformLocation(p, "u_ortho");
    u.front = glGetUniformLocation(p, "u_front");
    u.back = glGetUniformLocation(p, "u_back");
    u.selected = glGetUniformLocation(p, "u_selected");
    u.hover = glGetUniformLocation(p, "u_hover");
    u.states = glGetUniformLocation(p, "u_states");
    return u;
  };
  auto color_uniforms = [](unsigned p) {
    ColorUniforms u;
    u.mvp = glGetUniformLocation(p, "u_mvp");
    u.size = glGetUniformLocation(p, "u_size");
    u.show_all = glGetUniformLocation(p, "u_show_all");
    u.color = glGetUniformLocation(p, "u_color");
    u.selected = glGetUniformLocation(p, "u_selected");
    u.hover = glGetUniformLocation(p, "u_hover");
    u.states = glGetUniformLocation(p, "u_states");
    return u;
  };
  u_faces_ = face_uniforms(program_faces_);
  u_flat_ = face_uniforms(program_flat_);
  u_edges_ = color_uniforms(program_edges_);
  u_points_ = color_uniforms(program_points_);
  u_lines_.mvp = glGetUniformLocation(program_lines_, "u_mvp");
  u_lines_.size = glGetUniformLocation(program_lines_, "u_size");
  u_lines_.bias = glGetUniformLocation(program_lines_, "u_bias");
  u_lines_.round = glGetUniformLocation(program_lines_, "u_round");
  for (Buffer* b : {&vbo_, &ebo_triangles_, &ebo_lines_, &ebo_points_, &face_states_, &edge_states_, &vertex_states_})
    glGenBuffers(1, &b->id);
  glGenBuffers(1, &vbo_overlay_);
  glGenTextures(1, &tex_face_states_);
  glGenTextures(1, &tex_edge_states_);
  glGenTextures(1, &tex_vertex_states_);
  glGenVertexArrays(1, &vao_faces_);
  glGenVertexArrays(1, &vao_edges_);
  glGenVertexArrays(1, &vao_points_);
  glGenVertexArrays(1, &vao_overlay_);
  // Every buffer gets a store now so that the vertex arrays can be set up once.
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id);
  glBufferData(GL_ARRAY_BUFFER, sizeof(DrawVertex), nullptr, GL_DYNAMIC_DRAW);
  vbo_.capacity = sizeof(DrawVertex);
  const unsigned vaos[3] = {vao_faces_, vao_edges_, vao_points_};
  Buffer* ebos[3] = {&ebo_triangles_, &ebo_lines_, &ebo_points_};
  for (int i = 0; i < 3; ++i) {
    glBindVertexArray(vaos[i]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_.id);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(DrawVertex), (void*)offsetof(DrawVertex, position));
    if (i == 0) {
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 4, GL_INT_2_10_10_10_REV, GL_TRUE, sizeof(DrawVertex),
                            (void*)offsetof(DrawVertex, normal));
      glEnableVertexAttribArray(2);
      glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, sizeof(DrawVertex), (void*)offsetof(DrawVertex, face));
      glEnableVertexAttribArray(3);
      glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(DrawVertex), (void*)offsetof(DrawVertex, uv));
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebos[i]->id);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 4, nullptr, GL_DYNAMIC_DRAW);
    ebos[i]->capacity = 4;
  }
  glBindVertexArray(vao_overlay_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_overlay_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), (void*)(3 * sizeof(float)));
  glBindVertexArray(0);
  const unsigned texs[3] = {tex_face_states_, tex_edge_states_, tex_vertex_states_};
  Buffer* states[3] = {&face_states_, &edge_states_, &vertex_states_};
  for (int i = 0; i < 3; ++i) {
    glBindBuffer(GL_TEXTURE_BUFFER, states[i]->id);
    glBufferData(GL_TEXTURE_BUFFER, 1, nullptr, GL_DYNAMIC_DRAW);
    states[i]->capacity = 1;
    glBindTexture(GL_TEXTURE_BUFFER, texs[i]);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R8UI, states[i]->id);
  }
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  if (!labels_.init(&log)) {
    if (error) *error = log;
    program_faces_ = 0;
    return false;
  }
  // Software rasterisers (llvmpipe, softpipe) pay per pixel: moving frames go smaller.
  const char* renderer_name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string rn = renderer_name ? renderer_name : "";
  software_ = rn.find("llvmpipe") != std::string::npos || rn.find("softpipe") != std::string::npos ||
              rn.find("Software") != std::string::npos;
  glGenTextures(1, &texture_);
  u_image_ = glGetUniformLocation(program_faces_, "u_image");
  texture_uploaded_.reset();
  data_.reset();
  return true;
}

void Renderer::release() {
  if (!program_faces_) return;
  for (unsigned p : {program_faces_, program_flat_, program_edges_, program_points_, program_lines_})
    glDeleteProgram(p);
  for (Buffer* b : {&vbo_, &ebo_triangles_, &ebo_lines_, &ebo_points_, &face_states_, &edge_states_, &vertex_states_}) {
    glDeleteBuffers(1, &b->id);
    *b = {};
  }
  glDeleteBuffers(1, &vbo_overlay_);
  if (fbo_) {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &fbo_color_);
    glDeleteRenderbuffers(1, &fbo_depth_);
    fbo_ = fbo_color_ = fbo_depth_ = 0;
    fbo_width_ = fbo_height_ = 0;
  }
  for (unsigned* t : {&tex_face_states_, &tex_edge_states_, &tex_vertex_states_}) glDeleteTextures(1, t);
  for (unsigned* v : {&vao_faces_, &vao_edges_, &vao_points_, &vao_overlay_}) glDeleteVertexArrays(1, v);
  program_faces_ = program_flat_ = program_edges_ = program_points_ = program_lines_ = 0;
  labels_.release();
  labels_.clear();
  glDeleteTextures(1, &texture_);
  texture_ = 0;
  texture_uploaded_.reset();
  data_.reset();
}

void Renderer::upload(Buffer& b, unsigned target, const void* data, size_t bytes, size_t stride,
                      const SlotRanges& ranges, UploadStats& st) {
  glBindBuffer(target, b.id);
  if (bytes > b.capacity || ranges.full) {
    // Grow with headroom so that a run of local edits that add elements stays incremental.
    const size_t cap = ranges.full ? bytes + bytes / 4 + 64 : std::max(bytes + bytes / 4 + 64, b.capacity * 3 / 2);
    glBufferData(target, cap, nullptr, GL_DYNAMIC_DRAW);
    if (bytes) glBufferSubData(target, 0, bytes, data);
    b.capacity = cap;
    st.bytes += bytes;
    ++st.calls;
    return;
  }
  for (auto [a, e] : ranges.ranges) {
    const size_t off = size_t(a) * stride, len = std::min(size_t(e) * stride, bytes) - off;
    if (off >= bytes) continue;
    glBufferSubData(target, off, len, static_cast<const char*>(data) + off);
    st.bytes += len;
    ++st.calls;
  }
}

DrawUpdateStats Renderer::update_data(const Mesh& mesh) {
  const DrawUpdateStats u = data_.update(mesh);
  pending_.full = pending_.full || u.full;
  pending_.corner_slots += u.corner_slots;
  pending_.vertex_slots += u.vertex_slots;
  return u;
}

UploadStats Renderer::upload_changes(const Mesh& mesh) {
  UploadStats st;
  const auto ch = data_.take_changes();
  st.full = pending_.full;
  st.corner_slots = pending_.corner_slots;
  st.vertex_slots = pending_.vertex_slots;
  glBindVertexArray(0);
  upload(vbo_, GL_ARRAY_BUFFER, data_.vertices().data(), data_.vertices().size() * sizeof(DrawVertex),
         sizeof(DrawVertex), ch.corners, st);
  upload(ebo_triangles_, GL_ELEMENT_ARRAY_BUFFER, data_.draw_triangles().data(), data_.draw_triangles().size() * 4, 12,
         ch.draw_triangles, st);
  upload(ebo_lines_, GL_ELEMENT_ARRAY_BUFFER, data_.draw_lines().data(), data_.draw_lines().size() * 4, 8,
         ch.draw_lines, st);
  upload(ebo_points_, GL_ELEMENT_ARRAY_BUFFER, data_.points().data(), data_.points().size() * 4, 4, ch.vertices, st);
  upload(face_states_, GL_TEXTURE_BUFFER, data_.face_states().data(), data_.face_states().size(), 1, ch.face_states,
         st);
  upload(edge_states_, GL_TEXTURE_BUFFER, data_.edge_states().data(), data_.edge_states().size(), 1, ch.edge_states,
         st);
  upload(vertex_states_, GL_TEXTURE_BUFFER, data_.vertex_states().data(), data_.vertex_states().size(), 1,
         ch.vertex_states, st);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  draw_corners_ = data_.vertices().size();
  draw_triangles_ = data_.draw_triangles().size() / 3;
  draw_lines_ = data_.draw_lines().size() / 2;
  draw_vertices_ = data_.points().size();
  if (pending_.full || pending_.corner_slots || pending_.vertex_slots) {
    overlay_dirty_ = true;
    bounds_ = mesh_bounds(mesh);
  }
  // Label anchors follow the mesh while IDs are shown, and go when they are not.
  const LabelOptions ids = id_label_options(style_);
  if (!style_.show_ids) {
    if (labels_.has_anchors()) labels_.clear();
  } else if (!labels_.has_anchors() || pending_.full || pending_.corner_slots || pending_.vertex_slots ||
             !(ids == labels_for_)) {
    labels_.set_mesh(mesh, ids);
    labels_for_ = ids;
  }
  pending_ = {};
  if (overlay_dirty_) rebuild_overlays(mesh);
  rebuild_corner_points(mesh);
  overlay_uploaded_ = false;
  last_upload_ = st;
  return st;
}

UploadStats Renderer::sync(const Mesh& mesh) {
  update_data(mesh);
  return upload_changes(mesh);
}

void Renderer::set_highlight(const Mesh& mesh, const Highlight& h) { data_.set_highlight(mesh, h); }

void Renderer::rebuild_corner_points(const Mesh& mesh) {
  // A corner is drawn inside its face, a little way from its vertex toward the centroid.
  corner_points_.clear();
  highlight_lines_.clear();
  const Highlight& h = data_.highlight();
  auto add = [&](CornerId c, const glm::vec3& color) {
    if (!mesh.is_alive(c)) return;
    const glm::dvec3 p = g(mesh.position(mesh.vertex(c)));
    const glm::dvec3 q = g(centroid(mesh, mesh.face(c)));
    push_vertex(corner_points_, p + 0.25 * (q - p), color);
  };
  for (CornerId c : h.corners) add(c, style_.corner_color);
  if (h.hover_corner.valid()) add(h.hover_corner, style_.hover_color);
  // The highlighted edges, for frames that leave the other edges out.
  auto add_edge = [&](EdgeId e, const glm::vec3& color) {
    if (!mesh.is_alive(e)) return;
    push_vertex(highlight_lines_, g(mesh.position(mesh.edge_vertex(e, 0))), color);
    push_vertex(highlight_lines_, g(mesh.position(mesh.edge_vertex(e, 1))), color);
  };
  for (EdgeId e : h.edges) add_edge(e, style_.selected_color);
  if (h.hover_edge.valid()) add_edge(h.hover_edge, style_.hover_color);
}

void Renderer::rebuild_overlays(const Mesh& mesh) {
  overlay_dirty_ = false;
  overlay_lines_.clear();
  overlay_normals_.clear();
  overlay_points_.clear();
  const double r = bounds_.empty() ? 1.0 : bounds_.radius();
  if (style_.show_axes) {
    const glm::vec3 cols[3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.2f}, {0.25f, 0.4f, 1.0f}};
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 e(0.0);
      e[k] = 1.5 * r;
      push_vertex(overlay_lines_, glm::dvec3(0.0), cols[k]);
      push_vertex(overlay_lines_, e, cols[k]);
    }
  }
  if (style_.show_grid) {
    // A grid on the y = 0 plane under the mesh, in steps of a power of ten.
    const double step = std::pow(10.0, std::floor(std::log10(std::max(r, 1e-9)))) / 2;
    const int n = 10;
    const glm::vec3 c(0.38f, 0.39f, 0.42f);
    for (int i = -n; i <= n; ++i) {
      push_vertex(overlay_lines_, {i * step, 0, -n * step}, c);
      push_vertex(overlay_lines_, {i * step, 0, n * step}, c);
      push_vertex(overlay_lines_, {-n * step, 0, i * step}, c);
      push_vertex(overlay_lines_, {n * step, 0, i * step}, c);
    }
  }
  if (style_.show_normals || style_.show_centroids) {
    const double len = 0.08 * r;
    for (FaceId f : mesh.faces()) {
      if (mesh.degree(f) < 3) continue;
      const glm::dvec3 c = g(centroid(mesh, f));
      if (style_.show_normals) {
        push_vertex(overlay_normals_, c, {0.1f, 0.7f, 0.2f});
        push_vertex(overlay_normals_, c + len * g(face_normal(mesh, f)), {0.1f, 0.7f, 0.2f});
      }
      if (style_.show_centroids) push_vertex(overlay_points_, c, {0.85f, 0.75f, 0.1f});
    }
  }
}

void Renderer::sync_texture() {
  if (texture_uploaded_ == style_.texture) return;
  texture_uploaded_.reset();
  const RgbaImage* img = style_.texture.get();
  if (!img || img->width <= 0 || img->height <= 0 || img->rgba.size() != size_t(img->width) * img->height * 4) return;
  int max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (img->width > max_size || img->height > max_size) return;  // the checker instead
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img->width, img->height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img->rgba.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  texture_uploaded_ = style_.texture;
}

void Renderer::draw_faces(unsigned program, const FaceUniforms& u, const Camera& cam, bool cull, bool offset) {
  const glm::mat4 view = glm::mat4(cam.view());
  const glm::mat4 mvp = glm::mat4(cam.view_projection());
  glUseProgram(program);
  glUniformMatrix4fv(u.mvp, 1, GL_FALSE, glm::value_ptr(mvp));
  glUniformMatrix4fv(u.view, 1, GL_FALSE, glm::value_ptr(view));
  if (u.mode >= 0) {
    const bool textured = style_.mode == ShadeMode::Textured && data_.has_texcoords();
    if (textured) sync_texture();
    glUniform1i(u.mode, textured ? (texture_uploaded_ ? 3 : 2) : 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, textured && texture_uploaded_ ? texture_ : 0);
    glUniform1i(u_image_, 1);
  }
  glUniform1i(u.ortho, cam.orthographic ? 1 : 0);
  set_vec3(u.front, style_.face_color);
  set_vec3(u.back, style_.back_color);
  set_vec3(u.selected, style_.selected_color);
  set_vec3(u.hover, style_.hover_color);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, tex_face_states_);
  glUniform1i(u.states, 0);
  // Faces sit slightly behind the lines drawn over them so those are not half-hidden.
  if (offset) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  if (cull) glEnable(GL_CULL_FACE);
  glBindVertexArray(vao_faces_);
  glDrawElements(GL_TRIANGLES, GLsizei(3 * draw_triangles_), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

float Renderer::moving_scale() const {
  if (style_.moving_resolution > 0) return std::min(style_.moving_resolution, 1.0f);
  return software_ ? 0.5f : 1.0f;
}

void Renderer::draw(const Camera& cam, FrameKind kind) {
  const float scale = kind == FrameKind::Interactive ? moving_scale() : 1.0f;
  int target_draw = 0, target_read = 0, samples = 0;
  if (scale < 1.0f && program_faces_) {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_draw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &target_read);
    glGetIntegerv(GL_SAMPLES, &samples);  // a scaling blit cannot write a multisampled target
  }
  if (scale >= 1.0f || !program_faces_ || samples > 0) {
    draw_scene(cam, kind, 1.0f);
    return;
  }
  // A moving frame at reduced resolution, scaled up: the rasteriser's share of a software
  // frame goes with the pixel count.
  const int w = std::max(1, int(std::lround(cam.width * scale))), h = std::max(1, int(std::lround(cam.height * scale)));
  if (!fbo_ || w != fbo_width_ || h != fbo_height_) {
    if (!fbo_) {
      glGenFramebuffers(1, &fbo_);
      glGenRenderbuffers(1, &fbo_color_);
      glGenRenderbuffers(1, &fbo_depth_);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, fbo_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, fbo_depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fbo_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fbo_depth_);
    fbo_width_ = w;
    fbo_height_ = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  Camera small = cam;
  small.width = w;
  small.height = h;
  draw_scene(small, kind, scale);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target_draw));
  glViewport(0, 0, cam.width, cam.height);
  glBlitFramebuffer(0, 0, w, h, 0, 0, cam.width, cam.height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(target_read));
}

void Renderer::draw_scene(const Camera& cam, FrameKind kind, float pixel_scale) {
  glViewport(0, 0, cam.width, cam.height);
  glClearColor(style_.background.x, style_.background.y, style_.background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!program_faces_) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_PROGRAM_POINT_SIZE);
  const glm::mat4 mvp = glm::mat4(cam.view_projection());
  const bool moving = kind == FrameKind::Interactive;
  const bool wire = style_.mode == ShadeMode::Wire;
  const bool edges = wire || (style_.show_edges && (!moving || style_.edges_while_moving));
  // Edges left out of a moving frame keep their highlighted ones (drawn as overlay lines).
  const bool highlight_edges = !edges && style_.show_edges && !highlight_lines_.empty();
  const bool cull = style_.cull == CullMode::Always || (style_.cull == CullMode::WhileMoving && moving);

  if (!wire && draw_corners_) {
    if (style_.mode == ShadeMode::Flat)
      draw_faces(program_flat_, u_flat_, cam, cull, edges || highlight_edges);
    else
      draw_faces(program_faces_, u_faces_, cam, cull, edges || highlight_edges);
  }
  if (edges && draw_lines_) {
    glUseProgram(program_edges_);
    glUniformMatrix4fv(u_edges_.mvp, 1, GL_FALSE, glm::value_ptr(mvp));
    set_vec3(u_edges_.color, wire ? glm::vec3(0.85f, 0.88f, 0.92f) : style_.edge_color);
    set_vec3(u_edges_.selected, style_.selected_color);
    set_vec3(u_edges_.hover, style_.hover_color);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, tex_edge_states_);
    glUniform1i(u_edges_.states, 0);
    glBindVertexArray(vao_edges_);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glDrawElements(GL_LINES, GLsizei(2 * draw_lines_), GL_UNSIGNED_INT, nullptr);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
  }
  // Hidden vertices cost a vertex-shader run each: draw them only when some can show.
  const Highlight& hl = data_.highlight();
  if (draw_vertices_ && (style_.show_vertices || !hl.vertices.empty() || hl.hover_vertex.valid())) {
    glUseProgram(program_points_);
    glUniformMatrix4fv(u_points_.mvp, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform1f(u_points_.size, style_.point_size * pixel_scale);
    glUniform1i(u_points_.show_all, style_.show_vertices ? 1 : 0);
    set_vec3(u_points_.color, style_.vertex_color);
    set_vec3(u_points_.selected, style_.selected_color);
    set_vec3(u_points_.hover, style_.hover_color);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, tex_vertex_states_);
    glUniform1i(u_points_.states, 0);
    glBindVertexArray(vao_points_);
    glDrawElements(GL_POINTS, GLsizei(draw_vertices_), GL_UNSIGNED_INT, nullptr);
  }
  // One buffer: guides | normals | centroids | corners | highlighted edges.
  const size_t ng = overlay_lines_.size() / 6, nn = overlay_normals_.size() / 6, np = overlay_points_.size() / 6;
  const size_t nc = corner_points_.size() / 6, nh = highlight_lines_.size() / 6;
  if (ng + nn + np + nc + nh) {
    if (!overlay_uploaded_) {
      // Overlays change with the mesh, highlight or style, not with the camera.
      std::vector<float> all;
      all.reserve(6 * (ng + nn + np + nc + nh));
      for (const auto* part :
           {&overlay_lines_, &overlay_normals_, &overlay_points_, &corner_points_, &highlight_lines_})
        all.insert(all.end(), part->begin(), part->end());
      glBindBuffer(GL_ARRAY_BUFFER, vbo_overlay_);
      glBufferData(GL_ARRAY_BUFFER, all.size() * sizeof(float), all.data(), GL_STATIC_DRAW);
      overlay_uploaded_ = true;
    }
    glUseProgram(program_lines_);
    glUniformMatrix4fv(u_lines_.mvp, 1, GL_FALSE, glm::value_ptr(mvp));
    glBindVertexArray(vao_overlay_);
    glUniform1f(u_lines_.bias, 0.0f);
    glUniform1i(u_lines_.round, 0);
    // A face normal or centroid per face costs as much as an edge line: moving frames skip them.
    if (ng) glDrawArrays(GL_LINES, 0, GLsizei(ng));
    if (nn && !moving) glDrawArrays(GL_LINES, GLsizei(ng), GLsizei(nn));
    if (nh && highlight_edges) glDrawArrays(GL_LINES, GLsizei(ng + nn + np + nc), GLsizei(nh));
    glUniform1i(u_lines_.round, 1);
    glUniform1f(u_lines_.size, style_.point_size * 0.8f * pixel_scale);
    glUniform1f(u_lines_.bias, 0.002f);
    if (np && !moving) glDrawArrays(GL_POINTS, GLsizei(ng + nn), GLsizei(np));
    glUniform1f(u_lines_.size, style_.point_size * 1.2f * pixel_scale);
    glUniform1f(u_lines_.bias, 0.004f);
    if (nc) glDrawArrays(GL_POINTS, GLsizei(ng + nn + np), GLsizei(nc));
  }
  // Laying labels out costs about 40 ns per anchor on every camera change: moving frames
  // of a big mesh (over 200k anchors, some 8 ms) leave them out until the view is still.
  constexpr size_t kMovingLabelAnchors = 200000;
  if (style_.show_ids && (!moving || labels_.anchor_count() <= kMovingLabelAnchors))
    labels_.draw(cam, id_label_options(style_), std::max(1, int(std::lround(style_.id_scale * pixel_scale))),
                 style_.id_colors);
  glBindVertexArray(0);
  glUseProgram(0);
}

std::vector<uint8_t> Renderer::read_pixels(int width, int height) {
  std::vector<uint8_t> rows(size_t(width) * height * 4), out(rows.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // OpenGL's rows run bottom-up; images run top-down.
  for (int y = 0; y < height; ++y)
    std::copy_n(&rows[size_t(height - 1 - y) * width * 4], size_t(width) * 4, &out[size_t(y) * width * 4]);
  return out;
}

}  // namespace topmod
