#pragma once

#include "pso/psosettings.h"

namespace gs {

/// IK-PSO settings. Convergence is judged on the residuals (tolerance, angleTolerance), never on a raw fitness
/// value. pso.targetFitness is honoured as given: the swarm also stops once its best fitness is at or below it
/// (default 0: only an exact hit), and the status is still converged only within the tolerances.
struct IkSettings {
    PsoSettings pso = defaultPso();
    /// m: every point goal within this distance means converged. The one absolute length of the solver (the user's
    /// accuracy): every other threshold is relative to the model's KinematicModel::lengthScale().
    double tolerance = 1e-6;
    double angleTolerance = 1e-4;  ///< rad: every angle goal within this means converged
    /// Polish the swarm's best with bounded damped least squares (Levenberg-Marquardt inside the joint
    /// limits). On by default: see BENCHMARKS.md (pure PSO against PSO + refinement).
    bool refine = true;
    /// Refine once the swarm's best is this close to its targets, as a fraction of the model's length scale L:
    /// its targets' cost under refineBelow^2 (L^2 * point weights + angle weights), i.e. every point within
    /// refineBelow * L and every angle within refineBelow rad, on average. Scale-free. The default, 1, refines from
    /// the first evaluation on nearly every goal: measured best (BENCHMARKS.md, section 1), the swarm's global search
    /// chooses the starting points and takes over only when they all lead into local minima.
    double refineBelow = 1.0;
    /// When a swarm is new (the first evaluation, each restart): refinements from its best distinct particles, best
    /// first, while each lands in a local minimum outside the tolerances.
    int refineStarts = 4;
    int refineEvery = 5;  ///< at most one refinement per this many iterations
    int refineMaxIterations = 40;

    /// IK defaults over the generic PSO ones, chosen by measurement (BENCHMARKS.md): a ring neighbourhood keeps the
    /// swarm from collapsing into a joint-limit corner, and short stalls with restarts give it fresh basins.
    static PsoSettings defaultPso();  ///< the "gaitswarm" preset (core/pso/psopresets.h)
    /// Every problem of the PSO and the IK settings (empty when valid), paths as in the files ("pso.tolerance_m").
    FieldErrors validate() const;
    bool operator==(const IkSettings&) const = default;
};

}  // namespace gs
