// FCL-backed collision world: fixtures and resting objects in a dynamic AABB tree, queried
// with the gripper parts and with moving objects.
#include "core/sim/collision.h"

#include <fcl/fcl.h>

namespace sb {
namespace {

using GeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

// Tag stored as FCL user data so a callback knows what it touched.
struct Tag {
    enum class Kind { Fixture, Object, Query } kind = Kind::Fixture;
    int index = -1;
};

GeometryPtr makeGeometry(const Shape& s, double shrink) {
    if (s.kind == ShapeKind::Cylinder) {
        return std::make_shared<fcl::Cylinderd>(s.radius() - shrink, s.height() - 2.0 * shrink);
    }
    const Eigen::Vector3d e = s.size - Eigen::Vector3d::Constant(2.0 * shrink);
    return std::make_shared<fcl::Boxd>(e.x(), e.y(), e.z());
}

// FCL shapes are centered; our objects have their frame at the bottom center.
Eigen::Isometry3d objectCenter(const Eigen::Isometry3d& pose, const Shape& s) {
    return pose * Eigen::Translation3d(0.0, 0.0, 0.5 * s.height());
}

struct Query {
    const Tag* self = nullptr;  // object to ignore
    const Tag* hit = nullptr;
    fcl::CollisionRequestd request;
};

bool firstContact(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto* q = static_cast<Query*>(data);
    const auto* ta = static_cast<const Tag*>(a->getUserData());
    const auto* tb = static_cast<const Tag*>(b->getUserData());
    const Tag* other = ta->kind == Tag::Kind::Query ? tb : ta;
    if (other == q->self) return false;
    fcl::CollisionResultd result;
    if (fcl::collide(a, b, q->request, result) > 0) {
        q->hit = other;
        return true;
    }
    return false;
}

}  // namespace

struct CollisionWorld::Impl {
    const KitchenScene& scene;
    std::vector<Tag> fixtureTags, objectTags;
    Tag queryTag{Tag::Kind::Query, -1};
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> fixtures, objects, objectQueries,
        heldQueries;
    std::vector<bool> inTree;
    struct Part {
        std::unique_ptr<fcl::CollisionObjectd> object;
        Eigen::Isometry3d offset;  // in the gripper frame
    };
    std::vector<Part> gripper;
    fcl::DynamicAABBTreeCollisionManagerd manager;

    explicit Impl(const KitchenScene& s) : scene(s) {}

    std::optional<CollisionHit> query(fcl::CollisionObjectd& probe, const Tag* self) const {
        Query q;
        q.self = self;
        manager.collide(&probe, &q, firstContact);
        if (q.hit == nullptr) return std::nullopt;
        CollisionHit hit;
        hit.index = q.hit->index;
        if (q.hit->kind == Tag::Kind::Fixture) {
            hit.kind = CollisionHit::Kind::Fixture;
            hit.name = scene.fixtures[hit.index].name;
        } else {
            hit.kind = CollisionHit::Kind::Object;
            hit.name = scene.objects[hit.index].name;
        }
        return hit;
    }

    std::optional<CollisionHit> probe(fcl::CollisionObjectd& q, int i,
                                      const Eigen::Isometry3d& pose) const {
        q.setTransform(objectCenter(pose, scene.objects[i].shape));
        q.computeAABB();
        return query(q, &objectTags[i]);
    }

    void addGripperPart(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
        Part p;
        p.object = std::make_unique<fcl::CollisionObjectd>(
            std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()));
        p.object->setUserData(&queryTag);
        p.offset = Eigen::Isometry3d(Eigen::Translation3d(center));
        gripper.push_back(std::move(p));
    }
};

CollisionWorld::CollisionWorld(const KitchenScene& scene) : impl_(std::make_unique<Impl>(scene)) {
    Impl& m = *impl_;
    const std::size_t nf = scene.fixtures.size(), no = scene.objects.size();
    m.fixtureTags.resize(nf);
    m.objectTags.resize(no);
    std::vector<fcl::CollisionObjectd*> initial;
    for (std::size_t i = 0; i < nf; ++i) {
        const Fixture& f = scene.fixtures[i];
        m.fixtureTags[i] = {Tag::Kind::Fixture, static_cast<int>(i)};
        auto obj =
            std::make_unique<fcl::CollisionObjectd>(makeGeometry(f.shape, 0.0), f.pose.isometry());
        obj->setUserData(&m.fixtureTags[i]);
        obj->computeAABB();
        initial.push_back(obj.get());
        m.fixtures.push_back(std::move(obj));
    }
    for (std::size_t i = 0; i < no; ++i) {
        m.objectTags[i] = {Tag::Kind::Object, static_cast<int>(i)};
        const GeometryPtr g = makeGeometry(scene.objects[i].shape, kCollisionSkin);
        m.objects.push_back(std::make_unique<fcl::CollisionObjectd>(g));
        m.objects.back()->setUserData(&m.objectTags[i]);
        m.objectQueries.push_back(std::make_unique<fcl::CollisionObjectd>(g));
        m.objectQueries.back()->setUserData(&m.queryTag);
        m.heldQueries.push_back(std::make_unique<fcl::CollisionObjectd>(
            makeGeometry(scene.objects[i].shape, kHeldContactTolerance)));
        m.heldQueries.back()->setUserData(&m.queryTag);
    }
    m.inTree.assign(no, false);
    m.manager.registerObjects(initial);
    m.manager.setup();

    const GripperSpec& g = scene.gripper;
    const double fingerX = 0.5 * (g.opening + g.finger.x());
    m.addGripperPart(g.finger, Eigen::Vector3d(fingerX, 0.0, 0.0));
    m.addGripperPart(g.finger, Eigen::Vector3d(-fingerX, 0.0, 0.0));
    m.addGripperPart(g.palm, Eigen::Vector3d(0.0, 0.0, -0.5 * (g.finger.z() + g.palm.z())));
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::setObject(int i, const Pose* pose) {
    Impl& m = *impl_;
    fcl::CollisionObjectd& obj = *m.objects[i];
    if (pose == nullptr) {
        if (m.inTree[i]) m.manager.unregisterObject(&obj);
        m.inTree[i] = false;
        return;
    }
    obj.setTransform(objectCenter(pose->isometry(), m.scene.objects[i].shape));
    obj.computeAABB();
    if (m.inTree[i]) {
        m.manager.update(&obj);
    } else {
        m.manager.registerObject(&obj);
        m.inTree[i] = true;
    }
}

void CollisionWorld::removeAllObjects() {
    for (std::size_t i = 0; i < impl_->objects.size(); ++i) setObject(static_cast<int>(i), nullptr);
}

std::optional<CollisionHit> CollisionWorld::gripperHit(const Eigen::Isometry3d& tcp) const {
    for (const Impl::Part& p : impl_->gripper) {
        p.object->setTransform(tcp * p.offset);
        p.object->computeAABB();
        if (auto hit = impl_->query(*p.object, nullptr)) return hit;
    }
    return std::nullopt;
}

std::optional<CollisionHit> CollisionWorld::objectHit(int i, const Eigen::Isometry3d& pose) const {
    return impl_->probe(*impl_->objectQueries[i], i, pose);
}

std::optional<CollisionHit> CollisionWorld::heldObjectHit(int i,
                                                          const Eigen::Isometry3d& pose) const {
    return impl_->probe(*impl_->heldQueries[i], i, pose);
}

}  // namespace sb
