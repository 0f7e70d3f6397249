#include "app/viewer/gl/mesh.h"

#include <cmath>
#include <utility>

#include <epoxy/gl.h>

namespace fg::viewer {

namespace {

using Eigen::Vector3f;
constexpr float kPi = 3.14159265358979f;

// Triangles of a (rows+1) x (cols+1) vertex grid whose first vertex is `base`.
void grid(MeshData& m, uint32_t base, int rows, int cols) {
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const uint32_t a = base + i * (cols + 1) + j, b = a + 1, c = a + (cols + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  }
}

// A flat disc at height z facing `sign` (±1) along z.
void disc(MeshData& m, int slices, float z, float sign) {
  const uint32_t centre = m.add(Vector3f(0, 0, z), Vector3f(0, 0, sign));
  for (int j = 0; j <= slices; ++j) {
    const float a = 2 * kPi * j / slices;
    m.add(Vector3f(std::cos(a), std::sin(a), z), Vector3f(0, 0, sign));
  }
  for (int j = 0; j < slices; ++j)
    m.indices.insert(m.indices.end(), {centre, centre + 1 + j, centre + 2 + j});
}

}  // namespace

uint32_t MeshData::add(const Vector3f& p, const Vector3f& n) {
  vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  return static_cast<uint32_t>(vertex_count() - 1);
}

MeshData sphere_mesh(int stacks, int slices) {
  MeshData m;
  for (int i = 0; i <= stacks; ++i) {
    const float t = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const float p = 2 * kPi * j / slices;
      const Vector3f n(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
      m.add(n, n);
    }
  }
  grid(m, 0, stacks, slices);
  return m;
}

MeshData cylinder_mesh(int slices) {
  MeshData m;
  for (int i = 0; i <= 1; ++i) {
    for (int j = 0; j <= slices; ++j) {
      const float a = 2 * kPi * j / slices;
      const Vector3f n(std::cos(a), std::sin(a), 0);
      m.add(Vector3f(n.x(), n.y(), i == 0 ? 0.5f : -0.5f), n);
    }
  }
  grid(m, 0, 1, slices);
  disc(m, slices, 0.5f, 1);
  disc(m, slices, -0.5f, -1);
  return m;
}

MeshData cone_mesh(int slices) {
  MeshData m;
  for (int i = 0; i <= 1; ++i) {
    for (int j = 0; j <= slices; ++j) {
      const float a = 2 * kPi * j / slices;
      const Vector3f n = Vector3f(std::cos(a), std::sin(a), 1).normalized();
      m.add(i == 0 ? Vector3f(0, 0, 1) : Vector3f(std::cos(a), std::sin(a), 0), n);
    }
  }
  grid(m, 0, 1, slices);
  disc(m, slices, 0, -1);
  return m;
}

MeshData floor_mesh(float half) {
  MeshData m;
  const Vector3f up(0, 0, 1);
  m.add(Vector3f(-half, -half, 0), up);
  m.add(Vector3f(half, -half, 0), up);
  m.add(Vector3f(-half, half, 0), up);
  m.add(Vector3f(half, half, 0), up);
  m.indices = {0, 1, 2, 2, 1, 3};
  return m;
}

MeshData capsule_mesh(float radius, float length, int slices, int cap_stacks) {
  // A sphere split at its equator, the two halves pushed apart to the caps' centres. The pole
  // axis is +x; the equator ring appears twice, once per half, which makes the cylinder band.
  MeshData m;
  const float tip = length - radius, base = radius;
  int rows = 0;
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i <= cap_stacks; ++i) {
      const float t = (half == 0 ? 0.0f : kPi / 2) + (kPi / 2) * i / cap_stacks;
      const float cx = half == 0 ? tip : base;
      for (int j = 0; j <= slices; ++j) {
        const float p = 2 * kPi * j / slices;
        const Vector3f n(std::cos(t), std::sin(t) * std::cos(p), std::sin(t) * std::sin(p));
        m.add(Vector3f(cx, 0, 0) + radius * n, n);
      }
      ++rows;
    }
  }
  grid(m, 0, rows - 1, slices);
  return m;
}

MeshData torus_mesh(float tube_ratio, int ring_segments, int tube_segments) {
  MeshData m;
  for (int i = 0; i <= ring_segments; ++i) {
    const float u = 2 * kPi * i / ring_segments;
    const Vector3f radial(std::cos(u), std::sin(u), 0);
    for (int j = 0; j <= tube_segments; ++j) {
      const float v = 2 * kPi * j / tube_segments;
      const Vector3f n = std::cos(v) * radial + std::sin(v) * Vector3f::UnitZ();
      m.add(radial + tube_ratio * n, n);
    }
  }
  grid(m, 0, ring_segments, tube_segments);
  return m;
}

MeshData rounded_box_mesh(const Vector3f& half, float radius) {
  // Each face is a grid on the sharp box; a point p maps to q + r * normalize(p - q) with q = p
  // clamped to the inner box. The grid lines near the edges are spaced so the rounded band gets
  // evenly spread normals (tan spacing), the flat middle needs few lines.
  MeshData m;
  const Vector3f inner = half - Vector3f::Constant(radius);
  const auto coords = [&](int axis) {
    std::vector<float> c;
    const int band = 3;
    for (int k = band; k >= 1; --k)
      c.push_back(-inner[axis] - radius * std::tan(kPi / 4 * k / band));
    c.push_back(-inner[axis]);
    c.push_back(0);
    c.push_back(inner[axis]);
    for (int k = 1; k <= band; ++k)
      c.push_back(inner[axis] + radius * std::tan(kPi / 4 * k / band));
    return c;
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      // In-plane axes b, c with b x c = sign * e_axis, so triangles face outward.
      int b = (axis + 1) % 3, c = (axis + 2) % 3;
      if (sign < 0) std::swap(b, c);
      const std::vector<float> cb = coords(b), cc = coords(c);
      const uint32_t base = static_cast<uint32_t>(m.vertex_count());
      for (float vb : cb) {
        for (float vc : cc) {
          Vector3f p;
          p[axis] = sign * half[axis];
          p[b] = vb;
          p[c] = vc;
          const Vector3f q = p.cwiseMax(-inner).cwiseMin(inner);
          const Vector3f n = (p - q).normalized();
          m.add(q + radius * n, n);
        }
      }
      grid(m, base, static_cast<int>(cb.size()) - 1, static_cast<int>(cc.size()) - 1);
    }
  }
  return m;
}

GpuMesh::GpuMesh(const MeshData& data) : count_(static_cast<int>(data.indices.size())) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, data.vertices.size() * sizeof(float), data.vertices.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, data.indices.size() * sizeof(uint32_t), data.indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() { release(); }

GpuMesh::GpuMesh(GpuMesh&& o) noexcept { *this = std::move(o); }

GpuMesh& GpuMesh::operator=(GpuMesh&& o) noexcept {
  if (this != &o) {
    release();
    std::swap(vao_, o.vao_);
    std::swap(vbo_, o.vbo_);
    std::swap(ebo_, o.ebo_);
    std::swap(count_, o.count_);
  }
  return *this;
}

void GpuMesh::release() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ebo_) glDeleteBuffers(1, &ebo_);
  vao_ = vbo_ = ebo_ = 0;
  count_ = 0;
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace fg::viewer
