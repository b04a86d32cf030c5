#include "ik/iksolver.h"

#include <QLocale>

#include <chrono>
#include <cmath>
#include <limits>

namespace gs {

IkSolver::IkSolver(std::shared_ptr<const KinematicModel> model, const IkSettings& settings)
    : m_model(std::move(model))
    , m_settings(settings)
    , m_settingsError(formatErrors(settings.validate()))
    , m_problem(m_model, settings.pso.particles)
{
    m_problem.setTolerances(m_settings.tolerance, m_settings.angleTolerance);
    m_swarm = std::make_unique<Swarm>(m_problem, m_settings.pso);
    m_reach = std::make_unique<Reachability>(*m_model, m_problem.lowerBounds(), m_problem.upperBounds());
    m_witness.resize(m_model->dof());
}

void IkSolver::setSeed(std::uint64_t seed)
{
    m_settings.pso.seed = seed;
    m_swarm->setSeed(seed);
}

void IkSolver::setSettings(const IkSettings& settings)
{
    m_settings = settings;
    m_settingsError = formatErrors(settings.validate());
    m_problem.setTolerances(m_settings.tolerance, m_settings.angleTolerance);
    if (m_settingsError.isEmpty())
        m_problem.setParticles(m_settings.pso.particles);
    m_swarm = std::make_unique<Swarm>(m_problem, m_settings.pso);
}

QString IkSolver::setLimits(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
{
    if (QString e = m_problem.setBounds(lower, upper); !e.isEmpty())
        return e;
    m_swarm = std::make_unique<Swarm>(m_problem, m_settings.pso);  // the swarm copies its bounds
    m_reach = std::make_unique<Reachability>(*m_model, m_problem.lowerBounds(), m_problem.upperBounds());
    return QString();
}

QString IkSolver::takeGoal(const IkGoal& goal, const Eigen::VectorXd* warmStart)
{
    QString error = m_settingsError;
    if (error.isEmpty())
        error = m_swarm->error();
    if (error.isEmpty())
        error = m_problem.setGoal(goal);
    if (error.isEmpty() && warmStart) {
        if (warmStart->size() != m_model->dof())
            error = QStringLiteral("warm start has %1 angles, the robot has %2 joints")
                        .arg(warmStart->size())
                        .arg(m_model->dof());
        else if (!warmStart->allFinite())
            error = QStringLiteral("warm start has a non-finite angle");
    }
    return error;
}

SwarmSnapshot IkSolver::snapshotOfOne(const IkResult& r)
{
    SwarmSnapshot snap;
    snap.evaluations = m_problem.evaluationCount();
    snap.bestFitness = r.fitness;
    snap.positions = r.angles;
    snap.fitness = Eigen::VectorXd::Constant(1, r.fitness);
    snap.best = r.angles;
    m_problem.modelPoints(snap.positions, snap.pointsX, snap.pointsY);
    snap.bestPointsX = snap.pointsX.col(0);
    snap.bestPointsY = snap.pointsY.col(0);
    return snap;
}

PsoResult IkSolver::runSwarm(const PsoControl& control, RefinementHook& hook, const Eigen::VectorXd* warmStart)
{
    if (control.onSnapshot) {  // the same control, with every particle's model points added to each snapshot
        PsoControl drawn = control;
        drawn.onSnapshot = [&](const SwarmSnapshot& snap) {
            SwarmSnapshot s = snap;
            m_problem.modelPoints(s.positions, s.pointsX, s.pointsY);
            Eigen::MatrixXd bx, by;
            m_problem.modelPoints(s.best, bx, by);
            s.bestPointsX = bx.col(0);
            s.bestPointsY = by.col(0);
            control.onSnapshot(s);
        };
        return m_swarm->run(drawn, &hook, warmStart);
    }
    return m_swarm->run(control, &hook, warmStart);
}

IkResult IkSolver::solve(const IkGoal& goal, const PsoControl& control, const Eigen::VectorXd* warmStart)
{
    const auto t0 = std::chrono::steady_clock::now();
    IkResult r;
    if (const QString error = takeGoal(goal, warmStart); !error.isEmpty()) {
        r.status = StopReason::InvalidInput;
        r.message = error;
        return r;
    }
    if (!m_refiner) {
        m_refiner = std::make_unique<Refiner>(m_problem);
        m_hook = std::make_unique<RefinementHook>(m_problem, *m_refiner);
    }
    m_hook->reset(m_settings);
    m_problem.resetEvaluationCount();
    RefinementHook& hook = *m_hook;

    // A proof that no pose reaches the goal: the rings first (no trigonometry); the exact cases when they prove
    // something, or later, once the first refinements have failed (the hook).
    Reachability::Verdict proof = m_reach->quick(m_problem);
    if (proof.proven)  // the tightest bound, and the closest pose when it is known
        proof = m_reach->exact(m_problem, m_witness);
    if (proof.proven && proof.optimalPose && !control.stop.stop_requested()) {
        // The closest pose is known: the answer, without a search.
        r.angles = m_witness;
        r.fitness = m_problem.fitnessAt(r.angles);
        return finish(r, StopReason::Unreachable, proof, t0);
    }
    if (proof.proven)
        hook.setProof(proof);
    else if (m_reach->hasExact(m_problem))
        hook.deferProof(*m_reach, m_witness);

    if (warmStart && m_settings.refine && !proof.proven && !control.stop.stop_requested() &&
        hook.refineWarmStart(*warmStart)) {
        // Tracking (a gait frame after frame, a target dragged): the previous pose, refined alone, met the goal;
        // the swarm searches only when it does not.
        r.angles = hook.solution();
        r.fitness = hook.solutionFitness();
        r.refinements = hook.refinements();
        if (control.recordHistory)
            r.history = {r.fitness};
        if (control.onSnapshot)  // the one pose the solve used, drawn as a swarm of one
            control.onSnapshot(snapshotOfOne(r));
        return finish(r, StopReason::Converged, proof, t0);
    }

    const PsoResult pr = runSwarm(control, hook, warmStart);

    if (hook.solved()) {
        r.angles = hook.solution();
        r.fitness = hook.solutionFitness();
    } else if (hook.bestTrapFitness() < pr.bestFitness) {  // a refinement's local minimum the swarm never beat
        r.angles = hook.bestTrap();
        r.fitness = hook.bestTrapFitness();
    } else {
        r.angles = pr.best;
        r.fitness = pr.bestFitness;
    }
    proof = hook.proof();
    const bool optimal = proof.proven && r.fitness <= proof.costBound * (1.0 + 1e-9);
    if (!hook.solved() && !optimal && m_settings.refine && pr.reason != StopReason::Cancelled) {
        // The best effort, polished to its minimum: the search gave crawling refinements up early.
        const Refiner::Outcome o = m_refiner->refine(r.angles, m_settings.refineMaxIterations, false);
        r.fitness = m_problem.hasPull() ? m_problem.fitnessAt(r.angles) : o.fitness;
    }
    r.iterations = pr.iterations;
    r.restarts = pr.restarts;
    r.refinements = hook.refinements();
    r.history = pr.history;
    StopReason reason = pr.reason;
    if (proof.proven && reason != StopReason::Cancelled)
        reason = StopReason::Unreachable;
    else if (reason == StopReason::Converged)  // the swarm or a refinement said so: checked below
        reason = StopReason::MaxIterations;
    return finish(r, reason, proof, t0);
}

IkResult& IkSolver::finish(IkResult& r, StopReason reason, const Reachability::Verdict& proof,
                           std::chrono::steady_clock::time_point t0)
{
    const GoalErrors errors = m_problem.errorsAt(r.angles);
    r.residual = errors.point;
    r.angleResidual = errors.angle;
    m_problem.achievedAt(r.angles, r.achieved, r.achievedAngles, r.com);
    // Honesty: the status says converged only when the residuals really are within the tolerances (a proof can
    // never be wrong about that: it demands a gap beyond the tolerance).
    const bool within = m_problem.withinTolerance(errors);
    r.status = within && reason != StopReason::Cancelled ? StopReason::Converged : reason;
    if (r.status == StopReason::Unreachable) {
        r.unreachableBy = proof.gap;
        r.message = m_reach->explain(m_problem, proof);
    }
    r.evaluations = m_problem.evaluationCount();
    r.timeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace gs
