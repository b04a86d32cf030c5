#pragma once
// When IK-PSO refines, and from where: the swarm's hook between iterations (IkSolver owns one).
//
// - A warm start (tracking: a gait's previous frame, a dragged target): refined alone before the swarm, which
//   searches only when that fails.
// - A new swarm (the first evaluation, each restart): the refiner starts from its best particle at once, and, while
//   that lands in a local minimum outside the tolerances (a trap: typically joints pinned on their limits), from the
//   next-best particles that lie apart from every trap found so far, up to IkSettings::refineStarts.
// - Between iterations: from the swarm's best, when it improved and is close enough (IkSettings::refineBelow), at
//   most every refineEvery iterations, and never from inside a trap already found.
// - Before a restart or giving up: once more from the swarm's best.
// A trap is kept apart from the swarm: offering it would make it the swarm's best, pull every particle into it and
// stall the search until a restart. It stays the answer only if nothing better turns up.
//
// A goal proven unreachable (core/ik/reachability.h) is searched for its best effort only: no restart, and it stops
// as soon as no pose can do better (the targets' cost at the proven bound), or after stallIterations (50 when stalls
// are off) iterations. A proof that needs trigonometry (a chain's exact two-link case) waits until the first round of
// refinements has failed, so a reachable goal never pays for it.

#include "ik/ikproblem.h"
#include "ik/iksettings.h"
#include "ik/reachability.h"
#include "ik/refiner.h"
#include "pso/swarm.h"

#include <Eigen/Core>

namespace gs {

class RefinementHook final : public SwarmHook {
public:
    /// Holds references to both; allocates its buffers for the problem's dimension.
    RefinementHook(IkProblem& problem, Refiner& refiner);
    RefinementHook(const RefinementHook&) = delete;
    RefinementHook& operator=(const RefinementHook&) = delete;

    /// Before each solve. Allocates nothing (unless the problem's dimension changed).
    void reset(const IkSettings& settings);
    /// The goal is proven unreachable: search for the best effort only.
    void setProof(const Reachability::Verdict& proof);
    /// Try reach.exact() once the first round of refinements has failed, writing its pose to `witness` (dof values).
    void deferProof(const Reachability& reach, Eigen::VectorXd& witness);
    const Reachability::Verdict& proof() const { return m_proof; }
    /// Before the swarm, with a warm start: refines that pose (clamped into the bounds) alone. True when it meets
    /// the goal (solution()); otherwise it is remembered like any other refinement (a trap, or the best effort).
    bool refineWarmStart(const Eigen::VectorXd& warm);
    bool afterIteration(Swarm& swarm) override;
    bool beforeGivingUp(Swarm& swarm) override;

    int refinements() const { return m_refinements; }
    /// A refinement met the tolerances: solution() is that pose, solutionFitness() its full fitness.
    bool solved() const { return m_solved; }
    const Eigen::VectorXd& solution() const { return m_x; }
    double solutionFitness() const { return m_xFitness; }
    /// The lowest-fitness trap found (a refinement's local minimum outside the tolerances), which the swarm never
    /// saw: the answer when it beats the swarm's own best. Fitness +infinity when there is none.
    const Eigen::VectorXd& bestTrap() const { return m_trapBest; }
    double bestTrapFitness() const { return m_trapBestFitness; }

private:
    bool refineFreshSwarm(Swarm& swarm);
    bool refineFrom(Swarm& swarm, const Eigen::Ref<const Eigen::VectorXd>& start);
    /// Refines m_x (which came from `start`) and sorts the outcome: solved, a trap, or progress (returns 0, 1, 2).
    int refineHere(const Eigen::Ref<const Eigen::VectorXd>& start, long long& spent);
    bool nearTrap(const Eigen::Ref<const Eigen::VectorXd>& x) const;
    void addTrap(const Eigen::Ref<const Eigen::VectorXd>& x);
    bool closeEnough(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness);
    bool bestEffortDone(const Swarm& swarm);
    bool tryDeferredProof(const Swarm& swarm);
    double targetCost(const Swarm& swarm);

    IkProblem& m_problem;
    Refiner& m_refiner;
    IkSettings m_settings;
    int m_refinements = 0;
    bool m_solved = false;
    Eigen::VectorXd m_x;      ///< the pose being refined; the solution once solved
    Eigen::VectorXd m_start;  ///< a warm start, clamped into the bounds
    double m_xFitness = 0.0;
    int m_lastIteration = -1;  ///< of the last refinement
    int m_restartsSeen = -1;   ///< the swarm's restart count at the last call (-1: none yet)
    Eigen::MatrixXd m_traps;   ///< dimension x kTrapCapacity: starts and ends of refinements that were trapped
    int m_trapCount = 0;       ///< entries used (a ring: the oldest is overwritten)
    int m_trapNext = 0;
    Eigen::VectorXi m_tried;  ///< particles: refined from since the swarm was last new
    Eigen::VectorXd m_trapBest;
    double m_trapBestFitness = 0.0;
    Reachability::Verdict m_proof;
    int m_proofIteration = 0;  ///< the swarm's iteration when the proof came
    const Reachability* m_deferred = nullptr;
    Eigen::VectorXd* m_witness = nullptr;
};

}  // namespace gs
