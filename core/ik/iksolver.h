#pragma once
// IK-PSO: inverse kinematics by an inertia-weight particle swarm over the joint limits (section 3.1),
// optionally finished by bounded damped least squares.

#include "ik/ikgoal.h"
#include "ik/ikproblem.h"
#include "ik/ikresult.h"
#include "ik/iksettings.h"
#include "ik/reachability.h"
#include "ik/refinementhook.h"
#include "ik/refiner.h"
#include "pso/swarm.h"

#include <chrono>
#include <memory>

namespace gs {

/// One solver per thread. The constructor allocates; solve() reuses every buffer, so solving frame after
/// frame (a gait) allocates nothing in the swarm's loop. Its swarm refers to its problem, so a solver can be
/// neither copied nor moved: keep it in place or behind a pointer (std::unique_ptr).
class IkSolver {
public:
    IkSolver(std::shared_ptr<const KinematicModel> model, const IkSettings& settings);
    IkSolver(const IkSolver&) = delete;
    IkSolver& operator=(const IkSolver&) = delete;

    const IkSettings& settings() const { return m_settings; }
    const KinematicModel& model() const { return *m_model; }
    void setSeed(std::uint64_t seed);
    /// New settings for the next solve(), exactly as given (nothing is overridden). Keeps the model, the problem
    /// and its workspaces; only the swarm is rebuilt, and the workspaces only when the particle count changes.
    /// Invalid settings make the next solve() return InvalidInput with the message.
    void setSettings(const IkSettings& settings);
    /// Searches inside [lower, upper] (radians, dof() values each) instead of the model's joint limits, from the
    /// next solve() on. Empty when usable, otherwise the message (and the old bounds stay).
    QString setLimits(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
    const Eigen::VectorXd& lowerLimits() const { return m_problem.lowerBounds(); }
    const Eigen::VectorXd& upperLimits() const { return m_problem.upperBounds(); }

    /// Solves `goal`. With `warmStart` (dof radians) part of the swarm starts around it.
    /// A goal the model's geometry proves unreachable (Reachability) ends as StopReason::Unreachable at once or after a
    /// short search for the best effort, with the distance that cannot be closed (IkResult::unreachableBy).
    /// `control` carries cancellation (std::stop_token), per-iteration and snapshot callbacks; the snapshots
    /// also carry every particle's model points (SwarmSnapshot::pointsX/Y), computed on the solving thread.
    IkResult solve(const IkGoal& goal, const PsoControl& control = {}, const Eigen::VectorXd* warmStart = nullptr);

private:
    /// Sets the problem's goal and checks the warm start: why the solve cannot start (the settings', the swarm's,
    /// the goal's or the warm start's problem), or empty.
    QString takeGoal(const IkGoal& goal, const Eigen::VectorXd* warmStart);
    /// The one pose a tracking solve used, as a swarm of one for the snapshot callback.
    SwarmSnapshot snapshotOfOne(const IkResult& r);
    /// The swarm's search, each snapshot given every particle's model points when the control wants snapshots.
    PsoResult runSwarm(const PsoControl& control, RefinementHook& hook, const Eigen::VectorXd* warmStart);
    /// Fills in what every result carries (errors, achieved points, status, counts, time) for `r.angles`.
    IkResult& finish(IkResult& r, StopReason reason, const Reachability::Verdict& proof,
                     std::chrono::steady_clock::time_point t0);

    std::shared_ptr<const KinematicModel> m_model;
    IkSettings m_settings;
    QString m_settingsError;
    IkProblem m_problem;
    std::unique_ptr<Swarm> m_swarm;
    std::unique_ptr<Refiner> m_refiner;
    std::unique_ptr<RefinementHook> m_hook;  ///< refers to m_refiner: made with it
    std::unique_ptr<Reachability> m_reach;   ///< for the current bounds
    Eigen::VectorXd m_witness;               ///< dof: the closest pose a proof found
};

}  // namespace gs
