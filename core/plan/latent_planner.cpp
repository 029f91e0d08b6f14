// Gradient descent on a skill's latent: find the contact sample of the decoded trajectory, pull
// its position onto the target with Adam (weights fixed), keep the rest of the path close.
#include "core/plan/latent_planner.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/adam.h"
#include "core/util/diagnostic.h"
#include "core/plan/latent_terms.h"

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
        throw Error(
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

// Contact-time pulls below kFullPull stop shrinking with the residual (as the squared distance's
// would): the other terms then cannot hold the contact a few cm short of the target. Once within
// tolerance it is the plain squared distance again, weighted, for the others to settle.
void scaleContactPull(Eigen::VectorXd& grad, double residual, bool settling,
                      const LatentPlanOptions& options) {
    if (settling) {
        grad *= options.settleContactWeight;
    } else if (residual > 0 && residual < kFullPull) {
        grad *= kFullPull / residual;
    }
}

// Adam on z until the contact is within tolerance and the other terms have settled, or the
// iterations run out. Returns the latent of the plan: the last one within tolerance, or the
// closest one seen when none was (plan.iterations counts the steps).
Eigen::VectorXd descend(const VqCnmp& model, const Channels& c, SkillAction action,
                        const Eigen::Vector3d& target, const Eigen::VectorXd& times,
                        const LatentPlanOptions& options,
                        const std::vector<std::unique_ptr<CostTerm>>& terms, Probe contact,
                        LatentPlan& plan) {
    const Eigen::Index n = plan.z.size();
    Adam adam(n, options.learningRate, 0.9, 0.999, 1e-8);
    Eigen::VectorXf zf = plan.z.cast<float>(), gf(n);
    Eigen::VectorXd z = plan.z, grad(n), best = plan.z, within, at(1);
    const Eigen::MatrixXd goal = target.transpose();
    double bestResidual = plan.residual;
    int sinceProbe = 0;
    int settled = -1;  // iterations since the contact was first within tolerance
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
        scaleContactPull(grad, residual, settled >= 0, options);
        for (const auto& term : terms) term->addGradient(model, z, plan.iterations, grad);
        gf = grad.cast<float>();
        adam.step(zf.data(), gf.data());
        z = zf.cast<double>();
        ++plan.iterations;
        ++sinceProbe;
        if (settled >= 0) ++settled;
    }
    if (settled >= 0) return within;
    const Probe last = probe(model, z, times, c, action);
    return (last.point - target).norm() > bestResidual ? best : z;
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
        throw Error("the start latent has " + std::to_string(start.size()) +
                                    " entries; the model's latent has " +
                                    std::to_string(model.config().latent));
    if (options.samples < 2) throw Error("latent planning needs >= 2 samples");
    const Eigen::VectorXd times = VqCnmp::evenTimes(options.samples);

    const Probe contact = probe(model, start, times, c, action);
    LatentPlan plan;
    plan.z = start;
    plan.initialResidual = plan.residual = (contact.point - target).norm();
    const CostContext context{
        model, start, c.position, c.gripper, target, times[contact.sample], contact.point};
    const auto terms = makeCostTerms(context, options, scene);
    plan.z = descend(model, c, action, target, times, options, terms, contact, plan);

    Decoding decoded;
    const Probe end = probe(model, plan.z, times, c, action, &decoded);
    plan.contactTime = times[end.sample];
    plan.residual = (end.point - target).norm();
    plan.reached = plan.residual <= options.tolerance;
    plan.trajectory = trajectoryFromMatrix(decoded.times * options.duration, decoded.mean,
                                           model.channels(), &model.poseMap());
    return plan;
}

}  // namespace sb
