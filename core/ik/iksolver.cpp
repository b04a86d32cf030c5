#include "ik/iksolver.h"

#include <QLocale>

#include <chrono>
#include <cmath>
#include <limits>

namespace gs {

/// Runs the local refinement between swarm iterations and once more before the swarm gives up.
class IkSolver::Hook final : public SwarmHook {
public:
    explicit Hook(IkSolver& s)
        : m_s(s)
    {
    }
    int refinements = 0;
    bool solved = false;  ///< a refinement met the tolerances: m_s.m_x holds that pose
    double solvedFitness = 0.0;

    bool afterIteration(Swarm& swarm) override
    {
        if (!m_s.m_settings.refine || !swarm.bestImprovedLastStep())
            return false;
        if (m_lastIteration >= 0 && swarm.iteration() - m_lastIteration < m_s.m_settings.refineEvery)
            return false;
        // Judged on the targets alone: a reference pull must not keep a nearly exact pose from refinement.
        const double threshold = m_s.m_problem.costAtRelativeError(m_s.m_settings.refineBelow);
        const double cost =
            m_s.m_problem.hasPull() ? m_s.m_problem.targetCostAt(swarm.bestPosition()) : swarm.bestFitness();
        if (cost > threshold)
            return false;
        return refineBest(swarm);
    }
    bool beforeGivingUp(Swarm& swarm) override
    {
        if (!m_s.m_settings.refine || m_lastIteration == swarm.iteration())
            return false;
        return refineBest(swarm);
    }

private:
    bool refineBest(Swarm& swarm)
    {
        m_lastIteration = swarm.iteration();
        ++refinements;
        m_s.m_x = swarm.bestPosition();
        const Refiner::Outcome o = m_s.m_refiner->refine(m_s.m_x, m_s.m_settings.refineMaxIterations);
        solved = m_s.m_problem.withinTolerance({o.residual, o.angleResidual});
        // With a reference pull the exact pose may score worse than the swarm's compromise; it is the answer
        // all the same (targets first), and the swarm keeps searching from its own best otherwise.
        solvedFitness = m_s.m_problem.hasPull() ? m_s.m_problem.fitnessAt(m_s.m_x) : o.fitness;
        swarm.offerBest(m_s.m_x, solvedFitness, 0);
        return solved;
    }
    IkSolver& m_s;
    int m_lastIteration = -1;
};

IkSolver::IkSolver(std::shared_ptr<const KinematicModel> model, const IkSettings& settings)
    : m_model(std::move(model))
    , m_settings(settings)
    , m_settingsError(formatErrors(settings.validate()))
    , m_problem(m_model, settings.pso.particles)
{
    m_problem.setTolerances(m_settings.tolerance, m_settings.angleTolerance);
    m_swarm = std::make_unique<Swarm>(m_problem, m_settings.pso);
    m_x.resize(m_model->dof());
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
    return QString();
}

IkResult IkSolver::solve(const IkGoal& goal, const PsoControl& control, const Eigen::VectorXd* warmStart)
{
    const auto t0 = std::chrono::steady_clock::now();
    IkResult r;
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
    if (!error.isEmpty()) {
        r.status = StopReason::InvalidInput;
        r.message = error;
        return r;
    }
    if (!m_refiner)
        m_refiner = std::make_unique<Refiner>(m_problem);
    m_problem.resetEvaluationCount();

    Hook hook(*this);
    PsoResult pr;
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
        pr = m_swarm->run(drawn, &hook, warmStart);
    } else {
        pr = m_swarm->run(control, &hook, warmStart);
    }

    r.angles = hook.solved ? m_x : pr.best;
    r.fitness = hook.solved ? hook.solvedFitness : pr.bestFitness;
    r.iterations = pr.iterations;
    r.refinements = hook.refinements;
    r.history = pr.history;
    const GoalErrors errors = m_problem.errorsAt(r.angles);
    r.residual = errors.point;
    r.angleResidual = errors.angle;
    m_problem.achievedAt(r.angles, r.achieved, r.achievedAngles, r.com);
    // Honesty: the status says converged only when the residuals really are within the tolerances.
    const bool within = m_problem.withinTolerance(errors);
    if (pr.reason == StopReason::Converged && !within)
        r.status = StopReason::MaxIterations;
    else if (within && pr.reason != StopReason::Cancelled)
        r.status = StopReason::Converged;
    else
        r.status = pr.reason;
    r.evaluations = m_problem.evaluationCount();
    r.timeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace gs
