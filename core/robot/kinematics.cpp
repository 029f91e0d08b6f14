// Forward kinematics, the geometric Jacobian and damped least squares IK on a joint chain.
#include "core/robot/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/diagnostic.h"
#include "core/sim/trajectory.h"
#include "core/util/rng.h"

namespace sb {

Eigen::Isometry3d jointMotion(JointType type, const Eigen::Vector3d& axis, double value) {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    switch (type) {
        case JointType::Revolute:
        case JointType::Continuous:
            m.linear() = Eigen::AngleAxisd(value, axis).toRotationMatrix();
            break;
        case JointType::Prismatic:
            m.translation() = value * axis;
            break;
        case JointType::Fixed:
            break;
    }
    return m;
}

KinematicChain::KinematicChain(const RobotModel& robot, const std::string& base,
                               const std::string& tip)
    : base_(base), tip_(tip) {
    for (const std::string& name : {base, tip}) {
        if (robot.findLink(name) < 0) failAt(robot.source, 0, 0, "unknown link '" + name + "'");
    }
    std::vector<const Joint*> path;
    for (std::string link = tip; link != base;) {
        const int j = robot.parentJoint(link);
        if (j < 0) {
            failAt(robot.source, 0, 0, "link '" + tip + "' is not below link '" + base + "'");
        }
        path.push_back(&robot.joints[static_cast<std::size_t>(j)]);
        link = path.back()->parent;
    }
    std::reverse(path.begin(), path.end());
    std::vector<double> lo;
    std::vector<double> hi;
    const double inf = std::numeric_limits<double>::infinity();
    for (const Joint* j : path) {
        if (j->type == JointType::Fixed || j->mimic) continue;
        names_.push_back(j->name);
        const bool bounded = j->type != JointType::Continuous;
        lo.push_back(bounded ? j->limits.lower : -inf);
        hi.push_back(bounded ? j->limits.upper : inf);
    }
    bool moved = false;
    for (const Joint* j : path) {
        Step s{j->origin, j->type, j->axis, -1, 1.0, 0.0, j->child};
        const std::string& driver = j->mimic ? j->mimic->joint : j->name;
        if (j->mimic) {
            s.multiplier = j->mimic->multiplier;
            s.offset = j->mimic->offset;
        }
        if (j->type != JointType::Fixed) {
            const auto it = std::find(names_.begin(), names_.end(), driver);
            if (it != names_.end()) s.variable = static_cast<int>(it - names_.begin());
        }
        moved = moved || s.variable >= 0;
        if (moved) {
            for (const Visual& v : robot.links[static_cast<std::size_t>(robot.findLink(j->child))].visuals)
                visuals_.push_back({steps_.size(), j->child, v});
        }
        steps_.push_back(std::move(s));
    }
    lower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
    upper_ = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
}

double KinematicChain::value(const Step& s, const Eigen::VectorXd& q) const {
    return s.variable < 0 ? s.offset : s.multiplier * q[s.variable] + s.offset;
}

Eigen::Isometry3d KinematicChain::motion(const Step& s, const Eigen::VectorXd& q) const {
    return jointMotion(s.type, s.axis, value(s, q));
}

Eigen::Isometry3d KinematicChain::forward(const Eigen::VectorXd& q) const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (const Step& s : steps_) t = t * s.origin * motion(s, q);
    return t;
}

std::vector<std::pair<std::string, Eigen::Isometry3d>> KinematicChain::linkPoses(
    const Eigen::VectorXd& q) const {
    std::vector<std::pair<std::string, Eigen::Isometry3d>> out;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (const Step& s : steps_) {
        t = t * s.origin * motion(s, q);
        out.emplace_back(s.child, t);
    }
    return out;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> KinematicChain::jacobian(const Eigen::VectorXd& q) const {
    // Each column needs the tip position, so FK runs once before the pass over the joints.
    const Eigen::Vector3d tip = forward(q).translation();
    Eigen::Matrix<double, 6, Eigen::Dynamic> jac = Eigen::MatrixXd::Zero(6, dof());
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (const Step& s : steps_) {
        t = t * s.origin;
        if (s.variable >= 0) {
            const Eigen::Vector3d axis = s.multiplier * (t.linear() * s.axis);
            if (s.type == JointType::Prismatic) {
                jac.block<3, 1>(0, s.variable) += axis;
            } else {
                jac.block<3, 1>(0, s.variable) += axis.cross(tip - t.translation());
                jac.block<3, 1>(3, s.variable) += axis;
            }
        }
        t = t * motion(s, q);
    }
    return jac;
}

Eigen::VectorXd KinematicChain::clamp(const Eigen::VectorXd& q) const {
    return q.cwiseMax(lower_).cwiseMin(upper_);
}

Eigen::VectorXd homePosture(const KinematicChain& chain) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.dof());
    if (chain.dof() == 6) q << 0, -1.57, 1.57, -1.57, -1.57, 0;
    return chain.clamp(q);
}

std::string defaultTipLink(const RobotModel& robot) {
    for (const char* name : {"tcp", "tool0"}) {
        if (robot.findLink(name) >= 0) return name;
    }
    return robot.links.empty() ? std::string() : robot.links.back().name;
}

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

Vector6 poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& current) {
    Vector6 e;
    e.head<3>() = target.translation() - current.translation();
    const Eigen::AngleAxisd r(target.linear() * current.linear().transpose());
    e.tail<3>() = r.angle() * r.axis();
    return e;
}

Eigen::VectorXd randomConfiguration(const KinematicChain& chain, Rng& rng) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
        const double lo = std::isfinite(chain.lower()[i]) ? chain.lower()[i] : -M_PI;
        const double hi = std::isfinite(chain.upper()[i]) ? chain.upper()[i] : M_PI;
        q[i] = rng.uniform(lo, hi);
    }
    return q;
}

// One Levenberg-Marquardt descent from q; returns the final configuration and its error.
IkResult descend(const KinematicChain& chain, const Eigen::Isometry3d& target, Eigen::VectorXd q,
                 const IkOptions& o, const Eigen::VectorXd& posture) {
    Vector6 e = poseError(target, chain.forward(q));
    double cost = e.squaredNorm();
    double lambda = 1e-4;
    const bool redundant = chain.dof() > 6;
    auto done = [&](const Vector6& err) {
        return err.head<3>().norm() < o.positionTolerance &&
               err.tail<3>().norm() < o.orientationTolerance;
    };
    for (int it = 0; it < o.iterations && !done(e); ++it) {
        const Eigen::Matrix<double, 6, Eigen::Dynamic> jac = chain.jacobian(q);
        const Eigen::Matrix<double, 6, 6> a =
            jac * jac.transpose() + lambda * Eigen::Matrix<double, 6, 6>::Identity();
        const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(a);
        Eigen::VectorXd dq = jac.transpose() * solver.solve(e);
        if (redundant) {
            const Eigen::VectorXd pull = o.postureGain * (posture - q);
            dq += pull - jac.transpose() * solver.solve(jac * pull);
        }
        const Eigen::VectorXd next = chain.clamp(q + dq);
        const Vector6 eNext = poseError(target, chain.forward(next));
        if (eNext.squaredNorm() < cost) {
            q = next;
            e = eNext;
            cost = e.squaredNorm();
            lambda = std::max(lambda * 0.1, 1e-9);
        } else {
            lambda *= 10.0;
            if (lambda > 1e4) break;  // stalled: at a limit or a local minimum
        }
    }
    IkResult r;
    r.q = q;
    r.positionError = e.head<3>().norm();
    r.orientationError = e.tail<3>().norm();
    r.success = done(e);
    return r;
}

}  // namespace

IkResult solveIk(const KinematicChain& chain, const Eigen::Isometry3d& target,
                 const Eigen::VectorXd& seed, const IkOptions& options,
                 const Eigen::VectorXd& posture) {
    const Eigen::VectorXd start = chain.clamp(seed);
    const Eigen::VectorXd preferred = posture.size() == chain.dof() ? posture : start;
    Rng rng(options.seed);
    IkResult best;
    for (int attempt = 0; attempt <= options.restarts; ++attempt) {
        const Eigen::VectorXd q0 = attempt == 0 ? start : randomConfiguration(chain, rng);
        IkResult r = descend(chain, target, q0, options, preferred);
        r.attempts = attempt + 1;
        const auto score = [](const IkResult& x) {
            return x.positionError + 0.1 * x.orientationError;
        };
        if (attempt == 0 || r.success || score(r) < score(best)) best = r;
        if (r.success) break;
    }
    return best;
}

Eigen::Isometry3d tcpPose(const EeSample& sample) {
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = sample.orientation.normalized().toRotationMatrix();
    tcp.translation() = sample.position;
    return tcp;
}

}  // namespace sb
