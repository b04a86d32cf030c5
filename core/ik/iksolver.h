#pragma once
// IK-PSO: inverse kinematics by an inertia-weight particle swarm over the joint limits (section 3.1),
// optionally finished by bounded damped least squares.

#include "ik/ikgoal.h"
#include "ik/ikproblem.h"
#include "ik/ikresult.h"
#include "ik/iksettings.h"
#include "ik/refiner.h"
#include "pso/swarm.h"

#include <memory>

namespace gs {

/// One solver per thread. The constructor allocates; solve() reuses every buffer, so solving frame after
/// frame (a gait) allocates nothing in the swarm's loop.
class IkSolver {
public:
    IkSolver(std::shared_ptr<const KinematicModel> model, const IkSettings& settings);

    const IkSettings& settings() const { return m_settings; }
    const KinematicModel& model() const { return *m_model; }
    void setSeed(std::uint64_t seed);

    /// Solves `goal`. With `warmStart` (dof radians) part of the swarm starts around it.
    /// `control` carries cancellation (std::stop_token), per-iteration and snapshot callbacks.
    IkResult solve(const IkGoal& goal, const PsoControl& control = {}, const Eigen::VectorXd* warmStart = nullptr);

private:
    class Hook;
    std::shared_ptr<const KinematicModel> m_model;
    IkSettings m_settings;
    QString m_settingsError;
    IkProblem m_problem;
    std::unique_ptr<Swarm> m_swarm;
    std::unique_ptr<Refiner> m_refiner;
    Eigen::VectorXd m_x;
};

}  // namespace gs
