// The terms of the latent planner's cost besides the contact: each holds what it precomputed
// from the skill's own decoding and adds its weighted gradient in z. A new term is one class
// here and one line in makeCostTerms (docs/architecture.md, "A latent-planner term").
#pragma once

#include "core/model/eigen_gcc12.h"

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/model/vq_cnmp.h"
#include "core/plan/latent_planner.h"

namespace sb {

class CostTerm {
public:
    virtual ~CostTerm() = default;
    // Adds the term's gradient at z to grad; `iteration` counts the planner's steps from 0.
    virtual void addGradient(const VqCnmp& model, const Eigen::VectorXd& z, int iteration,
                             Eigen::VectorXd& grad) = 0;
};

// What the terms are built from: the skill's code, the position and gripper channels, the
// target and, at the skill's own decoding, the contact time and point.
struct CostContext {
    const VqCnmp& model;
    const Eigen::VectorXd& start;
    const std::vector<int>& position;  // x, y, z channels
    int gripper = -1;
    const Eigen::Vector3d& target;
    double contactTime = 0.0;
    const Eigen::Vector3d& contactPoint;
};

// The terms the options switch on, in the order their gradients are added: path, approach,
// clearance (with a scene that has obstacles), ends.
std::vector<std::unique_ptr<CostTerm>> makeCostTerms(const CostContext& context,
                                                     const LatentPlanOptions& options,
                                                     const PlanScene* scene);

}  // namespace sb
