// Triangles for the description's shapes and tubes, shared by every renderer.
#include <cmath>

#include "core/render/scene_description.h"

namespace sb {
namespace {

TriangleMesh cylinder(float radius, float halfHeight, int segments) {
    TriangleMesh m;
    auto ring = [&](int i) {
        const float a =
            2.0F * static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(segments);
        return Eigen::Vector3f(std::cos(a), std::sin(a), 0.0F);
    };
    for (int i = 0; i < segments; ++i) {
        const Eigen::Vector3f p = ring(i), q = ring(i + 1);
        const Eigen::Vector3f top(0, 0, halfHeight), bottom(0, 0, -halfHeight);
        // Side: smooth normals per vertex.
        const auto base = static_cast<std::uint32_t>(m.vertices.size());
        for (const Eigen::Vector3f& r : {p, q}) {
            m.vertices.push_back(radius * r + bottom);
            m.normals.push_back(r);
            m.vertices.push_back(radius * r + top);
            m.normals.push_back(r);
        }
        m.indices.insert(m.indices.end(), {base, base + 2, base + 3, base, base + 3, base + 1});
        // Caps as fans, each triangle with its own vertices to keep flat normals.
        for (float sign : {1.0F, -1.0F}) {
            const auto c = static_cast<std::uint32_t>(m.vertices.size());
            const Eigen::Vector3f z(0, 0, sign * halfHeight), n(0, 0, sign);
            m.vertices.insert(m.vertices.end(), {z, radius * p + z, radius * q + z});
            m.normals.insert(m.normals.end(), {n, n, n});
            if (sign > 0) {
                m.indices.insert(m.indices.end(), {c, c + 1, c + 2});
            } else {
                m.indices.insert(m.indices.end(), {c, c + 2, c + 1});
            }
        }
    }
    return m;
}

TriangleMesh sphere(float radius, int segments) {
    TriangleMesh m;
    const int rings = std::max(2, segments / 2);
    for (int r = 0; r <= rings; ++r) {
        const float theta = static_cast<float>(M_PI) * static_cast<float>(r) / rings;
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0F * static_cast<float>(M_PI) * static_cast<float>(s) / segments;
            const Eigen::Vector3f n(std::sin(theta) * std::cos(phi),
                                    std::sin(theta) * std::sin(phi), std::cos(theta));
            m.vertices.push_back(radius * n);
            m.normals.push_back(n);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
        for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
            const std::uint32_t a = r * row + s, b = a + row;
            // At the poles one triangle of each quad has no area: leave it out.
            if (r + 1 < static_cast<std::uint32_t>(rings)) {
                m.indices.insert(m.indices.end(), {a, b, b + 1});
            }
            if (r > 0) m.indices.insert(m.indices.end(), {a, b + 1, a + 1});
        }
    }
    return m;
}

TriangleMesh scaled(const TriangleMesh& in, const Eigen::Vector3f& scale) {
    TriangleMesh m = in;
    const Eigen::Vector3f inverse = scale.cwiseInverse();
    for (Eigen::Vector3f& v : m.vertices) v = v.cwiseProduct(scale);
    // Normals transform with the inverse scale.
    for (Eigen::Vector3f& n : m.normals) n = n.cwiseProduct(inverse).normalized();
    return m;
}

// Any unit vector perpendicular to d.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& d) {
    const Eigen::Vector3d other =
        std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return d.cross(other).normalized();
}

}  // namespace

TriangleMesh triangulate(const DrawShape& shape, int segments) {
    const Eigen::Vector3f size = shape.size.cast<float>();
    switch (shape.kind) {
        case DrawShapeKind::Box:
            return boxMesh(size);
        case DrawShapeKind::Cylinder:
            return cylinder(0.5F * size.x(), 0.5F * size.z(), segments);
        case DrawShapeKind::Sphere:
            return sphere(0.5F * size.x(), segments);
        case DrawShapeKind::Mesh:
            return shape.mesh ? scaled(*shape.mesh, size) : TriangleMesh{};
    }
    return {};
}

TriangleMesh triangulate(const Tube& tube, int segments) {
    TriangleMesh m;
    const std::size_t n = std::min(tube.points.size(), tube.radii.size());
    if (n < 2) return m;
    // Rings carried along the path (parallel transport), so the tube does not twist.
    Eigen::Vector3d previousDir = (tube.points[1] - tube.points[0]).normalized();
    Eigen::Vector3d side = perpendicular(previousDir);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d ahead = tube.points[std::min(i + 1, n - 1)];
        const Eigen::Vector3d behind = tube.points[i == 0 ? 0 : i - 1];
        Eigen::Vector3d dir = ahead - behind;
        dir = dir.norm() > 1e-12 ? dir.normalized() : previousDir;
        side = (side - side.dot(dir) * dir);
        side = side.norm() > 1e-9 ? side.normalized() : perpendicular(dir);
        const Eigen::Vector3d other = dir.cross(side);
        previousDir = dir;
        for (int s = 0; s < segments; ++s) {
            const double a = 2.0 * M_PI * s / segments;
            const Eigen::Vector3d normal = std::cos(a) * side + std::sin(a) * other;
            m.vertices.push_back((tube.points[i] + tube.radii[i] * normal).cast<float>());
            m.normals.push_back(normal.cast<float>());
        }
    }
    const auto ring = static_cast<std::uint32_t>(segments);
    for (std::uint32_t i = 0; i + 1 < n; ++i) {
        for (std::uint32_t s = 0; s < ring; ++s) {
            const std::uint32_t a = i * ring + s, b = i * ring + (s + 1) % ring;
            m.indices.insert(m.indices.end(), {a, b, b + ring, a, b + ring, a + ring});
        }
    }
    return m;
}

}  // namespace sb
