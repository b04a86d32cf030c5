#pragma once

#include "pso/stopreason.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace gs {

/// The outcome of one IK solve: always the best pose found, with its true residuals.
/// An unreachable target gives the best effort and a status other than Converged.
struct IkResult {
    StopReason status = StopReason::InvalidInput;
    QString message;                        ///< for InvalidInput: what was wrong
    Eigen::VectorXd angles;                 ///< radians, model joint order
    std::vector<Eigen::Vector2d> achieved;  ///< per goal point, m
    std::vector<double> achievedAngles;     ///< per goal angle, rad
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    double residual = 0.0;       ///< m: the largest point-goal distance
    double angleResidual = 0.0;  ///< rad: the largest angle-goal error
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
