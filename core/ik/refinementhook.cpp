#include "ik/refinementhook.h"

#include "base/units.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs {

namespace {
constexpr int kTrapCapacity = 16;
/// Two poses are in the same trap's reach when every joint is within this share of its range of the other's.
constexpr double kTrapRadius = 0.05;
}  // namespace

RefinementHook::RefinementHook(IkProblem& problem, Refiner& refiner)
    : m_problem(problem)
    , m_refiner(refiner)
{
    reset(IkSettings{});
}

void RefinementHook::reset(const IkSettings& settings)
{
    m_settings = settings;
    const int n = m_problem.dimension();
    if (m_x.size() != n) {
        m_x.resize(n);
        m_start.resize(n);
        m_trapBest.resize(n);
        m_traps.resize(n, kTrapCapacity);
    }
    if (m_tried.size() != std::max(1, settings.pso.particles))
        m_tried.resize(std::max(1, settings.pso.particles));
    m_refinements = 0;
    m_solved = false;
    m_xFitness = 0.0;
    m_lastIteration = -1;
    m_restartsSeen = -1;
    m_trapCount = 0;
    m_trapNext = 0;
    m_trapBestFitness = std::numeric_limits<double>::infinity();
    m_proof = {};
    m_proofIteration = 0;
    m_deferred = nullptr;
    m_witness = nullptr;
}

void RefinementHook::setProof(const Reachability::Verdict& proof)
{
    m_proof = proof;
    m_deferred = nullptr;
}

void RefinementHook::deferProof(const Reachability& reach, Eigen::VectorXd& witness)
{
    m_deferred = &reach;
    m_witness = &witness;
}

double RefinementHook::targetCost(const Swarm& swarm)
{
    return m_problem.hasPull() ? m_problem.targetCostAt(swarm.bestPosition()) : swarm.bestFitness();
}

bool RefinementHook::bestEffortDone(const Swarm& swarm)
{
    // No pose can cost less than the proven bound: at it, the best effort is found.
    const double bound = m_proof.costBound * (1.0 + 1e-9);
    if (m_trapBestFitness <= bound || (!m_problem.hasPull() && swarm.bestFitness() <= bound))
        return true;
    const int patience = m_settings.pso.stallIterations > 0 ? m_settings.pso.stallIterations : 50;
    return swarm.iteration() - m_proofIteration >= patience;
}

bool RefinementHook::tryDeferredProof(const Swarm& swarm)
{
    const Reachability* reach = m_deferred;
    m_deferred = nullptr;
    const Reachability::Verdict v = reach->exact(m_problem, *m_witness);
    if (!v.proven)
        return false;
    m_proof = v;
    m_proofIteration = swarm.iteration();
    if (v.optimalPose) {  // the closest pose itself: the answer, and nothing can beat it
        const double f = m_problem.fitnessAt(*m_witness);
        if (f < m_trapBestFitness) {
            m_trapBestFitness = f;
            m_trapBest = *m_witness;
        }
        return true;
    }
    return false;
}
bool RefinementHook::closeEnough(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness)
{
    // Judged on the targets alone: a reference pull must not keep a nearly exact pose from refinement.
    const double threshold = m_problem.costAtRelativeError(m_settings.refineBelow);
    if (!m_problem.hasPull())
        return fitness <= threshold;
    return m_problem.targetCostAt(x) <= threshold;
}

bool RefinementHook::afterIteration(Swarm& swarm)
{
    if (m_proof.proven && bestEffortDone(swarm))
        return true;
    if (!m_settings.refine)
        return m_deferred && tryDeferredProof(swarm);
    if (swarm.restartsDone() != m_restartsSeen) {  // initialised or scattered anew
        m_restartsSeen = swarm.restartsDone();
        swarm.noteBestElsewhere(m_trapBestFitness);  // a new swarm gains only by beating the best trap
        if (refineFreshSwarm(swarm))
            return true;
        if (m_deferred && tryDeferredProof(swarm))
            return true;
        return m_proof.proven && bestEffortDone(swarm);
    }
    if (!swarm.bestImprovedLastStep())
        return false;
    if (m_lastIteration >= 0 && swarm.iteration() - m_lastIteration < m_settings.refineEvery)
        return false;
    if (!closeEnough(swarm.bestPosition(), swarm.bestFitness()) || nearTrap(swarm.bestPosition()))
        return false;
    return refineFrom(swarm, swarm.bestPosition());
}

bool RefinementHook::beforeGivingUp(Swarm& swarm)
{
    const bool refined = m_settings.refine && m_lastIteration != swarm.iteration() && !nearTrap(swarm.bestPosition()) &&
                         refineFrom(swarm, swarm.bestPosition());
    return refined || m_proof.proven;  // proven unreachable: no restart can find what does not exist
}

bool RefinementHook::refineFreshSwarm(Swarm& swarm)
{
    // Best particle first, then the next best apart from every trap, while each lands in a trap.
    const Eigen::MatrixXd& p = swarm.personalBests();
    const Eigen::VectorXd& f = swarm.personalBestFitness();
    m_tried.setZero();
    for (int attempt = 0; attempt < m_settings.refineStarts; ++attempt) {
        int pick = -1;
        for (int i = 0; i < f.size(); ++i)
            if (!m_tried[i] && (pick < 0 || f[i] < f[pick]))
                pick = i;
        // The best untried particle inside a known trap is skipped (and never tried again in this swarm).
        while (pick >= 0 && nearTrap(p.col(pick))) {
            m_tried[pick] = 1;
            pick = -1;
            for (int i = 0; i < f.size(); ++i)
                if (!m_tried[i] && (pick < 0 || f[i] < f[pick]))
                    pick = i;
        }
        if (pick < 0 || !closeEnough(p.col(pick), f[pick]))
            return false;  // nothing left, or the rest are farther still
        m_tried[pick] = 1;
        if (refineFrom(swarm, p.col(pick)))
            return true;
    }
    return false;
}

int RefinementHook::refineHere(const Eigen::Ref<const Eigen::VectorXd>& start, long long& spent)
{
    ++m_refinements;
    const long long before = m_problem.evaluationCount();
    const Refiner::Outcome o = m_refiner.refine(m_x, m_settings.refineMaxIterations);
    m_solved = m_problem.withinTolerance({o.residual, o.angleResidual});
    // With a reference pull the exact pose may score worse than the swarm's compromise; it is the answer all the
    // same (targets first).
    m_xFitness = m_problem.hasPull() ? m_problem.fitnessAt(m_x) : o.fitness;
    spent = m_problem.evaluationCount() - before;
    if (m_solved)
        return 0;
    if (o.atMinimum) {
        addTrap(start);
        addTrap(m_x);
    }
    if (m_xFitness < m_trapBestFitness) {
        m_trapBestFitness = m_xFitness;
        m_trapBest = m_x;
    }
    return o.atMinimum ? 1 : 2;
}

bool RefinementHook::refineFrom(Swarm& swarm, const Eigen::Ref<const Eigen::VectorXd>& start)
{
    m_lastIteration = swarm.iteration();
    m_x = start;
    long long spent = 0;
    const int outcome = refineHere(start, spent);
    if (outcome != 1) {  // the answer, or progress cut short by the iteration cap: the swarm's now
        swarm.offerBest(m_x, m_xFitness, spent);  // against the swarm's evaluation budget
        return m_solved;
    }
    swarm.addEvaluations(spent);
    swarm.noteBestElsewhere(m_trapBestFitness);
    return false;
}

bool RefinementHook::refineWarmStart(const Eigen::VectorXd& warm)
{
    const Eigen::VectorXd& lb = m_problem.lowerBounds();
    const Eigen::VectorXd& ub = m_problem.upperBounds();
    for (int d = 0; d < warm.size(); ++d)
        m_x[d] = m_problem.periodic(d) ? wrapInto(warm[d], lb[d], ub[d] - lb[d]) : std::clamp(warm[d], lb[d], ub[d]);
    m_start = m_x;  // m_x is refined in place
    long long spent = 0;
    return refineHere(m_start, spent) == 0;
}

bool RefinementHook::nearTrap(const Eigen::Ref<const Eigen::VectorXd>& x) const
{
    const Eigen::VectorXd& lb = m_problem.lowerBounds();
    const Eigen::VectorXd& ub = m_problem.upperBounds();
    for (int k = 0; k < m_trapCount; ++k) {
        bool near = true;
        for (int d = 0; d < x.size() && near; ++d) {
            const double range = ub[d] - lb[d];
            double gap = std::abs(x[d] - m_traps(d, k));
            if (m_problem.periodic(d))
                gap = std::min(gap, range - gap);
            near = gap <= kTrapRadius * range;
        }
        if (near)
            return true;
    }
    return false;
}

void RefinementHook::addTrap(const Eigen::Ref<const Eigen::VectorXd>& x)
{
    m_traps.col(m_trapNext) = x;
    m_trapNext = (m_trapNext + 1) % kTrapCapacity;
    m_trapCount = std::min(m_trapCount + 1, kTrapCapacity);
}

}  // namespace gs
