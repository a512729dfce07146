#include "render/label_layer.h"

#include "render/gl.h"
#include "render/gl_program.h"

namespace topmod {

namespace {

// Positions come in pixels (top-left origin) with their window depth.
const char* kLabelVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec2 u_viewport;
out vec2 v_uv;
out vec4 v_color;
void main() {
  gl_Position = vec4(2.0 * a_pos.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_pos.y / u_viewport.y, 2.0 * a_pos.z - 1.0, 1.0);
  v_uv = a_uv;
  v_color = a_color;
}
)";

const char* kLabelFs = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_font;
out vec4 o_color;
void main() {
  if (texture(u_font, v_uv).r < 0.5) discard;
  o_color = v_color;
}
)";

}  // namespace

bool LabelLayer::init(std::string* error) {
  std::string log;
  program_ = link_program(kLabelVs, kLabelFs, &log);
  if (!program_) {
    if (error) *error = "label shader: " + log;
    return false;
  }
  u_viewport_ = glGetUniformLocation(program_, "u_viewport");
  u_font_ = glGetUniformLocation(program_, "u_font");

  const FontAtlas atlas = font_atlas();
  glGenTextures(1, &font_);
  glBindTexture(GL_TEXTURE_2D, font_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // the atlas rows are not a multiple of 4 bytes
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width, atlas.height, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.texels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);

  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  constexpr int stride = 9 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, (void*)(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, (void*)(5 * sizeof(float)));
  glBindVertexArray(0);
  quads_valid_ = false;
  return true;
}

void LabelLayer::release() {
  if (!program_) return;
  glDeleteProgram(program_);
  glDeleteTextures(1, &font_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
  program_ = vao_ = vbo_ = font_ = 0;
  quads_valid_ = false;
}

void LabelLayer::set_mesh(const Mesh& mesh, const LabelOptions& options) {
  anchors_ = label_anchors(mesh, options);
  anchors_valid_ = true;
  quads_valid_ = false;
}

void LabelLayer::clear() {
  anchors_ = {};
  anchors_valid_ = false;
  quads_valid_ = false;
  drawn_ = 0;
}

void LabelLayer::draw(const Camera& cam, const LabelOptions& options, int scale, const LabelColors& colors) {
  if (!program_ || !anchors_valid_) return;
  const glm::dmat4 vp = cam.view_projection();
  if (!quads_valid_ || vp != quads_vp_ || cam.width != quads_w_ || cam.height != quads_h_ || scale != quads_scale_ ||
      !(options == quads_options_) || !(colors == quads_colors_)) {
    const std::vector<Label> labels = layout_labels(anchors_, cam, options);
    std::vector<float> quads;
    label_quads(labels, scale, options.prefix, colors, quads);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, quads.size() * sizeof(float), quads.data(), GL_DYNAMIC_DRAW);
    vertices_ = quads.size() / 9;
    drawn_ = labels.size();
    quads_valid_ = true;
    quads_vp_ = vp;
    quads_w_ = cam.width;
    quads_h_ = cam.height;
    quads_scale_ = scale;
    quads_options_ = options;
    quads_colors_ = colors;
  }
  if (!vertices_) return;
  glUseProgram(program_);
  glUniform2f(u_viewport_, float(cam.width), float(cam.height));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, font_);
  glUniform1i(u_font_, 0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices_));
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace topmod
