// Gradient descent on a skill's latent: find the contact sample of the decoded trajectory, pull
// its position onto the target with Adam (weights fixed), keep the rest of the path close.
#include "core/plan/latent_planner.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/adam.h"

namespace sb {
namespace {

constexpr double kClosedBelow = 0.5;  // the gripper value execution counts as closed
constexpr double kFullPull = 0.1;     // m

struct Channels {
    std::vector<int> position;  // x, y, z
    int gripper = -1;
    std::vector<int> orientation;  // qx, qy, qz, qw; empty when the pose map had none
};

// The pose channels through the model's pose map. The contact of a pick or a place is where the
// gripper closes or opens, so latent planning needs a position and a gripper.
Channels findChannels(const VqCnmp& model) {
    const PoseLayout pose = poseLayout(model.channels(), &model.poseMap());
    if (pose.position < 0 || pose.gripper < 0) {
        std::string have;
        for (const std::string& c : model.channels()) have += (have.empty() ? "" : ",") + c;
        throw std::invalid_argument(
            "latent planning needs the position and the gripper among the model's channels (it "
            "has " +
            have + "); map them when importing: --position A,B,C --gripper NAME");
    }
    Channels c;
    for (int a = 0; a < 3; ++a) c.position.push_back(pose.position + a);
    for (int a = 0; pose.orientation >= 0 && a < 4; ++a)
        c.orientation.push_back(pose.orientation + a);
    c.gripper = pose.gripper;
    return c;
}

// The sample where the action touches its object. Pick: the first close (open -> closed);
// place: the first open (closed -> open); without such a crossing (a poorly learned skill), the
// most closed or most open sample. Pour: the middle of the samples tilted past half the largest
// tilt from the first sample's tool axis; the trajectory's middle when it does not tilt.
int contactSample(const Decoding& d, const Channels& c, SkillAction action) {
    const Eigen::Index n = d.mean.rows();
    const Eigen::VectorXd g = d.mean.col(c.gripper);
    if (action == SkillAction::Pour) {
        if (c.orientation.empty()) return int(n / 2);  // a fixed orientation never tilts
        auto axis = [&](Eigen::Index i) {
            Eigen::Quaterniond q(d.mean(i, c.orientation[3]), d.mean(i, c.orientation[0]),
                                 d.mean(i, c.orientation[1]), d.mean(i, c.orientation[2]));
            return (q.norm() > 1e-9 ? q.normalized() : Eigen::Quaterniond::Identity()) *
                   Eigen::Vector3d::UnitZ();
        };
        const Eigen::Vector3d a0 = axis(0);
        Eigen::VectorXd tilt(n);
        for (Eigen::Index i = 0; i < n; ++i)
            tilt[i] = std::acos(std::clamp(a0.dot(axis(i)), -1.0, 1.0));
        const double half = 0.5 * tilt.maxCoeff();
        if (half < 5.0 * M_PI / 180.0) return int(n / 2);
        Eigen::Index first = -1, last = -1;
        for (Eigen::Index i = 0; i < n; ++i) {
            if (tilt[i] < half) continue;
            if (first < 0) first = i;
            last = i;
        }
        return int((first + last) / 2);
    }
    const bool pick = action == SkillAction::Pick;
    for (Eigen::Index i = 1; i < n; ++i) {
        const bool before = g[i - 1] < kClosedBelow, now = g[i] < kClosedBelow;
        if (pick ? (!before && now) : (before && !now)) return int(i);
    }
    Eigen::Index best = 0;
    if (pick) {
        g.minCoeff(&best);
    } else {
        g.maxCoeff(&best);
    }
    return int(best);
}

struct Probe {
    int sample = 0;
    Eigen::Vector3d point;  // decoded mean position at the contact sample
};

Probe probe(const VqCnmp& model, const Eigen::VectorXd& z, const Eigen::VectorXd& times,
            const Channels& c, SkillAction action, Decoding* out = nullptr) {
    Decoding d = model.decode(z, times);
    Probe p;
    p.sample = contactSample(d, c, action);
    for (int a = 0; a < 3; ++a) p.point[a] = d.mean(p.sample, c.position[a]);
    if (out) *out = std::move(d);
    return p;
}

// An obstacle with its inverse pose and the radius of a sphere around it, for the clearance
// term's inner loop.
struct PlacedObstacle {
    const Obstacle* obstacle;
    Eigen::Isometry3d toLocal;
    double reach;
};

// Adds to `grad` the gradient in p of max(0, r - distance(p, obstacle))^2, the distance negative
// inside: pushes a sphere of radius r at p out of the obstacle along its nearest way out.
void addClearanceGradient(const PlacedObstacle& placed, const Eigen::Vector3d& p, double r,
                          Eigen::Vector3d& grad) {
    const Obstacle& o = *placed.obstacle;
    const Eigen::Vector3d local = placed.toLocal * p;
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();  // of increasing distance, obstacle frame
    double distance = 0.0;
    if (o.kind == ShapeKind::Cylinder) {
        // How far beyond the side and beyond the top or bottom (negative: inside).
        const double radial = local.head<2>().norm();
        const double side = radial - o.half.x(), cap = std::abs(local.z()) - o.half.z();
        const Eigen::Vector3d out = radial > 1e-12
                                        ? Eigen::Vector3d(local.x() / radial, local.y() / radial, 0)
                                        : Eigen::Vector3d::UnitX();
        const Eigen::Vector3d up(0.0, 0.0, local.z() >= 0 ? 1.0 : -1.0);
        const double qr = std::max(side, 0.0), qz = std::max(cap, 0.0);
        distance = std::hypot(qr, qz);
        if (distance > 0) {
            dir = (qr * out + qz * up) / distance;
        } else {
            distance = std::max(side, cap);
            dir = side > cap ? out : up;
        }
    } else {
        const Eigen::Vector3d q = local.cwiseAbs() - o.half;  // beyond each pair of faces
        const Eigen::Vector3d sign = local.unaryExpr([](double v) { return v >= 0 ? 1.0 : -1.0; });
        const Eigen::Vector3d beyond = q.cwiseMax(0.0);
        distance = beyond.norm();
        if (distance > 0) {
            dir = sign.cwiseProduct(beyond) / distance;
        } else {
            Eigen::Index axis = 0;
            distance = q.maxCoeff(&axis);
            dir[axis] = sign[axis];
        }
    }
    const double depth = r - distance;
    if (depth > 0) grad -= 2.0 * depth * (o.center.linear() * dir);
}

}  // namespace

PlanScene planScene(const KitchenScene& scene, const WorldState& state) {
    PlanScene out;
    const Eigen::Isometry3d toBase = scene.baseToWorld().inverse();
    auto add = [&](const Shape& shape, const Eigen::Isometry3d& center) {
        Obstacle o;
        o.kind = shape.kind;
        o.center = toBase * center;
        o.half = shape.kind == ShapeKind::Box
                     ? Eigen::Vector3d(0.5 * shape.size)
                     : Eigen::Vector3d(shape.radius(), shape.radius(), 0.5 * shape.height());
        out.obstacles.push_back(o);
    };
    for (const Fixture& f : scene.fixtures) add(f.shape, f.pose.isometry());
    for (std::size_t i = 0; i < state.objects.size(); ++i) {
        const ObjectState& o = state.objects[i];
        if (o.status != ObjectStatus::Placed) continue;
        const Shape& shape = scene.objects[i].shape;
        add(shape, o.pose.isometry() * Eigen::Translation3d(0.0, 0.0, 0.5 * shape.height()));
    }
    // The collision model's gripper: two fingers centered on the tool point across its x axis,
    // the palm behind them along -z.
    const GripperSpec& g = scene.gripper;
    const double fingerX = 0.5 * (g.opening + g.finger.x());
    const double fingerR = 0.5 * std::max(g.finger.x(), g.finger.y());
    for (const double x : {-fingerX, fingerX}) {
        for (const double z : {-0.5 * g.finger.z(), 0.0, 0.5 * g.finger.z()})
            out.gripper.push_back({Eigen::Vector3d(x, 0.0, z), fingerR});
    }
    const double palmZ = -0.5 * (g.finger.z() + g.palm.z());
    const double palmR = 0.5 * std::min(g.palm.y(), g.palm.z());
    for (const double x : {-0.5 * g.palm.x() + palmR, 0.0, 0.5 * g.palm.x() - palmR})
        out.gripper.push_back({Eigen::Vector3d(x, 0.0, palmZ), palmR});
    out.toolOrientation = toBase.linear() * scene.robot.home.orientation.toRotationMatrix();
    return out;
}

LatentPlan planLatent(const VqCnmp& model, const Eigen::VectorXd& start, SkillAction action,
                      const Eigen::Vector3d& target, const LatentPlanOptions& options,
                      const PlanScene* scene) {
    const Channels c = findChannels(model);
    if (start.size() != model.config().latent)
        throw std::invalid_argument("the start latent has " + std::to_string(start.size()) +
                                    " entries; the model's latent has " +
                                    std::to_string(model.config().latent));
    if (options.samples < 2) throw std::invalid_argument("latent planning needs >= 2 samples");
    const Eigen::VectorXd times = VqCnmp::evenTimes(options.samples);

    Probe contact = probe(model, start, times, c, action);
    LatentPlan plan;
    plan.z = start;
    plan.initialResidual = plan.residual = (contact.point - target).norm();

    // Besides the contact term, the path (positions and gripper at pathSamples even times, the
    // ends included) is pulled toward the skill's own decoding: of the latents that move the
    // contact, the one that changes the rest of the motion least; the approach then does not
    // wander into the furniture and the gripper keeps its timing.
    std::vector<int> pathChannels = c.position;
    pathChannels.push_back(c.gripper);
    Eigen::VectorXd pathTimes;
    Eigen::MatrixXd pathTargets;
    const bool holdPath = options.pathWeight > 0 && options.pathSamples >= 2;
    if (holdPath) {
        pathTimes = VqCnmp::evenTimes(options.pathSamples);
        const Decoding along = model.decode(start, pathTimes);
        pathTargets.resize(pathTimes.size(), Eigen::Index(pathChannels.size()));
        for (std::size_t k = 0; k < pathChannels.size(); ++k)
            pathTargets.col(Eigen::Index(k)) = along.mean.col(pathChannels[k]);
    }
    const double pathScale = holdPath ? options.pathWeight / double(pathTimes.size()) : 0.0;
    // Every skill starts and ends at home: those two positions get a weight of their own.
    Eigen::VectorXd endTimes(2);
    endTimes << 0.0, 1.0;
    const Decoding home = model.decode(start, endTimes);
    Eigen::MatrixXd ends(2, 3);
    for (int a = 0; a < 3; ++a) ends.col(a) = home.mean.col(c.position[a]);
    const Eigen::MatrixXd goal = target.transpose();

    // The approach term's times and the skill's own offsets from its contact point there.
    const bool holdApproach = options.approachWeight > 0 && options.approachSamples >= 2;
    Eigen::VectorXd nearTimes;
    Eigen::MatrixXd nearOffsets;
    Eigen::Matrix3d across = Eigen::Matrix3d::Identity();
    if (holdApproach) {
        const double tc = times[contact.sample];
        const double from = std::max(0.0, tc - options.approachWindow);
        const double to = std::min(1.0, tc + options.approachWindow);
        nearTimes = Eigen::VectorXd::LinSpaced(options.approachSamples, from, to);
        const Decoding own = model.decode(start, nearTimes);
        nearOffsets.resize(nearTimes.size(), 3);
        for (int a = 0; a < 3; ++a)
            nearOffsets.col(a) = own.mean.col(c.position[a]).array() - contact.point[a];
        const Eigen::Vector3d arrive = -nearOffsets.row(0).transpose();
        if (arrive.norm() > 1e-6) across -= arrive.normalized() * arrive.normalized().transpose();
    }
    const double nearScale =
        holdApproach ? options.approachWeight / double(options.approachSamples) : 0.0;
    Eigen::VectorXd nearGrad(start.size());
    Eigen::MatrixXd nearTargets;

    // The clearance term's times and the gripper's sphere offsets in the base frame.
    const bool keepClear = scene && !scene->obstacles.empty() && options.clearanceWeight > 0 &&
                           options.clearanceSamples >= 2 && options.clearanceInterval >= 1;
    Eigen::VectorXd clearTimes;
    std::vector<Eigen::Vector3d> sphereOffsets;
    std::vector<PlacedObstacle> obstacles;
    double gripperReach = 0.0;  // of the tool point to its spheres' far sides
    if (keepClear) {
        clearTimes = VqCnmp::evenTimes(options.clearanceSamples);
        for (const GripperPoint& g : scene->gripper) {
            sphereOffsets.push_back(scene->toolOrientation * g.offset);
            gripperReach = std::max(gripperReach, g.offset.norm() + g.radius);
        }
        for (const Obstacle& o : scene->obstacles)
            obstacles.push_back({&o, o.center.inverse(), o.half.norm()});
    }
    const double clearScale =
        keepClear ? options.clearanceWeight / double(options.clearanceSamples) : 0.0;
    Eigen::VectorXd clearGrad = Eigen::VectorXd::Zero(start.size());
    Eigen::MatrixXd clearTargets;

    const Eigen::Index n = start.size();
    Adam adam(n, options.learningRate, 0.9, 0.999, 1e-8);
    Eigen::VectorXf zf = start.cast<float>(), gf(n);
    Eigen::VectorXd z = start, grad(n), pathGrad(n), endGrad(n);
    Eigen::VectorXd best = start;
    double bestResidual = plan.residual;
    Eigen::VectorXd at(1);
    int sinceProbe = 0;
    int settled = -1;  // iterations since the contact was first within tolerance
    Eigen::VectorXd within;
    while (settled < 0 ? plan.iterations < options.maxIterations
                       : settled < options.settleIterations) {
        at[0] = times[contact.sample];
        const double residual = std::sqrt(model.meanLossGradient(z, at, c.position, goal, grad));
        // The contact sample moves with z: find it again now and then, and always before
        // calling it within tolerance.
        if ((settled < 0 && residual <= options.tolerance) ||
            sinceProbe >= options.redetectInterval) {
            const int was = contact.sample;
            contact = probe(model, z, times, c, action);
            sinceProbe = 0;
            const double checked = (contact.point - target).norm();
            if (checked < bestResidual) {
                bestResidual = checked;
                best = z;
            }
            if (checked <= options.tolerance) {
                within = z;
                if (settled < 0) settled = 0;
                if (settled >= options.settleIterations) break;
            }
            if (contact.sample != was) continue;  // a new contact sample: its own gradient
        }
        // Below kFullPull the contact's pull stops shrinking with the residual (as the squared
        // distance's would): the path terms then cannot hold it a few cm short of the target.
        // Once within tolerance it is the plain squared distance again, for the others to settle.
        if (settled >= 0) {
            grad *= options.settleContactWeight;
        } else if (residual > 0 && residual < kFullPull) {
            grad *= kFullPull / residual;
        }
        if (holdPath) {
            model.meanLossGradient(z, pathTimes, pathChannels, pathTargets, pathGrad);
            grad += pathScale * pathGrad;
        }
        if (holdApproach) {
            // ||P (p(t) - target - offset(t))||^2 with P the projection across the arrival
            // direction: its gradient is that of the squared distance to p - P(...).
            const Decoding now = model.decode(z, nearTimes);
            nearTargets.resize(nearTimes.size(), 3);
            for (Eigen::Index i = 0; i < nearTimes.size(); ++i) {
                Eigen::Vector3d p;
                for (int a = 0; a < 3; ++a) p[a] = now.mean(i, c.position[a]);
                const Eigen::Vector3d want = target + nearOffsets.row(i).transpose();
                nearTargets.row(i) = (p - across * (p - want)).transpose();
            }
            model.meanLossGradient(z, nearTimes, c.position, nearTargets, nearGrad);
            grad += nearScale * nearGrad;
        }
        // Each sample is pulled by the sum of its spheres' penetration gradients, as the squared
        // distance to p - gradient / 2 would pull it. Between evaluations the last gradient
        // stands in: the path moves little in a few iterations.
        if (keepClear && plan.iterations % options.clearanceInterval == 0) {
            const Decoding now = model.decode(z, clearTimes);
            clearTargets.resize(clearTimes.size(), 3);
            bool touching = false;
            for (Eigen::Index i = 0; i < clearTimes.size(); ++i) {
                Eigen::Vector3d p, g = Eigen::Vector3d::Zero();
                for (int a = 0; a < 3; ++a) p[a] = now.mean(i, c.position[a]);
                for (const PlacedObstacle& o : obstacles) {
                    if ((p - o.obstacle->center.translation()).norm() > o.reach + gripperReach)
                        continue;
                    for (std::size_t k = 0; k < sphereOffsets.size(); ++k)
                        addClearanceGradient(o, p + sphereOffsets[k], scene->gripper[k].radius, g);
                }
                touching = touching || !g.isZero();
                clearTargets.row(i) = (p - 0.5 * g).transpose();
            }
            if (touching) {
                model.meanLossGradient(z, clearTimes, c.position, clearTargets, clearGrad);
                clearGrad *= clearScale;
            } else {
                clearGrad.setZero();
            }
        }
        if (keepClear) grad += clearGrad;
        if (options.endWeight > 0) {
            model.meanLossGradient(z, endTimes, c.position, ends, endGrad);
            grad += options.endWeight * endGrad;
        }
        gf = grad.cast<float>();
        adam.step(zf.data(), gf.data());
        z = zf.cast<double>();
        ++plan.iterations;
        ++sinceProbe;
        if (settled >= 0) ++settled;
    }
    if (settled >= 0) z = within;
    Decoding decoded;
    contact = probe(model, z, times, c, action, &decoded);
    if (settled < 0 && (contact.point - target).norm() > bestResidual) {
        z = best;
        contact = probe(model, z, times, c, action, &decoded);
    }
    plan.z = z;
    plan.contactTime = times[contact.sample];
    plan.residual = (contact.point - target).norm();
    plan.reached = plan.residual <= options.tolerance;
    plan.trajectory = trajectoryFromMatrix(decoded.times * options.duration, decoded.mean,
                                           model.channels(), &model.poseMap());
    return plan;
}

}  // namespace sb
