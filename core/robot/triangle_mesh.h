// The neutral mesh type every loader produces and every renderer draws, and mesh file loading.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sb {

// Triangles in metres, z up. normals has one entry per vertex; indices three per triangle.
struct TriangleMesh {
    std::vector<Eigen::Vector3f> vertices;
    std::vector<Eigen::Vector3f> normals;
    std::vector<std::uint32_t> indices;

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Reads STL (ascii or binary), OBJ, DAE and glTF through assimp. A Collada file's <unit> and
// <up_axis> are honoured: the result is in metres with z up. Throws InputError naming the file
// when it is missing, unreadable, or holds no triangles.
TriangleMesh loadMesh(const std::filesystem::path& file);

// loadMesh behind a process-wide cache keyed by the resolved path and modification time, so a
// mesh used by many links (or reloaded robots) is read once. Thread-safe.
std::shared_ptr<const TriangleMesh> cachedMesh(const std::filesystem::path& file);

// An axis-aligned box of the given full extents centred at the origin: drawn in place of a mesh
// that failed to load, so the user sees where it should have been.
TriangleMesh boxMesh(const Eigen::Vector3f& size);

}  // namespace sb
