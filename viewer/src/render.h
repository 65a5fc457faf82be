#pragma once
// Internal: a tiny OpenGL 3.3 core renderer (lit triangle soups, lines, points) and the
// off-screen framebuffer used for screenshots.
#include <array>
#include <string>
#include <vector>

#include "gl.h"
#include "ssv/approx/camera.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::viewer {

using Color = std::array<float, 4>;

inline constexpr Color kMeshGrey{0.62f, 0.62f, 0.64f, 1.0f};
inline constexpr Color kSSVBlue{0.08f, 0.30f, 1.0f, 0.55f};

struct Vertex {
  float pos[3];
  float nrm[3];
  float col[4];
};

struct LineVertex {
  float pos[3];
  float col[4];
};

/// A vertex array on the GPU (triangles or lines).
struct GpuBuffer {
  GLuint vao = 0, vbo = 0;
  int count = 0;
  void destroy();
};

GpuBuffer uploadTriangles(const std::vector<Vertex>& v);
GpuBuffer uploadLines(const std::vector<LineVertex>& v);
/// Replaces the contents (re-allocates as needed).
void updateTriangles(GpuBuffer* b, const std::vector<Vertex>& v);
void updateLines(GpuBuffer* b, const std::vector<LineVertex>& v);

/// Triangle soup of a mesh with smooth vertex normals; `triangleColor` per triangle (or one
/// colour for all when it has size 1).
std::vector<Vertex> meshSoup(const TriangleMesh& mesh, const std::vector<Color>& triangleColor);
/// Tessellated SSVs, one colour each (or one for all).
std::vector<Vertex> ssvSoup(const std::vector<SSV>& ssvs, const std::vector<Color>& colors,
                            int segments = 32);
/// Distinct, deterministic region colour (golden-ratio hue walk).
Color regionColor(int label);

/// 4×4 float matrix, column-major as OpenGL expects.
using Mat4f = Eigen::Matrix4f;
Mat4f toFloat(const approx::Mat4& m);
Mat4f poseMatrix(const Transform& x);

class Renderer {
 public:
  bool init(std::string* error);
  void destroy();
  /// Lit triangles; `translucent` draws back faces then front faces, blended, no depth write.
  void drawTriangles(const GpuBuffer& b, const Mat4f& model, const approx::Camera& cam,
                     bool translucent, float alphaScale = 1.0f);
  /// Lines / points with a full matrix (world → clip, or identity for NDC overlays).
  void drawLines(const GpuBuffer& b, const Mat4f& mvp, float width = 1.0f);
  void drawPoints(const GpuBuffer& b, const Mat4f& mvp, float size);
  /// Ground grid on the plane y = `height`, centred at (cx, cz), `extent` half-size.
  void drawGrid(const approx::Camera& cam, double cx, double cz, double height, double extent);

 private:
  GLuint lit_ = 0, flat_ = 0;
  GpuBuffer grid_;
};

/// Colour + depth framebuffer for off-screen rendering and screenshots.
struct OffscreenTarget {
  GLuint fbo = 0, color = 0, depth = 0;
  int width = 0, height = 0;
  bool create(int w, int h);
  void destroy();
  /// RGBA8 rows top to bottom.
  std::vector<unsigned char> read() const;
};

/// Writes RGBA8 top-to-bottom rows as PNG (stb_image_write). Errors name the path.
bool writePng(const std::string& path, int w, int h, const std::vector<unsigned char>& rgba,
              std::string* error);

}  // namespace ssv::viewer
