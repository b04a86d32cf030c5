#include "pso/swarm.h"

#include "base/units.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

namespace gs {

namespace {
double msSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Swarm::Swarm(Problem& problem, const PsoSettings& settings)
    : m_problem(problem)
    , m_settings(settings)
    , m_rng(settings.seed)
{
    m_error = formatErrors(settings.validate());
    m_dim = problem.dimension();
    m_n = std::max(1, settings.particles);
    m_lb = problem.lowerBounds();
    m_ub = problem.upperBounds();
    if (m_error.isEmpty() && (m_dim < 1 || m_lb.size() != m_dim || m_ub.size() != m_dim))
        m_error = QStringLiteral("problem has %1 dimensions but %2 lower and %3 upper bounds")
                      .arg(m_dim)
                      .arg(m_lb.size())
                      .arg(m_ub.size());
    for (int d = 0; m_error.isEmpty() && d < m_dim; ++d) {
        if (!std::isfinite(m_lb[d]) || !std::isfinite(m_ub[d]) || m_lb[d] > m_ub[d])
            m_error = QStringLiteral("bounds of dimension %1 are [%2, %3]: they must be finite with lower <= upper")
                          .arg(d)
                          .arg(m_lb[d])
                          .arg(m_ub[d]);
    }
    if (!m_error.isEmpty())
        return;
    m_range = m_ub - m_lb;
    m_vmax = settings.vmaxFraction * m_range;
    for (int d = 0; d < m_dim; ++d)
        m_periodic.push_back(problem.periodic(d) ? 1 : 0);
    m_x.resize(m_dim, m_n);
    m_v.resize(m_dim, m_n);
    m_pbest.resize(m_dim, m_n);
    m_fit.resize(m_n);
    m_pbestFit.resize(m_n);
    m_best.resize(m_dim);
    m_archive.resize(m_dim);
    m_nbest.assign(size_t(m_n), 0);
    m_scheduled = settings.maxIterations;
    m_swarmCap = settings.maxEvaluations;
    if (settings.localSearch > 0.0) {
        // The budget is the tighter of the two: the evaluation budget, and a swarm's worth an iteration.
        m_budget = (long long)m_n * ((long long)settings.maxIterations + 1);
        if (settings.maxEvaluations > 0)
            m_budget = std::min(m_budget, settings.maxEvaluations);
        m_swarmCap =
            std::max<long long>(m_n, m_budget - (long long)std::floor(settings.localSearch * double(m_budget)));
        m_scheduled = int(std::clamp<long long>(m_swarmCap / m_n - 1, 1, std::max(1, settings.maxIterations)));
        m_local = std::make_unique<LocalSearch>(problem);
        m_localX.resize(m_dim);
        m_order.resize(size_t(m_n));
    }

    // Neighbourhoods as a flat index list (CSR): particle i's neighbours are m_nbIndex[offset[i], offset[i+1]).
    m_nbOffset.push_back(0);
    for (int i = 0; i < m_n; ++i) {
        std::vector<int> nb;
        switch (settings.topology) {
        case Topology::Global: break;  // handled without a list
        case Topology::Ring: {
            const int k = std::min(settings.ringNeighbours, m_n / 2);
            for (int o = -k; o <= k; ++o)
                nb.push_back(((i + o) % m_n + m_n) % m_n);
            break;
        }
        case Topology::VonNeumann: {
            // Particles on a torus of rows x cols (cols = ceil(sqrt(n))); the last row may be short, so
            // each row and each column wraps at its own length.
            const int cols = int(std::ceil(std::sqrt(double(m_n))));
            const int rows = (m_n + cols - 1) / cols;
            const int r = i / cols, c = i % cols;
            const int rowLen = r == rows - 1 ? m_n - r * cols : cols;
            const int colLen = c < m_n - (rows - 1) * cols ? rows : rows - 1;
            nb = {i, ((r + colLen - 1) % colLen) * cols + c, ((r + 1) % colLen) * cols + c,
                  r * cols + (c + rowLen - 1) % rowLen, r * cols + (c + 1) % rowLen};
            break;
        }
        }
        std::sort(nb.begin(), nb.end());
        nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
        if (settings.excludeSelf && nb.size() > 1)
            nb.erase(std::find(nb.begin(), nb.end(), i));
        m_nbIndex.insert(m_nbIndex.end(), nb.begin(), nb.end());
        m_nbOffset.push_back(int(m_nbIndex.size()));
    }
}

std::vector<int> Swarm::neighbourhood(int i) const
{
    if (m_settings.topology == Topology::Global) {
        std::vector<int> all(static_cast<size_t>(m_n));
        std::iota(all.begin(), all.end(), 0);
        if (m_settings.excludeSelf && m_n > 1)
            all.erase(all.begin() + i);
        return all;
    }
    return std::vector<int>(m_nbIndex.begin() + m_nbOffset[size_t(i)], m_nbIndex.begin() + m_nbOffset[size_t(i) + 1]);
}

void Swarm::initialize(const Eigen::VectorXd* warmStart)
{
    m_rng.seed64(m_settings.seed);
    int warm = 0;
    if (warmStart && warmStart->size() == m_dim)
        warm = std::clamp(int(std::lround(m_settings.warmFraction * m_n)), 1, m_n);
    for (int i = 0; i < m_n; ++i) {
        for (int d = 0; d < m_dim; ++d) {
            double x;
            if (i == 0 && warm > 0)
                x = (*warmStart)[d];
            else if (i < warm)
                x = (*warmStart)[d] + (2.0 * uniform01() - 1.0) * m_settings.warmSpread * m_range[d];
            else
                x = m_lb[d] + uniform01() * m_range[d];
            m_x(d, i) = std::clamp(x, m_lb[d], m_ub[d]);
            m_v(d, i) = (2.0 * uniform01() - 1.0) * 0.5 * m_vmax[d];
        }
    }
    m_problem.evaluate(m_x, m_fit);
    m_evaluations = m_n;
    m_iteration = 0;
    m_pbest = m_x;
    m_pbestFit = m_fit;
    m_bestFit = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m_n; ++i)
        if (!(m_fit[i] >= m_bestFit)) {  // also takes the first particle when fitness is NaN
            m_bestFit = m_fit[i];
            m_bestIndex = i;
        }
    m_best = m_pbest.col(m_bestIndex);
    m_improved = true;
    m_stallRef = m_bestFit;
    m_lastGain = 0;
    m_restarts = 0;
    m_archiveFit = std::numeric_limits<double>::infinity();
    m_archive = m_best;
    updateBests();
}

void Swarm::restart()
{
    // The best so far goes to the archive; the new swarm searches without being pulled back to it.
    if (m_bestFit < m_archiveFit) {
        m_archiveFit = m_bestFit;
        m_archive = m_best;
    }
    for (int i = 0; i < m_n; ++i)
        for (int d = 0; d < m_dim; ++d) {
            m_x(d, i) = m_lb[d] + uniform01() * m_range[d];
            m_v(d, i) = (2.0 * uniform01() - 1.0) * 0.5 * m_vmax[d];
        }
    m_problem.evaluate(m_x, m_fit);
    m_evaluations += m_n;
    m_pbest = m_x;
    m_pbestFit = m_fit;
    m_pbestFit.minCoeff(&m_bestIndex);
    m_bestFit = m_pbestFit[m_bestIndex];
    m_best = m_pbest.col(m_bestIndex);
    m_improved = true;
    m_stallRef = m_bestFit;
    m_lastGain = m_iteration;
    ++m_restarts;
    updateBests();
}

void Swarm::recallArchive()
{
    if (m_archiveFit < m_bestFit) {
        m_bestFit = m_archiveFit;
        m_best = m_archive;
        m_pbest.col(m_bestIndex) = m_archive;
        m_pbestFit[m_bestIndex] = m_archiveFit;
        updateBests();
    }
}

void Swarm::updateBests()
{
    if (m_settings.topology == Topology::Global) {
        std::fill(m_nbest.begin(), m_nbest.end(), m_bestIndex);
        if (m_settings.excludeSelf && m_n > 1) {  // the leader follows the runner-up
            int second = m_bestIndex == 0 ? 1 : 0;
            for (int j = second + 1; j < m_n; ++j)
                if (j != m_bestIndex && m_pbestFit[j] < m_pbestFit[second])
                    second = j;
            m_nbest[size_t(m_bestIndex)] = second;
        }
        return;
    }
    for (int i = 0; i < m_n; ++i) {
        int best = m_nbIndex[size_t(m_nbOffset[size_t(i)])];
        for (int k = m_nbOffset[size_t(i)] + 1; k < m_nbOffset[size_t(i) + 1]; ++k) {
            const int j = m_nbIndex[size_t(k)];
            if (m_pbestFit[j] < m_pbestFit[best])
                best = j;
        }
        m_nbest[size_t(i)] = best;
    }
}

void Swarm::step()
{
    const PsoSettings& s = m_settings;
    double w = s.w, scale = 1.0;
    if (s.inertia == InertiaMode::Linear) {
        const double t = m_scheduled > 0 ? std::min(1.0, double(m_iteration) / m_scheduled) : 1.0;
        w = s.wStart - (s.wStart - s.wEnd) * t;
    } else if (s.inertia == InertiaMode::Constriction) {
        w = 1.0;
        scale = s.chi;
    }
    const double c1 = s.c1, c2 = s.c2;
    // Plain pointers and a local copy of the generator: with members behind `this`, the compiler reloaded every
    // pointer and stored the generator's state to memory at each coordinate. Same draws in the same order.
    SwarmRng rng = m_rng;
    const double *lb = m_lb.data(), *ub = m_ub.data(), *range = m_range.data(), *vmax = m_vmax.data();
    const char* periodic = m_periodic.data();
    const BoundHandling bounds = s.bounds;
    for (int i = 0; i < m_n; ++i) {
        double* xi = m_x.col(i).data();
        double* vi = m_v.col(i).data();
        const double* pi = m_pbest.col(i).data();
        const double* gi = m_pbest.col(m_nbest[size_t(i)]).data();
        for (int d = 0; d < m_dim; ++d) {
            const double x = xi[d];
            const double r1 = rng.uniform01();
            const double r2 = rng.uniform01();
            double v = scale * (w * vi[d] + c1 * r1 * (pi[d] - x) + c2 * r2 * (gi[d] - x));
            v = std::clamp(v, -vmax[d], vmax[d]);
            double moved = x + v;
            if (!(moved >= lb[d] && moved <= ub[d])) {
                if (periodic[d]) {  // a full-circle joint: the same angle, one turn over
                    moved = wrapInto(moved, lb[d], range[d]);
                } else {
                    switch (bounds) {
                    case BoundHandling::Clamp:
                        moved = std::clamp(moved, lb[d], ub[d]);
                        v = 0.0;
                        break;
                    case BoundHandling::Reflect:
                        moved = moved < lb[d] ? 2.0 * lb[d] - moved : 2.0 * ub[d] - moved;
                        moved = std::clamp(moved, lb[d], ub[d]);  // a step longer than the range
                        v = -v;
                        break;
                    case BoundHandling::Reseed:
                        moved = lb[d] + rng.uniform01() * range[d];
                        v = 0.0;
                        break;
                    }
                }
            }
            vi[d] = v;
            xi[d] = moved;
        }
    }
    m_rng = rng;
    m_problem.evaluate(m_x, m_fit);
    m_evaluations += m_n;
    ++m_iteration;
    m_improved = false;
    for (int i = 0; i < m_n; ++i) {
        if (m_fit[i] < m_pbestFit[i]) {
            m_pbestFit[i] = m_fit[i];
            m_pbest.col(i) = m_x.col(i);
            if (m_fit[i] < m_bestFit) {
                m_bestFit = m_fit[i];
                m_bestIndex = i;
                m_improved = true;
            }
        }
    }
    if (m_improved)
        m_best = m_pbest.col(m_bestIndex);
    if (m_bestFit < m_stallRef * (1.0 - s.stallTolerance)) {
        m_stallRef = m_bestFit;
        m_lastGain = m_iteration;
    }
    updateBests();
}

void Swarm::offerBest(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness, long long evaluationsSpent)
{
    m_evaluations += evaluationsSpent;
    if (fitness < m_bestFit)
        adoptBest(x, fitness);
}

void Swarm::adoptBest(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness)
{
    m_bestFit = fitness;
    m_pbestFit[m_bestIndex] = fitness;
    m_pbest.col(m_bestIndex) = x;
    m_best = x;
    m_improved = true;
    if (m_bestFit < m_stallRef * (1.0 - m_settings.stallTolerance)) {
        m_stallRef = m_bestFit;
        m_lastGain = m_iteration;
    }
    updateBests();
}

bool Swarm::meetsGoal(const Eigen::Ref<const Eigen::VectorXd>& x, double fitness)
{
    return fitness <= m_settings.targetFitness || m_problem.satisfied(x, fitness);
}

bool Swarm::outOfTime(std::chrono::steady_clock::time_point started) const
{
    return m_settings.timeBudgetMs > 0.0 && msSince(started) >= m_settings.timeBudgetMs;
}

Swarm::LocalEnd Swarm::localSearch(const PsoControl& control, std::chrono::steady_clock::time_point started)
{
    struct Monitor final : LocalSearch::Monitor {
        Swarm& swarm;
        const PsoControl& control;
        std::chrono::steady_clock::time_point started;
        bool cancelled = false, timedOut = false;
        Monitor(Swarm& s, const PsoControl& c, std::chrono::steady_clock::time_point t0)
            : swarm(s)
            , control(c)
            , started(t0)
        {
        }
        bool improved(const Eigen::VectorXd& x, double f) override { return swarm.meetsGoal(x, f); }
        bool interrupted() override
        {
            cancelled = control.stop.stop_requested();
            timedOut = !cancelled && swarm.outOfTime(started);
            return cancelled || timedOut;
        }
    } monitor(*this, control, started);
    // From the best first. When that ends in a local minimum with budget left, from the other particles' bests,
    // best first: a ring's particles remember other basins than the leader's (on Griewank, one without the
    // leader's coordinate one basin off). A start is skipped when its particle's best is the swarm's best.
    for (int i = 0; i < m_n; ++i)
        m_order[size_t(i)] = i;
    std::sort(m_order.begin(), m_order.end(), [this](int a, int b) { return m_pbestFit[a] < m_pbestFit[b]; });
    m_localX = m_best;
    double f = m_bestFit;
    for (size_t k = 0;;) {
        const LocalSearch::Outcome out = m_local->run(m_localX, f, m_budget - m_evaluations, monitor);
        offerBest(m_localX, f, out.evaluations);
        if (out.end == LocalSearch::End::GoalMet) {
            if (m_bestFit < f)  // a goal need not be the fitness's minimum: the point that meets it is the answer
                adoptBest(m_localX, f);
            return LocalEnd::GoalMet;
        }
        if (out.end == LocalSearch::End::Interrupted)
            return monitor.cancelled ? LocalEnd::Cancelled : LocalEnd::TimedOut;
        if (out.end == LocalSearch::End::Budget)
            return LocalEnd::Ended;
        while (k < m_order.size() && (!std::isfinite(m_pbestFit[m_order[k]]) || m_pbest.col(m_order[k]) == m_best))
            ++k;
        if (k == m_order.size())
            return LocalEnd::Ended;
        m_localX = m_pbest.col(m_order[k]);  // the next start
        f = m_pbestFit[m_order[k]];
        ++k;
    }
}

SwarmSnapshot Swarm::snapshot() const
{
    SwarmSnapshot s;
    s.iteration = m_iteration;
    s.restarts = m_restarts;
    s.evaluations = m_evaluations;
    s.bestFitness = m_bestFit;
    s.positions = m_x;
    s.fitness = m_fit;
    s.best = m_best;
    return s;
}

PsoResult Swarm::run(const PsoControl& control, SwarmHook* hook, const Eigen::VectorXd* warmStart)
{
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsedMs = [t0] { return msSince(t0); };
    PsoResult r;
    if (!m_error.isEmpty()) {
        r.reason = StopReason::InvalidInput;
        r.message = m_error;
        return r;
    }
    if (control.recordHistory)
        r.history.reserve(size_t(m_settings.maxIterations) + 2);
    initialize(warmStart);

    double lastSnapshotMs = -1e300;
    auto observe = [&](bool force) {
        if (control.recordHistory)
            r.history.push_back(m_bestFit);
        if (control.onIteration)
            control.onIteration(m_iteration, m_bestFit);
        if (control.onSnapshot) {
            const double now = elapsedMs();
            if (force || now - lastSnapshotMs >= control.snapshotIntervalMs) {
                lastSnapshotMs = now;
                control.onSnapshot(snapshot());
            }
        }
    };
    auto satisfied = [&] {
        bool ok = m_bestFit <= m_settings.targetFitness || (m_improved && m_problem.satisfied(m_best, m_bestFit));
        if (hook && hook->afterIteration(*this))
            ok = true;
        return ok;
    };

    bool done = satisfied();
    observe(true);
    StopReason reason = StopReason::Converged;
    while (!done) {
        if (control.stop.stop_requested()) {
            reason = StopReason::Cancelled;
            break;
        }
        StopReason giveUp = StopReason::Converged;
        if (m_iteration >= m_settings.maxIterations || (m_swarmCap > 0 && m_evaluations + m_n > m_swarmCap))
            giveUp = StopReason::MaxIterations;
        else if (m_settings.stallIterations > 0 && m_iteration - m_lastGain >= m_settings.stallIterations) {
            if (m_restarts < m_settings.restarts) {
                if (hook && hook->beforeGivingUp(*this)) {  // a last try in this basin first
                    reason = StopReason::Converged;
                    break;
                }
                restart();
                done = satisfied();
                continue;
            }
            giveUp = StopReason::Stalled;
        }
        if (giveUp != StopReason::Converged)
            recallArchive();
        else if (outOfTime(t0))
            giveUp = StopReason::TimeBudget;
        if (m_local && (giveUp == StopReason::MaxIterations || giveUp == StopReason::Stalled)) {
            const LocalEnd end = localSearch(control, t0);
            observe(true);  // the history's last entry, and the last snapshot, show what the local search found
            if (end == LocalEnd::GoalMet) {
                done = true;
                break;
            }
            if (end == LocalEnd::Cancelled) {
                reason = StopReason::Cancelled;
                break;
            }
            if (end == LocalEnd::TimedOut)
                giveUp = StopReason::TimeBudget;
        }
        if (giveUp != StopReason::Converged) {
            reason = (hook && hook->beforeGivingUp(*this)) ? StopReason::Converged : giveUp;
            break;
        }
        step();
        done = satisfied();
        observe(done);
    }
    if (!done)  // a satisfied best stays: an archived one may score lower yet miss the goal
        recallArchive();
    if (control.onSnapshot && !done)
        control.onSnapshot(snapshot());
    r.reason = reason;
    r.best = m_best;
    r.bestFitness = m_bestFit;
    r.iterations = m_iteration;
    r.restarts = m_restarts;
    r.evaluations = m_evaluations;
    r.timeMs = elapsedMs();
    return r;
}

}  // namespace gs
