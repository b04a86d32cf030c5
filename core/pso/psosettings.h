#pragma once
// Settings of the inertia-weight PSO (eq. 9-10), with names for files and the command line.

#include "base/fielderror.h"
#include "pso/stopreason.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>

namespace gs {

enum class InertiaMode {
    Constant,      ///< w fixed
    Linear,        ///< w from wStart to wEnd over the iteration budget (Shi and Eberhart: 0.9 -> 0.4)
    Constriction,  ///< Clerc: v = chi (v + c1 r1 (p - x) + c2 r2 (g - x)), chi = 0.7298, c1 = c2 = 2.05
};
enum class Topology { Global, Ring, VonNeumann };
enum class BoundHandling {
    Clamp,    ///< put the coordinate on the bound and zero that velocity component (default)
    Reflect,  ///< mirror the coordinate into the box and reverse that velocity component
    Reseed,   ///< draw that coordinate anew, uniform in its range, and zero that velocity component
};

/// Names in enum order, as files and the command line spell them.
inline constexpr const char* kInertiaNames[] = {"constant", "linear", "constriction"};
inline constexpr const char* kTopologyNames[] = {"global", "ring", "vonneumann"};
inline constexpr const char* kBoundHandlingNames[] = {"clamp", "reflect", "reseed"};

QString nameOf(InertiaMode m);
QString nameOf(Topology t);
QString nameOf(BoundHandling b);
std::optional<InertiaMode> inertiaModeFromString(const QString& s);
std::optional<Topology> topologyFromString(const QString& s);
std::optional<BoundHandling> boundHandlingFromString(const QString& s);

struct PsoSettings {
    int particles = 24;
    int maxIterations = 5000;  ///< as in the paper
    InertiaMode inertia = InertiaMode::Constant;
    double w = 0.7298;          ///< Constant mode
    double wStart = 0.9;        ///< Linear mode
    double wEnd = 0.4;          ///< Linear mode
    double chi = 0.7298;        ///< Constriction mode
    double c1 = 1.49618;        ///< cognitive acceleration (Clerc's constriction uses 2.05: set it with the mode)
    double c2 = 1.49618;        ///< social acceleration (likewise)
    double vmaxFraction = 0.5;  ///< |v_d| <= vmaxFraction * (upper_d - lower_d)
    Topology topology = Topology::Global;
    int ringNeighbours = 1;  ///< Ring: neighbours on each side
    BoundHandling bounds = BoundHandling::Clamp;
    double targetFitness = 0.0;    ///< stop when the best fitness <= this
    int stallIterations = 0;       ///< stop after this many iterations without gain (0: never)
    int restarts = 0;              ///< on a stall, scatter the swarm anew (keeping the best) up to this many times
    double stallTolerance = 1e-9;  ///< a gain counts when f_new < f_old * (1 - stallTolerance)
    double timeBudgetMs = 0.0;     ///< stop after this wall time (0: no budget)
    std::uint64_t seed = 1;
    double warmFraction = 0.5;  ///< with a warm start: share of the swarm seeded around the pose
    double warmSpread = 0.05;   ///< with a warm start: half-width around the pose, as a fraction of each range
    /// Stop (as max_iterations) before a step or a restart would take the evaluation count past this (0: no
    /// limit). Restarts cost a swarm's worth of evaluations but no iteration: this budget holds either way.
    long long maxEvaluations = 0;
    /// The social attractor (nbest) is the best personal best among the particle's neighbours other than itself
    /// (pagmo's lbest; global: everyone else). With false (the default), a particle that leads its neighbourhood is
    /// pulled only toward its own best, so its velocity dies away and it stops exploring; with true it is still
    /// pulled toward the runner-up. Needs at least 2 particles.
    bool excludeSelf = false;
    /// Share of the evaluation budget (particles x (maxIterations + 1), or maxEvaluations when that is smaller)
    /// kept for a local search from the swarm's best when the swarm stops unsatisfied (core/pso/localsearch.h): the
    /// swarm's iterations, and a linear inertia's schedule, end that much earlier. When the search ends in a local
    /// minimum with budget left, it goes on from the other particles' bests, best first. 0: none (the paper's swarm).
    double localSearch = 0.0;

    /// Clerc's constriction as published: chi = 0.7298, c1 = c2 = 2.05.
    void useConstriction()
    {
        inertia = InertiaMode::Constriction;
        chi = 0.7298;
        c1 = c2 = 2.05;
    }
    /// Every problem (empty when valid), paths as in the files ("pso.c1").
    FieldErrors validate() const;
    bool operator==(const PsoSettings&) const = default;
};

}  // namespace gs
