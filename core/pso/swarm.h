#pragma once
// The inertia-weight particle swarm (eq. 9-10) over a batch Problem.
//
//   v <- w v + c1 r1 (pbest - x) + c2 r2 (nbest - x),   x <- x + v       (r1, r2 ~ U[0,1) per dimension)
//
// nbest is the best personal best in the particle's neighbourhood (global, ring or von Neumann), which may leave
// the particle itself out (PsoSettings::excludeSelf).
// Every buffer is allocated by the constructor; initialize(), step() and run() allocate nothing
// (the optional history and snapshots allocate only when asked for).

#include "pso/localsearch.h"
#include "pso/problem.h"
#include "pso/psosettings.h"
#include "pso/rng.h"

#include <Eigen/Core>
#include <QString>

#include <chrono>
#include <functional>
#include <memory>
#include <stop_token>
#include <vector>

namespace gs {

/// The whole swarm at one iteration, for drawing it. A value: safe to hand to another thread.
struct SwarmSnapshot {
    int iteration = 0;
    int restarts = 0;           ///< scatterings so far
    long long evaluations = 0;  ///< objective evaluations so far
    double bestFitness = 0.0;
    Eigen::MatrixXd positions;  ///< dimension x particles
    Eigen::VectorXd fitness;    ///< particles: each particle's fitness at its position
    Eigen::VectorXd best;       ///< dimension: the swarm's best so far
    /// IK solves only (IkSolver fills them): every model point of every particle, m, rows in the model's
    /// pointNames() order, one column a particle; and the same points of the best pose. Empty otherwise.
    Eigen::MatrixXd pointsX, pointsY;
    Eigen::VectorXd bestPointsX, bestPointsY;
};

/// Optional observation and control of a run. Unused parts cost nothing.
struct PsoControl {
    std::stop_token stop;  ///< request_stop() on the matching std::stop_source cancels the run
    std::function<void(int iteration, double bestFitness)> onIteration;
    std::function<void(const SwarmSnapshot&)> onSnapshot;  ///< throttled, plus the first and the last
    double snapshotIntervalMs = 33.0;
    bool recordHistory = false;  ///< fill PsoResult::history with the best fitness per iteration
};

struct PsoResult {
    StopReason reason = StopReason::InvalidInput;
    Eigen::VectorXd best;
    double bestFitness = 0.0;
    int iterations = 0;         ///< swarm updates after the initial evaluation
    int restarts = 0;           ///< scatterings after stalls
    long long evaluations = 0;  ///< objective evaluations (one per particle per iteration, plus extras)
    double timeMs = 0.0;
    /// Best fitness after initialisation and after each iteration, and once more after the local search
    /// (PsoSettings::localSearch) when it ran.
    std::vector<double> history;
    QString message;  ///< why, when reason is InvalidInput
};

class Swarm;
/// Lets a caller act between iterations (IK-PSO uses it for local refinement).
class SwarmHook {
public:
    virtual ~SwarmHook() = default;
    /// After initialisation and after each iteration; return true when the goal is met.
    virtual bool afterIteration(Swarm&) { return false; }
    /// When the swarm has stalled (before a restart) or is about to stop unsatisfied; return true when the goal is
    /// met after all.
    virtual bool beforeGivingUp(Swarm&) { return false; }
};

/// Holds a reference to its Problem: it can be neither copied nor moved (own it through a pointer).
class Swarm {
public:
    Swarm(Problem& problem, const PsoSettings& settings);
    Swarm(const Swarm&) = delete;
    Swarm& operator=(const Swarm&) = delete;

    /// Non-empty when the settings or the problem's bounds are unusable (then run() returns InvalidInput).
    const QString& error() const { return m_error; }
    const PsoSettings& settings() const { return m_settings; }
    /// The seed of the next initialize() (which re-seeds, so every run is reproducible).
    void setSeed(std::uint64_t seed) { m_settings.seed = seed; }

    /// Random positions and velocities from the seed; with `warmStart` (dimension values), part of the
    /// swarm around it (its first particle exactly on it, clamped into the bounds).
    void initialize(const Eigen::VectorXd* warmStart = nullptr);
    /// Scatters every particle uniformly anew (continuing the random stream) with fresh personal bests, so the
    /// new swarm is not pulled back into the old basin. The best so far is archived and recalled when the run
    /// ends better than what the new swarm finds: nothing found is lost.
    void restart();
    /// One synchronous iteration: move every particle, evaluate, update the bests.
    void step();
    /// initialize() and step() until a stop condition holds.
    PsoResult run(const PsoControl& control = {}, SwarmHook* hook = nullptr,
                  const Eigen::VectorXd* warmStart = nullptr);

    int iteration() const { return m_iteration; }
    int restartsDone() const { return m_restarts; }
    long long evaluations() const { return m_evaluations; }
    double bestFitness() const { return m_bestFit; }
    const Eigen::VectorXd& bestPosition() const { return m_best; }
    bool bestImprovedLastStep() const { return m_improved; }
    const Eigen::MatrixXd& positions() const { return m_x; }
    /// Each particle's best position so far (dimension x particles) and its fitness (particles).
    const Eigen::MatrixXd& personalBests() const { return m_pbest; }
    const Eigen::VectorXd& personalBestFitness() const { return m_pbestFit; }
    const Eigen::MatrixXd& velocities() const { return m_v; }
    SwarmSnapshot snapshot() const;

    /// Particle indices in particle i's neighbourhood, ascending (itself included unless settings().excludeSelf).
    std::vector<int> neighbourhood(int i) const;

    /// Offers a point found elsewhere (local search). If it beats the best, it becomes the personal best of
    /// the best particle and the swarm's best. `evaluationsSpent` is added to the count.
    void offerBest(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness, long long evaluationsSpent);
    /// Counts evaluations spent elsewhere (a local search whose point is not offered) against the budget.
    void addEvaluations(long long evaluationsSpent) { m_evaluations += evaluationsSpent; }
    /// A fitness reached elsewhere and kept from the swarm (a local minimum it must not be pulled into): from now on
    /// the swarm's progress counts against stalls only once it beats this. Without it, a swarm creeping toward a
    /// basin already known improves a little every few iterations, never stalls, and runs to its iteration budget.
    void noteBestElsewhere(double fitness)
    {
        if (fitness < m_stallRef)
            m_stallRef = fitness;
    }

    /// Iterations the inertia schedule spans: maxIterations, less the local search's share of the budget.
    int scheduledIterations() const { return m_scheduled; }

private:
    double uniform01() { return m_rng.uniform01(); }
    enum class LocalEnd { Ended, GoalMet, Cancelled, TimedOut };
    /// The local search from the best (PsoSettings::localSearch) with what is left of the budget, then from the
    /// other particles' bests while budget is left; how it ended.
    LocalEnd localSearch(const PsoControl& control, std::chrono::steady_clock::time_point started);
    /// The run's goal: the target fitness, or the problem satisfied.
    bool meetsGoal(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness);
    /// Whether the time budget (if any) is spent, counting from `started`.
    bool outOfTime(std::chrono::steady_clock::time_point started) const;
    void updateBests();
    void recallArchive();
    /// `x` becomes the swarm's best (and the best particle's own), whatever its fitness.
    void adoptBest(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness);

    Problem& m_problem;
    PsoSettings m_settings;
    QString m_error;
    int m_dim = 0;
    int m_n = 0;
    Eigen::VectorXd m_lb, m_ub, m_range, m_vmax;
    std::vector<char> m_periodic;
    Eigen::MatrixXd m_x, m_v, m_pbest;
    Eigen::VectorXd m_fit, m_pbestFit, m_best;
    std::vector<int> m_nbOffset, m_nbIndex, m_nbest;
    SwarmRng m_rng;
    double m_bestFit = 0.0;
    int m_bestIndex = 0;
    int m_iteration = 0;
    long long m_evaluations = 0;
    bool m_improved = false;
    // Stagnation bookkeeping.
    double m_stallRef = 0.0;
    int m_lastGain = 0;
    int m_restarts = 0;
    Eigen::VectorXd m_archive;
    double m_archiveFit = 0.0;
    // Budget: the swarm's own evaluation cap (0: none) and the whole budget, the local search's share included.
    long long m_swarmCap = 0;
    long long m_budget = 0;
    int m_scheduled = 0;
    std::unique_ptr<LocalSearch> m_local;  ///< only with PsoSettings::localSearch
    Eigen::VectorXd m_localX;              ///< the local search's point: each start, then where it went
    std::vector<int> m_order;              ///< particles by their best's fitness, for the local search's starts
};

}  // namespace gs
