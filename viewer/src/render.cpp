#include "render.h"

#include <cmath>
#include <cstdio>

#include <stb_image_write.h>

#include "ssv/io/atomic_file.h"
#include "ssv/viewer/tessellate.h"

namespace ssv::viewer {

namespace {

const char* kLitVS = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNrm;
layout(location = 2) in vec4 aCol;
uniform mat4 uModel;
uniform mat4 uViewProj;
out vec3 vWorld;
out vec3 vNrm;
out vec4 vCol;
void main() {
  vec4 w = uModel * vec4(aPos, 1.0);
  vWorld = w.xyz;
  vNrm = mat3(uModel) * aNrm;
  vCol = aCol;
  gl_Position = uViewProj * w;
}
)";

const char* kLitFS = R"(#version 330 core
in vec3 vWorld;
in vec3 vNrm;
in vec4 vCol;
uniform vec3 uEye;
uniform vec3 uKeyDir;
uniform float uAlphaScale;
out vec4 fragColor;
void main() {
  vec3 n = normalize(vNrm);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vWorld);
  vec3 l = normalize(uKeyDir);
  float hemi = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.20, 0.19, 0.18), vec3(0.32, 0.34, 0.38), hemi);
  float key = max(dot(n, l), 0.0) * 0.65;
  float head = max(dot(n, v), 0.0) * 0.35;
  vec3 h = normalize(l + v);
  float spec = pow(max(dot(n, h), 0.0), 40.0) * 0.18;
  vec3 c = vCol.rgb * (ambient + key + head) + vec3(spec);
  fragColor = vec4(c, vCol.a * uAlphaScale);
}
)";

const char* kFlatVS = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec4 aCol;
uniform mat4 uMVP;
uniform float uPointSize;
out vec4 vCol;
void main() {
  vCol = aCol;
  gl_Position = uMVP * vec4(aPos, 1.0);
  gl_PointSize = uPointSize;
}
)";

const char* kFlatFS = R"(#version 330 core
in vec4 vCol;
out vec4 fragColor;
void main() { fragColor = vCol; }
)";

GLuint compile(GLenum type, const char* src, std::string* error) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    *error = std::string("shader compile failed: ") + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

GLuint link(const char* vs, const char* fs, std::string* error) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs, error);
  if (!v) return 0;
  const GLuint f = compile(GL_FRAGMENT_SHADER, fs, error);
  if (!f) return 0;
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof(log), nullptr, log);
    *error = std::string("shader link failed: ") + log;
    return 0;
  }
  return p;
}

void setupTriangleLayout() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, nrm)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, col)));
}

void setupLineLayout() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(offsetof(LineVertex, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(offsetof(LineVertex, col)));
}

template <class V>
void uploadInto(GpuBuffer* b, const std::vector<V>& v, void (*layout)()) {
  if (!b->vao) {
    glGenVertexArrays(1, &b->vao);
    glGenBuffers(1, &b->vbo);
    glBindVertexArray(b->vao);
    glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
    layout();
  }
  glBindVertexArray(b->vao);
  glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(V)), v.data(), GL_DYNAMIC_DRAW);
  b->count = static_cast<int>(v.size());
  glBindVertexArray(0);
}

void put(float* dst, const Vec3& v) {
  dst[0] = static_cast<float>(v.x());
  dst[1] = static_cast<float>(v.y());
  dst[2] = static_cast<float>(v.z());
}

}  // namespace

void GpuBuffer::destroy() {
  if (vbo) glDeleteBuffers(1, &vbo);
  if (vao) glDeleteVertexArrays(1, &vao);
  vao = vbo = 0;
  count = 0;
}

GpuBuffer uploadTriangles(const std::vector<Vertex>& v) {
  GpuBuffer b;
  uploadInto(&b, v, &setupTriangleLayout);
  return b;
}
GpuBuffer uploadLines(const std::vector<LineVertex>& v) {
  GpuBuffer b;
  uploadInto(&b, v, &setupLineLayout);
  return b;
}
void updateTriangles(GpuBuffer* b, const std::vector<Vertex>& v) { uploadInto(b, v, &setupTriangleLayout); }
void updateLines(GpuBuffer* b, const std::vector<LineVertex>& v) { uploadInto(b, v, &setupLineLayout); }

std::vector<Vertex> meshSoup(const TriangleMesh& mesh, const std::vector<Color>& triColor) {
  const std::vector<Vec3> normals = vertexNormals(mesh);
  std::vector<Vertex> out;
  out.reserve(static_cast<std::size_t>(mesh.numTriangles()) * 3);
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Color& c = triColor.size() == 1 ? triColor[0]
                     : static_cast<std::size_t>(t) < triColor.size() ? triColor[static_cast<std::size_t>(t)]
                                                                      : kMeshGrey;
    for (int k = 0; k < 3; ++k) {
      Vertex v{};
      const int i = mesh.triangles[t][k];
      put(v.pos, mesh.vertices[static_cast<std::size_t>(i)]);
      put(v.nrm, normals[static_cast<std::size_t>(i)]);
      for (int j = 0; j < 4; ++j) v.col[j] = c[static_cast<std::size_t>(j)];
      out.push_back(v);
    }
  }
  return out;
}

std::vector<Vertex> ssvSoup(const std::vector<SSV>& ssvs, const std::vector<Color>& colors, int segments) {
  std::vector<Vertex> out;
  for (std::size_t s = 0; s < ssvs.size(); ++s) {
    const Color& c = colors.empty() ? kSSVBlue : colors.size() == 1 ? colors[0] : colors[s % colors.size()];
    const ShadedMesh m = tessellateSSV(ssvs[s], segments);
    for (const auto& tri : m.triangles)
      for (int k = 0; k < 3; ++k) {
        Vertex v{};
        put(v.pos, m.positions[static_cast<std::size_t>(tri[k])]);
        put(v.nrm, m.normals[static_cast<std::size_t>(tri[k])]);
        for (int j = 0; j < 4; ++j) v.col[j] = c[static_cast<std::size_t>(j)];
        out.push_back(v);
      }
  }
  return out;
}

Color regionColor(int label) {
  if (label < 0) return {0.5f, 0.5f, 0.5f, 1.0f};
  const double h = std::fmod(0.13 + 0.618033988749895 * label, 1.0) * 6.0;
  const double s = label % 2 ? 0.55 : 0.75, v = label % 3 == 2 ? 0.80 : 0.95;
  const int i = static_cast<int>(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i % 6) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), 1.0f};
}

Mat4f toFloat(const approx::Mat4& m) { return m.cast<float>(); }

Mat4f poseMatrix(const Transform& x) {
  Mat4f m = Mat4f::Identity();
  m.block<3, 3>(0, 0) = x.R.cast<float>();
  m.block<3, 1>(0, 3) = x.p.cast<float>();
  return m;
}

bool Renderer::init(std::string* error) {
  lit_ = link(kLitVS, kLitFS, error);
  if (!lit_) return false;
  flat_ = link(kFlatVS, kFlatFS, error);
  if (!flat_) return false;
  return true;
}

void Renderer::destroy() {
  grid_.destroy();
  if (lit_) glDeleteProgram(lit_);
  if (flat_) glDeleteProgram(flat_);
  lit_ = flat_ = 0;
}

void Renderer::drawTriangles(const GpuBuffer& b, const Mat4f& model, const approx::Camera& cam,
                             bool translucent, float alphaScale) {
  if (!b.count) return;
  glUseProgram(lit_);
  const Mat4f vp = toFloat(cam.projection() * cam.view());
  glUniformMatrix4fv(glGetUniformLocation(lit_, "uModel"), 1, GL_FALSE, model.data());
  glUniformMatrix4fv(glGetUniformLocation(lit_, "uViewProj"), 1, GL_FALSE, vp.data());
  const Vec3 key = (cam.trueUp() * 0.8 + cam.right() * 0.5 - cam.forward() * 0.6).normalized();
  glUniform3f(glGetUniformLocation(lit_, "uEye"), float(cam.eye.x()), float(cam.eye.y()), float(cam.eye.z()));
  glUniform3f(glGetUniformLocation(lit_, "uKeyDir"), float(key.x()), float(key.y()), float(key.z()));
  glUniform1f(glGetUniformLocation(lit_, "uAlphaScale"), alphaScale);
  glBindVertexArray(b.vao);
  glEnable(GL_DEPTH_TEST);
  if (translucent) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glDrawArrays(GL_TRIANGLES, 0, b.count);
    glCullFace(GL_BACK);
    glDrawArrays(GL_TRIANGLES, 0, b.count);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  } else {
    glDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, 0, b.count);
  }
  glBindVertexArray(0);
}

void Renderer::drawLines(const GpuBuffer& b, const Mat4f& mvp, float width) {
  if (!b.count) return;
  glUseProgram(flat_);
  glUniformMatrix4fv(glGetUniformLocation(flat_, "uMVP"), 1, GL_FALSE, mvp.data());
  glUniform1f(glGetUniformLocation(flat_, "uPointSize"), 1.0f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(width);
  glBindVertexArray(b.vao);
  glDrawArrays(GL_LINES, 0, b.count);
  glBindVertexArray(0);
  glLineWidth(1.0f);
  glDisable(GL_BLEND);
}

void Renderer::drawPoints(const GpuBuffer& b, const Mat4f& mvp, float size) {
  if (!b.count) return;
  glUseProgram(flat_);
  glUniformMatrix4fv(glGetUniformLocation(flat_, "uMVP"), 1, GL_FALSE, mvp.data());
  glUniform1f(glGetUniformLocation(flat_, "uPointSize"), size);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(b.vao);
  glDrawArrays(GL_POINTS, 0, b.count);
  glBindVertexArray(0);
}

void Renderer::drawGrid(const approx::Camera& cam, double cx, double cz, double height, double extent) {
  // A 20 × 20 grid with a "nice" spacing (1, 2 or 5 × 10^k).
  const double raw = 2.0 * extent / 20.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / p < 2 ? p : raw / p < 5 ? 2 * p : 5 * p;
  const int n = static_cast<int>(std::ceil(extent / step));
  const double x0 = std::round(cx / step) * step, z0 = std::round(cz / step) * step;
  std::vector<LineVertex> v;
  for (int i = -n; i <= n; ++i) {
    const float a = i == 0 ? 0.55f : (i % 5 == 0 ? 0.38f : 0.22f);
    const Color c{0.75f, 0.75f, 0.78f, a};
    auto add = [&](double x, double z) {
      LineVertex lv{{float(x), float(height), float(z)}, {c[0], c[1], c[2], c[3]}};
      v.push_back(lv);
    };
    add(x0 + i * step, z0 - n * step);
    add(x0 + i * step, z0 + n * step);
    add(x0 - n * step, z0 + i * step);
    add(x0 + n * step, z0 + i * step);
  }
  updateLines(&grid_, v);
  glEnable(GL_DEPTH_TEST);
  drawLines(grid_, toFloat(cam.projection() * cam.view()));
}

bool OffscreenTarget::create(int w, int h) {
  width = w;
  height = h;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ok;
}

void OffscreenTarget::destroy() {
  if (depth) glDeleteRenderbuffers(1, &depth);
  if (color) glDeleteRenderbuffers(1, &color);
  if (fbo) glDeleteFramebuffers(1, &fbo);
  fbo = color = depth = 0;
}

std::vector<unsigned char> OffscreenTarget::read() const {
  std::vector<unsigned char> px(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  // Flip to top-to-bottom rows.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<unsigned char> out(px.size());
  for (int y = 0; y < height; ++y)
    std::copy(px.begin() + static_cast<std::ptrdiff_t>(row * y), px.begin() + static_cast<std::ptrdiff_t>(row * (y + 1)),
              out.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)));
  return out;
}

bool writePng(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba, std::string* error) {
  std::string bytes;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(sink, &bytes, w, h, 4, rgba.data(), w * 4)) {
    *error = path + ": PNG encoding failed";
    return false;
  }
  const Status s = io::writeFileAtomic(path, bytes);
  if (!s) {
    *error = s.error();
    return false;
  }
  return true;
}

}  // namespace ssv::viewer
