// Minimum-jerk keyframe interpolation.
#include "core/sim/motion.h"
#include "core/util/diagnostic.h"

#include <algorithm>
#include <stdexcept>

namespace sb {

double minimumJerk(double s) {
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

EeTrajectory sampleMotion(const std::vector<MotionKey>& keys, int samples, double rate) {
    if (keys.size() < 2 || samples < 2 || rate <= 0.0) {
        throw Error("sampleMotion needs two keys, two samples and a rate > 0");
    }
    double total = 0.0;
    for (std::size_t k = 1; k < keys.size(); ++k) total += keys[k].duration;
    const double span = (samples - 1) / rate;
    const double scale = span / total;
    std::vector<double> ends(keys.size(), 0.0);  // time each key is reached
    for (std::size_t k = 1; k < keys.size(); ++k) ends[k] = ends[k - 1] + keys[k].duration * scale;

    // Keep consecutive keys in one quaternion hemisphere so the written qx..qw never jump sign.
    std::vector<Eigen::Quaterniond> q(keys.size());
    q[0] = keys[0].orientation.normalized();
    for (std::size_t k = 1; k < keys.size(); ++k) {
        q[k] = keys[k].orientation.normalized();
        if (q[k].dot(q[k - 1]) < 0.0) q[k].coeffs() = -q[k].coeffs();
    }

    EeTrajectory traj;
    traj.samples.reserve(samples);
    std::size_t seg = 1;
    for (int i = 0; i < samples; ++i) {
        const double t = i == samples - 1 ? span : i / rate;
        while (seg + 1 < keys.size() && t > ends[seg]) ++seg;
        const MotionKey& a = keys[seg - 1];
        const MotionKey& b = keys[seg];
        const double len = ends[seg] - ends[seg - 1];
        const double u = minimumJerk(len > 0.0 ? (t - ends[seg - 1]) / len : 1.0);
        EeSample s;
        s.t = t;
        s.position = a.position + u * (b.position - a.position);
        s.orientation = q[seg - 1].slerp(u, q[seg]).normalized();
        s.gripper = a.gripper + u * (b.gripper - a.gripper);
        traj.samples.push_back(s);
    }
    return traj;
}

}  // namespace sb
