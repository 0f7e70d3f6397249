#pragma once
// Triangle meshes: generators for the shapes the scene uses (CPU side, no GL) and the GPU
// buffers they are uploaded into. Vertices are position + normal; mesh coordinates double as
// the pattern coordinates of the fragment shader.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace fg::viewer {

/// Interleaved vertices (px, py, pz, nx, ny, nz) and triangle indices.
struct MeshData {
  std::vector<float> vertices;
  std::vector<uint32_t> indices;

  /// Appends a vertex and returns its index.
  uint32_t add(const Eigen::Vector3f& p, const Eigen::Vector3f& n);
  /// Number of vertices.
  size_t vertex_count() const { return vertices.size() / 6; }
};

/// Unit sphere.
MeshData sphere_mesh(int stacks = 24, int slices = 40);
/// Unit-radius cylinder, z in [-0.5, 0.5], with flat caps.
MeshData cylinder_mesh(int slices = 40);
/// Cone with unit base radius at z = 0 and its apex at z = 1, base capped.
MeshData cone_mesh(int slices = 16);
/// Square of side 2 * half at z = 0, facing +z.
MeshData floor_mesh(float half);
/// Capsule of `radius` along +x from 0 to `length` (the caps included, as in the hand model).
MeshData capsule_mesh(float radius, float length, int slices = 18, int cap_stacks = 5);
/// Torus about z with ring radius 1 and tube radius `tube_ratio`.
MeshData torus_mesh(float tube_ratio, int ring_segments = 72, int tube_segments = 8);
/// Box with the given half extents whose edges are rounded with `radius`.
MeshData rounded_box_mesh(const Eigen::Vector3f& half, float radius);

/// A mesh in GPU buffers (needs a current GL context to create, draw and destroy).
class GpuMesh {
 public:
  GpuMesh() = default;
  /// Uploads the data.
  explicit GpuMesh(const MeshData& data);
  ~GpuMesh();
  GpuMesh(GpuMesh&& o) noexcept;
  GpuMesh& operator=(GpuMesh&& o) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  /// Draws the triangles with the currently bound program.
  void draw() const;

 private:
  void release();
  unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
  int count_ = 0;
};

}  // namespace fg::viewer
