// Trajectory IK that keeps the arm continuous and out of the furniture.
#include "core/robot/arm_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/sim/trajectory.h"
#include "core/util/number_text.h"
#include "core/util/rng.h"

namespace sb {
namespace {

// Random starts searched for the other configuration families of a path's first pose.
constexpr int kFamilySearches = 64;

// One IK solution and what keeps it from being drawn.
struct Candidate {
    IkResult ik;
    std::optional<ArmHit> hit;
    double step = 0.0;  // largest joint change from the previous sample
    bool ok(double limit) const { return ik.success && !hit && step <= limit; }
};

class SampleSolver {
public:
    SampleSolver(const KinematicChain& chain, const ArmPathOptions& options,
                 const ArmCollision* world)
        : chain_(chain), options_(options), world_(world), rng_(options.ik.seed) {
        single_ = options.ik;
        single_.restarts = 0;
    }

    // The best candidate for `target` from `previous`: an acceptable one nearest to it if any.
    // `limit` is the largest joint step allowed; `spread` how far restarts may start from it.
    Candidate solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& previous, double limit,
                    double spread) {
        Candidate best = judge(solveIk(chain_, target, previous, single_), previous);
        if (best.ok(limit)) return best;
        for (int k = 0; k < options_.restarts; ++k) {
            Eigen::VectorXd start = previous;
            for (Eigen::Index j = 0; j < start.size(); ++j)
                start[j] += rng_.uniform(-spread, spread);
            const Candidate c =
                judge(solveIk(chain_, target, chain_.clamp(start), single_), previous);
            if (better(c, best, limit)) best = c;
        }
        return best;
    }

private:
    Candidate judge(IkResult r, const Eigen::VectorXd& previous) const {
        Candidate c;
        c.step = r.q.size() == 0 ? 0.0 : (r.q - previous).cwiseAbs().maxCoeff();
        if (r.success && world_ != nullptr) c.hit = world_->hit(r.q);
        c.ik = std::move(r);
        return c;
    }

    // Acceptable before not, then the smaller step; among failures, a solution before none.
    static bool better(const Candidate& c, const Candidate& best, double limit) {
        if (c.ok(limit) != best.ok(limit)) return c.ok(limit);
        if (c.ok(limit)) return c.step < best.step;
        if (c.ik.success != best.ik.success) return c.ik.success;
        if (c.ik.success && c.hit.has_value() != best.hit.has_value()) return !c.hit;
        return c.ik.success ? c.step < best.step : c.ik.positionError < best.ik.positionError;
    }

    const KinematicChain& chain_;
    const ArmPathOptions& options_;
    const ArmCollision* world_;
    Rng rng_;
    IkOptions single_;
};

std::string unreachableReason(const KinematicChain& chain, const Candidate& c,
                              const Eigen::VectorXd& previous, const Eigen::Isometry3d& target) {
    if (!c.ik.success) {
        std::string limits;
        for (Eigen::Index j = 0; j < c.ik.q.size(); ++j) {
            const bool low = c.ik.q[j] <= chain.lower()[j] + 1e-6;
            if (!low && c.ik.q[j] < chain.upper()[j] - 1e-6) continue;
            limits += (limits.empty() ? "; at its limit: " : ", ") +
                      chain.jointNames()[static_cast<std::size_t>(j)] + " " +
                      numberText("%.2f rad", low ? chain.lower()[j] : chain.upper()[j]);
        }
        return "out of reach (the nearest pose is " +
               numberText("%.1f cm", 100.0 * c.ik.positionError) + " and " +
               numberText("%.2f rad", c.ik.orientationError) + " off" + limits +
               "; the target is " + numberText("%.2f m", target.translation().norm()) +
               " from the base)";
    }
    if (c.hit) return c.hit->link + " would be inside the " + c.hit->fixture;
    if (c.ik.q.size() == 0) return "the chain has no joints";
    Eigen::Index joint = 0;
    const double step = (c.ik.q - previous).cwiseAbs().maxCoeff(&joint);
    return chain.jointNames()[static_cast<std::size_t>(joint)] + " would jump " +
           numberText("%.2f rad", step);
}

// The path that starts nearest `seed` and follows it sample by sample.
TrajectoryIk followFrom(const KinematicChain& chain, const std::vector<Eigen::Isometry3d>& targets,
                        const Eigen::VectorXd& seed, const ArmPathOptions& options,
                        const ArmCollision* world) {
    TrajectoryIk out;
    SampleSolver solver(chain, options, world);
    Eigen::VectorXd last = chain.clamp(seed);
    for (std::size_t i = 0; i < targets.size(); ++i) {
        // The first sample may start anywhere the arm can move to before the motion begins.
        const bool first = i == 0 && options.freeStart;
        const double limit = first ? std::numeric_limits<double>::infinity() : options.maxJointStep;
        const double spread = first ? M_PI : limit;
        const Candidate c = solver.solve(targets[i], last, limit, spread);
        out.maxPositionError = std::max(out.maxPositionError, c.ik.positionError);
        out.maxOrientationError = std::max(out.maxOrientationError, c.ik.orientationError);
        if (c.ok(limit)) {
            if (i > 0) out.maxJointStep = std::max(out.maxJointStep, c.step);
            last = c.ik.q;
        } else {
            out.unreachable.push_back(static_cast<int>(i));
            out.reasons.push_back(unreachableReason(chain, c, last, targets[i]));
            if (c.ik.success && c.hit) ++out.collisions;
        }
        out.joints.push_back(last);
    }
    return out;
}

// Whether two joint vectors are one configuration: equal modulo full turns.
bool sameConfiguration(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    for (Eigen::Index j = 0; j < a.size(); ++j) {
        if (std::abs(std::remainder(a[j] - b[j], 2.0 * M_PI)) > 0.3) return false;
    }
    return true;
}

// The same configuration with every joint turned by whole turns into (-pi, pi] where its limits
// allow: the most room to move either way.
Eigen::VectorXd centered(const KinematicChain& chain, Eigen::VectorXd q) {
    for (Eigen::Index j = 0; j < q.size(); ++j) {
        const double c = std::remainder(q[j], 2.0 * M_PI);
        if (c >= chain.lower()[j] && c <= chain.upper()[j]) q[j] = c;
    }
    return q;
}

// Clear IK solutions of `target` other than `known`, from random starts over the joint range,
// nearest to `seed` first: the other configuration families (elbow down, wrist flipped, ...).
std::vector<Eigen::VectorXd> otherFamilies(
    const KinematicChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& known,
    const Eigen::VectorXd& seed, const ArmPathOptions& options, const ArmCollision* world) {
    IkOptions single = options.ik;
    single.restarts = 0;
    Rng rng(options.ik.seed + 1);
    std::vector<Eigen::VectorXd> found{known};
    // Starts near the other families first: the known solution with a subset of its joints
    // mirrored (negated) or turned half a turn; then random ones over the range.
    std::vector<Eigen::VectorXd> starts;
    const int dof = static_cast<int>(known.size());
    const int subsets = dof <= 8 ? 1 << dof : 0;
    for (int mask = 1; mask < subsets; ++mask) {
        Eigen::VectorXd mirrored = known, turned = known;
        for (int j = 0; j < dof; ++j) {
            if ((mask >> j & 1) == 0) continue;
            mirrored[j] = -known[j];
            turned[j] = std::remainder(known[j] + M_PI, 2.0 * M_PI);
        }
        starts.push_back(mirrored);
        starts.push_back(turned);
    }
    for (int k = 0; k < kFamilySearches; ++k) {
        Eigen::VectorXd start(chain.dof());
        for (Eigen::Index j = 0; j < start.size(); ++j) start[j] = rng.uniform(-M_PI, M_PI);
        starts.push_back(start);
    }
    for (const Eigen::VectorXd& start : starts) {
        const IkResult r = solveIk(chain, target, chain.clamp(start), single);
        if (!r.success || (world != nullptr && world->hit(r.q))) continue;
        const bool seen = std::any_of(found.begin(), found.end(), [&](const Eigen::VectorXd& q) {
            return sameConfiguration(q, r.q);
        });
        if (!seen) found.push_back(centered(chain, r.q));
    }
    found.erase(found.begin());
    const auto distance = [&](const Eigen::VectorXd& q) {
        return q.size() == 0 ? 0.0 : (q - seed).cwiseAbs().maxCoeff();
    };
    std::sort(found.begin(), found.end(), [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
        return distance(a) < distance(b);
    });
    return found;
}

}  // namespace

TrajectoryIk solveTrajectoryIk(const KinematicChain& chain,
                               const std::vector<Eigen::Isometry3d>& targets,
                               const Eigen::VectorXd& seed, const ArmPathOptions& options,
                               const ArmCollision* world) {
    TrajectoryIk best = followFrom(chain, targets, seed, options, world);
    if (best.unreachable.empty() || !options.freeStart) return best;
    // The family the arm starts in does not get through: start the whole path in another one,
    // as the robot would before the motion, and keep the one that reaches the most samples.
    for (const Eigen::VectorXd& start :
         otherFamilies(chain, targets.front(), best.joints.front(), seed, options, world)) {
        TrajectoryIk other = followFrom(chain, targets, start, options, world);
        if (other.unreachable.size() < best.unreachable.size()) best = std::move(other);
        if (best.unreachable.empty()) break;
    }
    return best;
}

TrajectoryIk solveTrajectoryIk(const KinematicChain& chain, const EeTrajectory& trajectory,
                               const Eigen::VectorXd& seed, const ArmPathOptions& options,
                               const ArmCollision* world) {
    std::vector<Eigen::Isometry3d> targets;
    targets.reserve(trajectory.size());
    for (const EeSample& s : trajectory.samples) targets.push_back(tcpPose(s));
    return solveTrajectoryIk(chain, targets, seed, options, world);
}

Eigen::VectorXd sceneHomePosture(const KinematicChain& chain, const KitchenScene& scene,
                                 const ArmCollision& world) {
    const Eigen::VectorXd home = homePosture(chain);
    const Eigen::Isometry3d target = scene.baseToWorld().inverse() * scene.robot.home.isometry();
    ArmPathOptions options;
    options.maxJointStep = 1e9;
    const TrajectoryIk ik = solveTrajectoryIk(chain, {target}, home, options, &world);
    return ik.unreachable.empty() ? ik.joints.front() : home;
}

}  // namespace sb
