#include "render/renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include "dlfl/geometry.h"
#include "render/gl.h"

namespace topmod {

bool parse_shade_mode(const std::string& name, ShadeMode* out) {
  if (name == "smooth") *out = ShadeMode::Smooth;
  else if (name == "flat") *out = ShadeMode::Flat;
  else if (name == "wire" || name == "wireframe") *out = ShadeMode::Wire;
  else if (name == "textured") *out = ShadeMode::Textured;
  else return false;
  return true;
}

namespace {

const char* kFaceVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_nrm;
layout(location = 2) in uint a_face;
layout(location = 3) in vec2 a_uv;
uniform mat4 u_mvp;
uniform mat4 u_view;
out vec3 v_pos;
out vec3 v_nrm;
flat out uint v_face;
out vec2 v_uv;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  v_pos = (u_view * vec4(a_pos, 1.0)).xyz;
  v_nrm = mat3(u_view) * a_nrm.xyz;
  v_face = a_face;
  v_uv = a_uv;
}
)";

const char* kFaceFs = R"(#version 330 core
in vec3 v_pos;
in vec3 v_nrm;
flat in uint v_face;
in vec2 v_uv;
uniform usamplerBuffer u_states;
uniform int u_mode;  // 0 smooth, 1 flat, 2 textured
uniform bool u_ortho;
uniform vec3 u_front, u_back, u_selected, u_hover;
out vec4 o_color;
void main() {
  uint st = texelFetch(u_states, int(v_face)).r;
  vec3 n;
  if (u_mode == 1) {
    n = normalize(cross(dFdx(v_pos), dFdy(v_pos)));  // faces the eye already
  } else {
    n = normalize(v_nrm);
    if (!gl_FrontFacing) n = -n;
  }
  vec3 to_eye = u_ortho ? vec3(0.0, 0.0, 1.0) : normalize(-v_pos);
  vec3 key = normalize(vec3(-0.4, 0.6, 0.7));
  float diffuse = 0.55 * max(dot(n, to_eye), 0.0) + 0.35 * max(dot(n, key), 0.0);
  vec3 h = normalize(key + to_eye);
  float spec = 0.18 * pow(max(dot(n, h), 0.0), 32.0);
  vec3 base = gl_FrontFacing ? u_front : u_back;
  if (u_mode == 2) {
    float check = mod(floor(v_uv.x * 8.0) + floor(v_uv.y * 8.0), 2.0);
    base *= mix(1.0, 0.55, check);
  }
  if ((st & 1u) != 0u) base = mix(base, u_selected, 0.8);
  if ((st & 2u) != 0u) base = mix(base, u_hover, 0.6);
  o_color = vec4(base * (0.22 + diffuse) + vec3(spec), 1.0);
}
)";

// The edge list is compacted, so the primitive number is not the edge; the edge is the
// line's first index (its primary corner), passed on with the first-vertex convention.
const char* kEdgeVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_mvp;
flat out int v_edge;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  v_edge = gl_VertexID;
}
)";

const char* kEdgeFs = R"(#version 330 core
uniform usamplerBuffer u_states;
uniform vec3 u_color, u_selected, u_hover;
flat in int v_edge;
out vec4 o_color;
void main() {
  uint st = texelFetch(u_states, v_edge).r;
  if ((st & 128u) != 0u) discard;
  vec3 c = u_color;
  if ((st & 1u) != 0u) c = u_selected;
  if ((st & 2u) != 0u) c = u_hover;
  o_color = vec4(c, 1.0);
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

unsigned compile(unsigned kind, const char* src, std::string* log) {
  unsigned s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  int ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[4096];
    glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
    if (log) *log += buf;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

unsigned link_program(const char* vs, const char* fs, std::string* log) {
  unsigned v = compile(GL_VERTEX_SHADER, vs, log), f = compile(GL_FRAGMENT_SHADER, fs, log);
  if (!v || !f) return 0;
  unsigned p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  int ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char buf[4096];
    glGetProgramInfoLog(p, sizeof buf, nullptr, buf);
    if (log) *log += buf;
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

void set_vec3(unsigned prog, const char* name, const glm::vec3& v) {
  glUniform3fv(glGetUniformLocation(prog, name), 1, glm::value_ptr(v));
}

void push_vertex(std::vector<float>& out, const glm::dvec3& p, const glm::vec3& c) {
  out.insert(out.end(), {float(p.x), float(p.y), float(p.z), c.x, c.y, c.z});
}

glm::dvec3 g(const Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

Renderer::~Renderer() {
  // The context may already be gone; release() is called explicitly by owners that know.
}

bool Renderer::init(std::string* error) {
  std::string log;
  program_faces_ = link_program(kFaceVs, kFaceFs, &log);
  program_edges_ = link_program(kEdgeVs, kEdgeFs, &log);
  program_points_ = link_program(kPointVs, kPointFs, &log);
  program_lines_ = link_program(kLineVs, kLineFs, &log);
  if (!program_faces_ || !program_edges_ || !program_points_ || !program_lines_) {
    if (error) *error = "shader compilation failed: " + log;
    program_faces_ = 0;
    return false;
  }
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
      glVertexAttribPointer(1, 4, GL_INT_2_10_10_10_REV, GL_TRUE, sizeof(DrawVertex), (void*)offsetof(DrawVertex, normal));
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
  data_.reset();
  return true;
}

void Renderer::release() {
  if (!program_faces_) return;
  for (unsigned p : {program_faces_, program_edges_, program_points_, program_lines_}) glDeleteProgram(p);
  for (Buffer* b : {&vbo_, &ebo_triangles_, &ebo_lines_, &ebo_points_, &face_states_, &edge_states_, &vertex_states_}) {
    glDeleteBuffers(1, &b->id);
    *b = {};
  }
  glDeleteBuffers(1, &vbo_overlay_);
  for (unsigned* t : {&tex_face_states_, &tex_edge_states_, &tex_vertex_states_}) glDeleteTextures(1, t);
  for (unsigned* v : {&vao_faces_, &vao_edges_, &vao_points_, &vao_overlay_}) glDeleteVertexArrays(1, v);
  program_faces_ = program_edges_ = program_points_ = program_lines_ = 0;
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

UploadStats Renderer::sync(const Mesh& mesh) {
  UploadStats st;
  const DrawUpdateStats u = data_.update(mesh);
  st.full = u.full;
  st.corner_slots = u.corner_slots;
  st.vertex_slots = u.vertex_slots;
  const auto ch = data_.take_changes();
  glBindVertexArray(0);
  upload(vbo_, GL_ARRAY_BUFFER, data_.vertices().data(), data_.vertices().size() * sizeof(DrawVertex),
         sizeof(DrawVertex), ch.corners, st);
  upload(ebo_triangles_, GL_ELEMENT_ARRAY_BUFFER, data_.draw_triangles().data(), data_.draw_triangles().size() * 4,
         12, ch.draw_triangles, st);
  upload(ebo_lines_, GL_ELEMENT_ARRAY_BUFFER, data_.draw_lines().data(), data_.draw_lines().size() * 4, 8,
         ch.draw_lines, st);
  upload(ebo_points_, GL_ELEMENT_ARRAY_BUFFER, data_.points().data(), data_.points().size() * 4, 4, ch.vertices, st);
  upload(face_states_, GL_TEXTURE_BUFFER, data_.face_states().data(), data_.face_states().size(), 1, ch.face_states, st);
  upload(edge_states_, GL_TEXTURE_BUFFER, data_.edge_states().data(), data_.edge_states().size(), 1, ch.edge_states, st);
  upload(vertex_states_, GL_TEXTURE_BUFFER, data_.vertex_states().data(), data_.vertex_states().size(), 1,
         ch.vertex_states, st);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  draw_corners_ = data_.vertices().size();
  draw_triangles_ = data_.draw_triangles().size() / 3;
  draw_lines_ = data_.draw_lines().size() / 2;
  draw_vertices_ = data_.points().size();
  if (u.full || u.corner_slots || u.vertex_slots) {
    overlay_dirty_ = true;
    bounds_ = mesh_bounds(mesh);
  }
  if (overlay_dirty_) rebuild_overlays(mesh);
  rebuild_corner_points(mesh);
  overlay_uploaded_ = false;
  last_upload_ = st;
  return st;
}

void Renderer::set_highlight(const Mesh& mesh, const Highlight& h) {
  data_.set_highlight(mesh, h);
}

void Renderer::rebuild_corner_points(const Mesh& mesh) {
  // A corner is drawn inside its face, a little way from its vertex toward the centroid.
  corner_points_.clear();
  const Highlight& h = data_.highlight();
  auto add = [&](CornerId c, const glm::vec3& color) {
    if (!mesh.is_alive(c)) return;
    const glm::dvec3 p = g(mesh.position(mesh.vertex(c)));
    const glm::dvec3 q = g(centroid(mesh, mesh.face(c)));
    push_vertex(corner_points_, p + 0.25 * (q - p), color);
  };
  for (CornerId c : h.corners) add(c, style_.corner_color);
  if (h.hover_corner.valid()) add(h.hover_corner, style_.hover_color);
}

void Renderer::rebuild_overlays(const Mesh& mesh) {
  overlay_dirty_ = false;
  overlay_lines_.clear();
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
        push_vertex(overlay_lines_, c, {0.1f, 0.7f, 0.2f});
        push_vertex(overlay_lines_, c + len * g(face_normal(mesh, f)), {0.1f, 0.7f, 0.2f});
      }
      if (style_.show_centroids) push_vertex(overlay_points_, c, {0.85f, 0.75f, 0.1f});
    }
  }
}

void Renderer::draw(const Camera& cam) {
  glViewport(0, 0, cam.width, cam.height);
  glClearColor(style_.background.x, style_.background.y, style_.background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!program_faces_) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_PROGRAM_POINT_SIZE);
  const glm::mat4 view = glm::mat4(cam.view());
  const glm::mat4 mvp = glm::mat4(cam.view_projection());

  if (style_.mode != ShadeMode::Wire && draw_corners_) {
    glUseProgram(program_faces_);
    glUniformMatrix4fv(glGetUniformLocation(program_faces_, "u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glUniformMatrix4fv(glGetUniformLocation(program_faces_, "u_view"), 1, GL_FALSE, glm::value_ptr(view));
    const int mode = style_.mode == ShadeMode::Flat ? 1 : (style_.mode == ShadeMode::Textured && data_.has_texcoords()) ? 2 : 0;
    glUniform1i(glGetUniformLocation(program_faces_, "u_mode"), mode);
    glUniform1i(glGetUniformLocation(program_faces_, "u_ortho"), cam.orthographic ? 1 : 0);
    set_vec3(program_faces_, "u_front", style_.face_color);
    set_vec3(program_faces_, "u_back", style_.back_color);
    set_vec3(program_faces_, "u_selected", style_.selected_color);
    set_vec3(program_faces_, "u_hover", style_.hover_color);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, tex_face_states_);
    glUniform1i(glGetUniformLocation(program_faces_, "u_states"), 0);
    // Faces sit slightly behind their edges so the edges are not half-hidden.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    if (style_.cull_back_faces) glEnable(GL_CULL_FACE);
    glBindVertexArray(vao_faces_);
    glDrawElements(GL_TRIANGLES, GLsizei(3 * draw_triangles_), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  if ((style_.show_edges || style_.mode == ShadeMode::Wire) && draw_lines_) {
    glUseProgram(program_edges_);
    glUniformMatrix4fv(glGetUniformLocation(program_edges_, "u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    set_vec3(program_edges_, "u_color", style_.mode == ShadeMode::Wire ? glm::vec3(0.85f, 0.88f, 0.92f) : style_.edge_color);
    set_vec3(program_edges_, "u_selected", style_.selected_color);
    set_vec3(program_edges_, "u_hover", style_.hover_color);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, tex_edge_states_);
    glUniform1i(glGetUniformLocation(program_edges_, "u_states"), 0);
    glBindVertexArray(vao_edges_);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glDrawElements(GL_LINES, GLsizei(2 * draw_lines_), GL_UNSIGNED_INT, nullptr);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
  }
  // Hidden vertices cost a vertex-shader run each: draw them only when some can show.
  const Highlight& hl = data_.highlight();
  if (draw_vertices_ && (style_.show_vertices || !hl.vertices.empty() || hl.hover_vertex.valid())) {
    glUseProgram(program_points_);
    glUniformMatrix4fv(glGetUniformLocation(program_points_, "u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform1f(glGetUniformLocation(program_points_, "u_size"), style_.point_size);
    glUniform1i(glGetUniformLocation(program_points_, "u_show_all"), style_.show_vertices ? 1 : 0);
    set_vec3(program_points_, "u_color", style_.vertex_color);
    set_vec3(program_points_, "u_selected", style_.selected_color);
    set_vec3(program_points_, "u_hover", style_.hover_color);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, tex_vertex_states_);
    glUniform1i(glGetUniformLocation(program_points_, "u_states"), 0);
    glBindVertexArray(vao_points_);
    glDrawElements(GL_POINTS, GLsizei(draw_vertices_), GL_UNSIGNED_INT, nullptr);
  }
  const size_t nl = overlay_lines_.size() / 6, np = overlay_points_.size() / 6, nc = corner_points_.size() / 6;
  if (nl + np + nc) {
    if (!overlay_uploaded_) {
      // Overlays change with the mesh or style, not with the camera.
      std::vector<float> all;
      all.reserve(overlay_lines_.size() + overlay_points_.size() + corner_points_.size());
      all.insert(all.end(), overlay_lines_.begin(), overlay_lines_.end());
      all.insert(all.end(), overlay_points_.begin(), overlay_points_.end());
      all.insert(all.end(), corner_points_.begin(), corner_points_.end());
      glBindBuffer(GL_ARRAY_BUFFER, vbo_overlay_);
      glBufferData(GL_ARRAY_BUFFER, all.size() * sizeof(float), all.data(), GL_STATIC_DRAW);
      overlay_uploaded_ = true;
    }
    glUseProgram(program_lines_);
    glUniformMatrix4fv(glGetUniformLocation(program_lines_, "u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glBindVertexArray(vao_overlay_);
    glUniform1f(glGetUniformLocation(program_lines_, "u_bias"), 0.0f);
    glUniform1i(glGetUniformLocation(program_lines_, "u_round"), 0);
    if (nl) glDrawArrays(GL_LINES, 0, GLsizei(nl));
    glUniform1i(glGetUniformLocation(program_lines_, "u_round"), 1);
    glUniform1f(glGetUniformLocation(program_lines_, "u_size"), style_.point_size * 0.8f);
    glUniform1f(glGetUniformLocation(program_lines_, "u_bias"), 0.002f);
    if (np) glDrawArrays(GL_POINTS, GLsizei(nl), GLsizei(np));
    glUniform1f(glGetUniformLocation(program_lines_, "u_size"), style_.point_size * 1.2f);
    glUniform1f(glGetUniformLocation(program_lines_, "u_bias"), 0.004f);
    if (nc) glDrawArrays(GL_POINTS, GLsizei(nl + np), GLsizei(nc));
  }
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
