// FCL shapes for an arm's link visuals, tested against a broad-phase tree of the fixtures.
#include "core/robot/arm_collision.h"

#include <fcl/fcl.h>

namespace sb {
namespace {

using GeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

GeometryPtr fixtureGeometry(const Shape& s) {
    if (s.kind == ShapeKind::Cylinder)
        return std::make_shared<fcl::Cylinderd>(s.radius(), s.height());
    return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
}

// Shrunk by the contact tolerance on every side (a mesh is kept as it is: its bounding volumes
// are tight already, and shrinking triangles has no meaning).
GeometryPtr linkGeometry(const Visual& v) {
    const double t = kArmContactTolerance;
    switch (v.kind) {
        case GeometryKind::Box:
            return std::make_shared<fcl::Boxd>(std::max(v.size.x() - 2 * t, 1e-4),
                                               std::max(v.size.y() - 2 * t, 1e-4),
                                               std::max(v.size.z() - 2 * t, 1e-4));
        case GeometryKind::Cylinder:
            return std::make_shared<fcl::Cylinderd>(std::max(v.radius - t, 1e-4),
                                                    std::max(v.length - 2 * t, 1e-4));
        case GeometryKind::Sphere:
            return std::make_shared<fcl::Sphered>(std::max(v.radius - t, 1e-4));
        case GeometryKind::Mesh:
            break;
    }
    if (!v.mesh || v.mesh->triangleCount() == 0) return nullptr;
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<Eigen::Vector3d> points;
    points.reserve(v.mesh->vertices.size());
    for (const Eigen::Vector3f& p : v.mesh->vertices)
        points.push_back(p.cast<double>().cwiseProduct(v.scale));
    std::vector<fcl::Triangle> triangles;
    for (std::size_t k = 0; k + 2 < v.mesh->indices.size(); k += 3)
        triangles.emplace_back(v.mesh->indices[k], v.mesh->indices[k + 1], v.mesh->indices[k + 2]);
    model->beginModel();
    model->addSubModel(points, triangles);
    model->endModel();
    return model;
}

struct Probe {
    const fcl::CollisionObjectd* fixture = nullptr;
};

bool firstContact(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(a, b, request, result) == 0) return false;
    auto* probe = static_cast<Probe*>(data);
    probe->fixture = a->getUserData() != nullptr ? a : b;  // fixtures carry their index
    return true;
}

}  // namespace

struct ArmCollision::Impl {
    const KinematicChain& chain;
    Eigen::Isometry3d base;
    std::vector<std::string> fixtureNames;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> fixtures;
    struct Part {
        std::size_t link;
        std::string name;
        Eigen::Isometry3d origin;
        std::unique_ptr<fcl::CollisionObjectd> object;
    };
    std::vector<Part> parts;
    fcl::DynamicAABBTreeCollisionManagerd manager;

    Impl(const KinematicChain& c, const KitchenScene& scene)
        : chain(c), base(scene.baseToWorld()) {}
};

ArmCollision::ArmCollision(const KinematicChain& chain, const KitchenScene& scene)
    : impl_(std::make_unique<Impl>(chain, scene)) {
    Impl& m = *impl_;
    std::vector<fcl::CollisionObjectd*> tree;
    for (const Fixture& f : scene.fixtures) {
        m.fixtureNames.push_back(f.name);
        m.fixtures.push_back(
            std::make_unique<fcl::CollisionObjectd>(fixtureGeometry(f.shape), f.pose.isometry()));
        // The user data is 1 + the fixture's index, so a link (no user data) is told apart.
        m.fixtures.back()->setUserData(reinterpret_cast<void*>(m.fixtureNames.size()));
        m.fixtures.back()->computeAABB();
        tree.push_back(m.fixtures.back().get());
    }
    m.manager.registerObjects(tree);
    m.manager.setup();
    for (const KinematicChain::MovingVisual& v : chain.movingVisuals()) {
        const GeometryPtr g = linkGeometry(v.visual);
        if (g)
            m.parts.push_back(
                {v.link, v.name, v.visual.origin, std::make_unique<fcl::CollisionObjectd>(g)});
    }
}

ArmCollision::~ArmCollision() = default;

std::optional<ArmHit> ArmCollision::hit(const Eigen::VectorXd& q) const {
    const Impl& m = *impl_;
    const auto poses = m.chain.linkPoses(q);
    for (const Impl::Part& p : m.parts) {
        p.object->setTransform(m.base * poses[p.link].second * p.origin);
        p.object->computeAABB();
        Probe probe;
        m.manager.collide(p.object.get(), &probe, firstContact);
        if (probe.fixture == nullptr) continue;
        const auto index = reinterpret_cast<std::size_t>(probe.fixture->getUserData()) - 1;
        return ArmHit{p.name, m.fixtureNames[index]};
    }
    return std::nullopt;
}

}  // namespace sb
