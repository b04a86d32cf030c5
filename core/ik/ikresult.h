#pragma once

#include "pso/stopreason.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace gs {

/// The outcome of one IK solve: always the best pose found, with its true residuals.
/// An unreachable target gives the best effort (the closest pose found) with its true residual, and a status other
/// than Converged: Unreachable when the geometry proves it, Stalled or MaxIterations when it is merely not found.
struct IkResult {
    StopReason status = StopReason::InvalidInput;
    QString message;                        ///< InvalidInput: what was wrong; Unreachable: why, in a sentence
    Eigen::VectorXd angles;                 ///< radians, model joint order
    std::vector<Eigen::Vector2d> achieved;  ///< per goal point, m
    std::vector<double> achievedAngles;     ///< per goal angle, rad
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    double residual = 0.0;       ///< m: the largest point-goal distance
    double angleResidual = 0.0;  ///< rad: the largest angle-goal error
    /// Unreachable: m, the proven distance between a point and its target that no pose inside the limits closes
    /// (a lower bound on `residual`; equal to it when the best effort is the closest pose). 0 otherwise.
    double unreachableBy = 0.0;
    double fitness = 0.0;
    int iterations = 0;
    int restarts = 0;           ///< scatterings of the swarm after stalls
    long long evaluations = 0;  ///< forward-kinematics evaluations (particles, refinement, checks)
    int refinements = 0;
    double timeMs = 0.0;
    std::vector<double> history;  ///< best fitness per iteration, when asked for
    bool converged() const { return status == StopReason::Converged; }
};

}  // namespace gs
