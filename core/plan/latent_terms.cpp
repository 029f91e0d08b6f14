// The latent planner's path, approach, clearance and end terms. Each is the gradient of a
// squared distance of decoded positions to targets (VqCnmp::meanLossGradient), weighted.
#include "core/plan/latent_terms.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

namespace sb {
namespace {

// The skill's own decoding of `channels` at `times`, one column per channel.
Eigen::MatrixXd ownValues(const CostContext& c, const Eigen::VectorXd& times,
                          const std::vector<int>& channels) {
    const Decoding d = c.model.decode(c.start, times);
    Eigen::MatrixXd out(times.size(), Eigen::Index(channels.size()));
    for (std::size_t k = 0; k < channels.size(); ++k)
        out.col(Eigen::Index(k)) = d.mean.col(channels[k]);
    return out;
}

// Decoded channels at fixed times held at the skill's own values: the path (positions and
// gripper at even times, the ends included: of the latents that move the contact, the one that
// changes the rest of the motion least, so the approach does not wander into the furniture and
// the gripper keeps its timing) and the ends (every skill starts and ends at home).
class HoldTerm : public CostTerm {
public:
    HoldTerm(const CostContext& c, Eigen::VectorXd times, std::vector<int> channels, double scale)
        : channels_(std::move(channels)), times_(std::move(times)), scale_(scale) {
        targets_ = ownValues(c, times_, channels_);
        grad_.resize(c.start.size());
    }
    void addGradient(const VqCnmp& model, const Eigen::VectorXd& z, int,
                     Eigen::VectorXd& grad) override {
        model.meanLossGradient(z, times_, channels_, targets_, grad_);
        grad += scale_ * grad_;
    }

private:
    std::vector<int> channels_;
    Eigen::VectorXd times_;
    double scale_;
    Eigen::MatrixXd targets_;
    Eigen::VectorXd grad_;
};

// Around the contact the path keeps the skill's own shape relative to its contact point, across
// the direction it arrives from: ||P (p(t) - target - offset(t))||^2 with P the projection
// across the arrival direction, whose gradient is that of the squared distance to p - P(...).
class ApproachTerm : public CostTerm {
public:
    ApproachTerm(const CostContext& c, const LatentPlanOptions& o)
        : position_(c.position),
          target_(c.target),
          scale_(o.approachWeight / double(o.approachSamples)) {
        const double from = std::max(0.0, c.contactTime - o.approachWindow);
        const double to = std::min(1.0, c.contactTime + o.approachWindow);
        times_ = Eigen::VectorXd::LinSpaced(o.approachSamples, from, to);
        offsets_ = ownValues(c, times_, position_).rowwise() - c.contactPoint.transpose();
        const Eigen::Vector3d arrive = -offsets_.row(0).transpose();
        if (arrive.norm() > 1e-6) across_ -= arrive.normalized() * arrive.normalized().transpose();
        grad_.resize(c.start.size());
    }
    void addGradient(const VqCnmp& model, const Eigen::VectorXd& z, int,
                     Eigen::VectorXd& grad) override {
        const Decoding now = model.decode(z, times_);
        targets_.resize(times_.size(), 3);
        for (Eigen::Index i = 0; i < times_.size(); ++i) {
            Eigen::Vector3d p;
            for (int a = 0; a < 3; ++a) p[a] = now.mean(i, position_[a]);
            const Eigen::Vector3d want = target_ + offsets_.row(i).transpose();
            targets_.row(i) = (p - across_ * (p - want)).transpose();
        }
        model.meanLossGradient(z, times_, position_, targets_, grad_);
        grad += scale_ * grad_;
    }

private:
    std::vector<int> position_;
    Eigen::Vector3d target_;
    double scale_;
    Eigen::VectorXd times_;
    Eigen::MatrixXd offsets_, targets_;
    Eigen::Matrix3d across_ = Eigen::Matrix3d::Identity();
    Eigen::VectorXd grad_;
};

// An obstacle with its inverse pose and the radius of a sphere around it.
struct PlacedObstacle {
    const Obstacle* obstacle;
    Eigen::Isometry3d toLocal;
    double reach;
};

// The distance of a point to an obstacle (negative inside) and the direction, obstacle frame,
// in which it grows.
std::pair<double, Eigen::Vector3d> signedDistance(const Obstacle& o, const Eigen::Vector3d& local) {
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();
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
        if (distance > 0) return {distance, (qr * out + qz * up) / distance};
        return {std::max(side, cap), side > cap ? out : up};
    }
    const Eigen::Vector3d q = local.cwiseAbs() - o.half;  // beyond each pair of faces
    const Eigen::Vector3d sign = local.unaryExpr([](double v) { return v >= 0 ? 1.0 : -1.0; });
    const Eigen::Vector3d beyond = q.cwiseMax(0.0);
    distance = beyond.norm();
    if (distance > 0) return {distance, sign.cwiseProduct(beyond) / distance};
    Eigen::Index axis = 0;
    distance = q.maxCoeff(&axis);
    dir[axis] = sign[axis];
    return {distance, dir};
}

// Adds to `grad` the gradient in p of max(0, r - distance(p, obstacle))^2: pushes a sphere of
// radius r at p out of the obstacle along its nearest way out.
void addClearanceGradient(const PlacedObstacle& placed, const Eigen::Vector3d& p, double r,
                          Eigen::Vector3d& grad) {
    const Obstacle& o = *placed.obstacle;
    const auto [distance, dir] = signedDistance(o, placed.toLocal * p);
    const double depth = r - distance;
    if (depth > 0) grad -= 2.0 * depth * (o.center.linear() * dir);
}

// The gripper's spheres kept out of the obstacles at even times. Each sample is pulled by the
// sum of its spheres' penetration gradients, as the squared distance to p - gradient / 2 would
// pull it. Evaluated every `interval` iterations; in between the last gradient stands in: the
// path moves little in a few iterations.
class ClearanceTerm : public CostTerm {
public:
    ClearanceTerm(const CostContext& c, const LatentPlanOptions& o, const PlanScene& scene)
        : position_(c.position),
          scene_(scene),
          times_(VqCnmp::evenTimes(o.clearanceSamples)),
          interval_(o.clearanceInterval),
          scale_(o.clearanceWeight / double(o.clearanceSamples)),
          grad_(Eigen::VectorXd::Zero(c.start.size())) {
        for (const GripperPoint& g : scene.gripper) {
            sphereOffsets_.push_back(scene.toolOrientation * g.offset);
            gripperReach_ = std::max(gripperReach_, g.offset.norm() + g.radius);
        }
        for (const Obstacle& ob : scene.obstacles)
            obstacles_.push_back({&ob, ob.center.inverse(), ob.half.norm()});
    }
    void addGradient(const VqCnmp& model, const Eigen::VectorXd& z, int iteration,
                     Eigen::VectorXd& grad) override {
        if (iteration % interval_ == 0) update(model, z);
        grad += grad_;
    }

private:
    void update(const VqCnmp& model, const Eigen::VectorXd& z) {
        const Decoding now = model.decode(z, times_);
        targets_.resize(times_.size(), 3);
        bool touching = false;
        for (Eigen::Index i = 0; i < times_.size(); ++i) {
            Eigen::Vector3d p, g = Eigen::Vector3d::Zero();
            for (int a = 0; a < 3; ++a) p[a] = now.mean(i, position_[a]);
            for (const PlacedObstacle& o : obstacles_) {
                if ((p - o.obstacle->center.translation()).norm() > o.reach + gripperReach_)
                    continue;
                for (std::size_t k = 0; k < sphereOffsets_.size(); ++k)
                    addClearanceGradient(o, p + sphereOffsets_[k], scene_.gripper[k].radius, g);
            }
            touching = touching || !g.isZero();
            targets_.row(i) = (p - 0.5 * g).transpose();
        }
        if (!touching) {
            grad_.setZero();
            return;
        }
        model.meanLossGradient(z, times_, position_, targets_, grad_);
        grad_ *= scale_;
    }

    std::vector<int> position_;
    const PlanScene& scene_;
    Eigen::VectorXd times_;
    int interval_;
    double scale_;
    Eigen::VectorXd grad_;
    Eigen::MatrixXd targets_;
    std::vector<Eigen::Vector3d> sphereOffsets_;
    std::vector<PlacedObstacle> obstacles_;
    double gripperReach_ = 0.0;  // of the tool point to its spheres' far sides
};

}  // namespace

std::vector<std::unique_ptr<CostTerm>> makeCostTerms(const CostContext& context,
                                                     const LatentPlanOptions& options,
                                                     const PlanScene* scene) {
    std::vector<std::unique_ptr<CostTerm>> terms;
    if (options.pathWeight > 0 && options.pathSamples >= 2) {
        std::vector<int> channels = context.position;
        channels.push_back(context.gripper);
        terms.push_back(std::make_unique<HoldTerm>(
            context, VqCnmp::evenTimes(options.pathSamples), std::move(channels),
            options.pathWeight / double(options.pathSamples)));
    }
    if (options.approachWeight > 0 && options.approachSamples >= 2)
        terms.push_back(std::make_unique<ApproachTerm>(context, options));
    if (scene && !scene->obstacles.empty() && options.clearanceWeight > 0 &&
        options.clearanceSamples >= 2 && options.clearanceInterval >= 1)
        terms.push_back(std::make_unique<ClearanceTerm>(context, options, *scene));
    if (options.endWeight > 0) {
        Eigen::VectorXd ends(2);
        ends << 0.0, 1.0;
        terms.push_back(std::make_unique<HoldTerm>(context, std::move(ends), context.position,
                                                   options.endWeight));
    }
    return terms;
}

}  // namespace sb
