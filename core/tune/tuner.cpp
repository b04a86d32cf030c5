#include "tune/tuner.h"

#include "pso/psopresets.h"
#include "pso/swarm.h"

#include <QElapsedTimer>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <numeric>

namespace gs {

namespace {

/// The tuning problem as the swarm sees it: each coordinate in [0, 1] over its parameter's bounds, so every field
/// moves on the same scale whatever its unit. evaluate() runs the batch on the tuner's pool (it allocates: a walk
/// and its simulations are generated per candidate; this problem is not on a solver's hot loop).
class TuningProblem final : public Problem {
public:
    TuningProblem(const RobotDescription& robot, const GaitParameters& base, const TuneSettings& settings,
                  const std::vector<TuneParameter>& parameters, QThreadPool& pool, std::stop_token stop,
                  const TuneControl& control, const CandidateEvaluator& evaluator, TuneResult& result,
                  QElapsedTimer& clock)
        : m_robot(robot)
        , m_base(base)
        , m_settings(settings)
        , m_params(parameters)
        , m_pool(pool)
        , m_stop(stop)
        , m_control(control)
        , m_evaluator(evaluator)
        , m_result(result)
        , m_clock(clock)
        , m_lb(Eigen::VectorXd::Zero(dimension()))
        , m_ub(Eigen::VectorXd::Ones(dimension()))
    {
    }

    int dimension() const override { return int(m_params.size()); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lb; }
    const Eigen::VectorXd& upperBounds() const override { return m_ub; }

    GaitParameters gaitAt(const Eigen::Ref<const Eigen::VectorXd>& x) const { return tuneGaitAt(m_base, m_params, x); }

    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::VectorXd> fitness) override
    {
        const int n = int(positions.cols());
        std::vector<GaitParameters> gaits;
        for (int i = 0; i < n; ++i)
            gaits.push_back(gaitAt(positions.col(i)));
        std::vector<CandidateEvaluation> evals(static_cast<size_t>(n));
        std::vector<int> index(static_cast<size_t>(n));
        std::iota(index.begin(), index.end(), 0);
        const double deadline = m_settings.timeBudget > 0.0 ? m_settings.timeBudget * 1000.0 : -1.0;
        QtConcurrent::blockingMap(&m_pool, index, [&](int i) {
            if (m_stop.stop_requested() || (deadline >= 0.0 && double(m_clock.elapsed()) >= deadline)) {
                evals[size_t(i)].cancelled = true;  // fitness infinity: never the best
                return;
            }
            evals[size_t(i)] = m_evaluator(m_robot, gaits[size_t(i)], m_settings, m_stop);
        });
        for (int i = 0; i < n; ++i) {
            fitness[i] = evals[size_t(i)].fitness;
            if (!evals[size_t(i)].cancelled)
                ++m_result.evaluations;
            if (evals[size_t(i)].fitness < m_result.best.fitness) {
                m_result.best = std::move(evals[size_t(i)]);
                m_result.tunedGait = gaits[size_t(i)];
            }
        }
        record();
    }

    /// The best so far into the history and the progress callback.
    void record()
    {
        const CandidateEvaluation& b = m_result.best;
        m_result.history.push_back({m_result.evaluations, b.fitness, b.score, b.feasible});
        if (!m_control.progress)
            return;
        TuneProgress p;
        p.evaluations = m_result.evaluations;
        p.budget = m_settings.evaluations;
        p.bestScore = b.score;
        p.bestFeasible = b.feasible;
        p.bestFitness = b.fitness;
        for (const TuneParameter& param : m_params)
            p.bestValues.push_back(tuneFieldValue(m_result.tunedGait, param.path));
        p.bestGait = m_result.tunedGait;
        p.elapsed = double(m_clock.elapsed()) / 1000.0;
        p.rate = p.elapsed > 0.0 ? double(p.evaluations) / p.elapsed : 0.0;
        p.timeLeft = p.rate > 0.0 ? double(std::max(0LL, p.budget - p.evaluations)) / p.rate : 0.0;
        if (m_settings.timeBudget > 0.0)
            p.timeLeft = std::min(p.timeLeft, std::max(0.0, m_settings.timeBudget - p.elapsed));
        m_control.progress(p);
    }

private:
    const RobotDescription& m_robot;
    const GaitParameters& m_base;
    const TuneSettings& m_settings;
    const std::vector<TuneParameter>& m_params;
    QThreadPool& m_pool;
    std::stop_token m_stop;
    const TuneControl& m_control;
    const CandidateEvaluator& m_evaluator;
    TuneResult& m_result;
    QElapsedTimer& m_clock;
    Eigen::VectorXd m_lb, m_ub;
};

/// `used`: the evaluations spent before the swarm (the baseline, and the walk it starts from when the project's own
/// is outside the bounds); the swarm's first iteration evaluates every particle.
PsoSettings swarmSettings(const TuneSettings& s, long long used)
{
    PsoSettings pso = *psoPreset(s.preset);
    const long long budget = s.evaluations - used;
    pso.particles = int(std::min<long long>(s.particles, budget));
    pso.maxEvaluations = budget;
    pso.maxIterations = int(std::min<long long>(budget / pso.particles + 1, 100000));  // the field's most
    pso.seed = s.seed;
    pso.timeBudgetMs = s.timeBudget * 1000.0;
    pso.targetFitness = -std::numeric_limits<double>::infinity();  // never "satisfied": use the whole budget
    pso.warmFraction = 0.1;  // the project's own walk and a few around it; the rest explores
    return pso;
}

}  // namespace

GaitParameters tuneGaitAt(const GaitParameters& base, const std::vector<TuneParameter>& parameters,
                          const Eigen::Ref<const Eigen::VectorXd>& x)
{
    GaitParameters g = base;
    for (size_t d = 0; d < parameters.size(); ++d) {
        const TuneParameter& p = parameters[d];
        setTuneFieldValue(g, p.path, p.lo + std::clamp(x[Eigen::Index(d)], 0.0, 1.0) * (p.hi - p.lo));
    }
    return g;
}

TuneOutcome tuneWalk(const RobotDescription& robot, const GaitParameters& gait, const TuneSettings& settings,
                     const TuneControl& control, const CandidateEvaluator& evaluator)
{
    TuneOutcome out;
    TuneSettings s = settings;
    if (s.parameters.empty())
        s.parameters = defaultTuneParameters(s.objective, robot, gait);
    for (TuneParameter& p : s.parameters)
        p.path = canonicalTunePath(p.path).value_or(p.path);
    out.errors = validate(s);
    const GaitParameters start = tuneBaseGait(gait, s);
    if (out.errors.empty())
        out.errors = start.validateFor(robot);
    if (!out.errors.empty()) {
        out.error = formatErrors(out.errors);
        return out;
    }
    QElapsedTimer clock;
    clock.start();
    TuneResult r;
    r.settings = s;
    r.parameters = s.parameters;
    r.startGait = start;
    for (const TuneParameter& p : s.parameters)
        r.before.push_back(tuneFieldValue(start, p.path));
    QThreadPool pool;
    r.threads = s.threads > 0 ? s.threads : std::max(1, QThread::idealThreadCount());
    pool.setMaxThreadCount(r.threads);
    pool.setThreadPriority(control.threadPriority);

    // The walk it starts from, judged the same way (the report shows both side by side).
    r.baseline = evaluator(robot, start, s, control.stop);
    r.evaluations = r.baseline.cancelled ? 0 : 1;
    r.best = r.baseline;
    r.tunedGait = start;
    // The swarm starts from the project's walk, moved into the bounds where a --vary range leaves it out: the tuned
    // walk is always one inside the bounds asked for, the project's own walk only when it is inside them.
    Eigen::VectorXd warm(Eigen::Index(s.parameters.size()));
    bool startInside = true;
    for (size_t d = 0; d < s.parameters.size(); ++d) {
        const TuneParameter& p = s.parameters[d];
        startInside = startInside && r.before[d] >= p.lo && r.before[d] <= p.hi;
        warm[Eigen::Index(d)] = std::clamp((r.before[d] - p.lo) / (p.hi - p.lo), 0.0, 1.0);
    }
    TuningProblem problem(robot, start, s, s.parameters, pool, control.stop, control, evaluator, r, clock);
    if (!startInside && !control.stop.stop_requested()) {
        r.tunedGait = problem.gaitAt(warm);
        r.best = evaluator(robot, r.tunedGait, s, control.stop);
        r.evaluations += r.best.cancelled ? 0 : 1;
    }
    problem.record();
    const long long used = startInside ? 1 : 2;
    if (s.evaluations >= used + 2 && !control.stop.stop_requested()) {  // a swarm needs two particles
        Swarm swarm(problem, swarmSettings(s, used));
        if (!swarm.error().isEmpty()) {
            out.error = swarm.error();
            return out;
        }
        PsoControl pc;
        pc.stop = control.stop;
        r.reason = swarm.run(pc, nullptr, &warm).reason;
    }
    r.cancelled = control.stop.stop_requested();
    for (const TuneParameter& p : s.parameters)
        r.after.push_back(tuneFieldValue(r.tunedGait, p.path));
    r.timeS = double(clock.nsecsElapsed()) * 1e-9;
    out.result = std::move(r);
    return out;
}

}  // namespace gs
