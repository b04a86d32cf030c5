// The local search (core/pso/localsearch.h) against known minima: Rosenbrock's valley (minimum at all ones), a box
// whose quadratic's minimum lies outside it (the answer is the clamped minimum, coordinate by coordinate), a
// periodic coordinate whose minimum lies across the wrap; its budget, its ends; and the swarm's use of it.

#include "pso/localsearch.h"
#include "pso/psopresets.h"
#include "pso/swarm.h"

#include <QTest>
#include <QThread>

#include <cmath>
#include <functional>
#include <limits>
#include <stop_token>

using namespace gs;

namespace {

/// f(x) in a box, every evaluated point checked against the box and counted.
class Function final : public Problem {
public:
    Function(int dim, double lo, double hi, std::function<double(const Eigen::VectorXd&)> f)
        : m_lb(Eigen::VectorXd::Constant(dim, lo))
        , m_ub(Eigen::VectorXd::Constant(dim, hi))
        , m_f(std::move(f))
    {
    }
    int dimension() const override { return int(m_lb.size()); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lb; }
    const Eigen::VectorXd& upperBounds() const override { return m_ub; }
    bool periodic(int) const override { return isPeriodic; }
    bool satisfied(const Eigen::Ref<const Eigen::VectorXd>& x, double) override { return goal && goal(x); }
    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) override
    {
        for (Eigen::Index i = 0; i < x.cols(); ++i) {
            const Eigen::VectorXd c = x.col(i);
            if ((c.array() < m_lb.array()).any() || (c.array() > m_ub.array()).any())
                ++violations;
            f[i] = m_f(c);
        }
        evaluations += x.cols();
        ++batches;
        if (onBatch)
            onBatch(int(x.cols()));
    }
    bool isPeriodic = false;
    long long violations = 0, evaluations = 0, batches = 0;
    std::function<void(int columns)> onBatch;
    std::function<bool(const Eigen::VectorXd&)> goal;  ///< Problem::satisfied (none: never)

private:
    Eigen::VectorXd m_lb, m_ub;
    std::function<double(const Eigen::VectorXd&)> m_f;
};

double rosenbrock(const Eigen::VectorXd& c)
{
    double s = 0;
    for (Eigen::Index d = 0; d + 1 < c.size(); ++d)
        s += 100.0 * std::pow(c[d + 1] - c[d] * c[d], 2) + std::pow(1.0 - c[d], 2);
    return s;
}

/// Goes on until told; counts what it was told.
struct Monitor final : LocalSearch::Monitor {
    double goal = -std::numeric_limits<double>::infinity();
    int interruptAfter = -1;  ///< batches before interrupting (-1: never)
    int asked = 0, improvements = 0;
    double last = std::numeric_limits<double>::infinity();
    bool monotone = true;
    bool improved(const Eigen::VectorXd&, double f) override
    {
        ++improvements;
        monotone = monotone && f < last;
        last = f;
        return f <= goal;
    }
    bool interrupted() override { return interruptAfter >= 0 && asked++ >= interruptAfter; }
};

}  // namespace

class TestLocalSearch : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void findsRosenbrocksMinimum_data()
    {
        QTest::addColumn<int>("dim");
        QTest::addColumn<int>("budget");
        QTest::addRow("2-D") << 2 << 5000;
        QTest::addRow("10-D") << 10 << 20000;
        QTest::addRow("30-D") << 30 << 40000;
    }
    void findsRosenbrocksMinimum()
    {
        QFETCH(int, dim);
        QFETCH(int, budget);
        Function p(dim, -5, 10, rosenbrock);
        LocalSearch ls(p);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(dim);  // the far end of the curved valley from (1, ..., 1)
        double f = rosenbrock(x);
        Monitor m;
        const LocalSearch::Outcome out = ls.run(x, f, budget, m);
        QVERIFY2((x.array() - 1.0).abs().maxCoeff() < 1e-5, qPrintable(QString::number(f)));
        QCOMPARE(f, rosenbrock(x));  // the fitness handed back is the point's
        QVERIFY(f < 1e-10);
        QCOMPARE(out.evaluations, p.evaluations);
        QVERIFY(out.evaluations <= budget);
        QCOMPARE(p.violations, 0LL);
        QVERIFY(m.monotone);
    }

    void boundsHoldTheClampedMinimum()
    {
        // sum a_d (x_d - c_d)^2 with curvatures over four decades; c_0 and c_3 lie outside [-1, 1].
        const Eigen::Vector4d a(1.0, 10.0, 100.0, 1e4), c(3.0, 0.25, -0.5, -2.0);
        Function p(4, -1, 1, [&](const Eigen::VectorXd& x) { return (a.array() * (x - c).array().square()).sum(); });
        LocalSearch ls(p);
        Eigen::VectorXd x = Eigen::Vector4d(-0.9, 0.9, 0.9, 0.9);
        double f = 0;
        Eigen::VectorXd fx(1);
        p.evaluate(x, fx);
        f = fx[0];
        Monitor m;
        ls.run(x, f, 5000, m);
        const Eigen::Vector4d expected(1.0, 0.25, -0.5, -1.0);  // c clamped into the box
        QVERIFY2((x - expected).cwiseAbs().maxCoeff() < 1e-6, qPrintable(QString::number(f)));
        QCOMPARE(p.violations, 0LL);
    }

    void aPeriodicCoordinateGoesRound()
    {
        // 1 - cos(x - 3.1) on one turn [-pi, pi): from -3.1 the way down crosses the wrap to 3.1.
        Function p(1, -M_PI, M_PI, [](const Eigen::VectorXd& x) { return 1.0 - std::cos(x[0] - 3.1); });
        p.isPeriodic = true;
        LocalSearch ls(p);
        Eigen::VectorXd x = Eigen::VectorXd::Constant(1, -3.1);
        double f = 1.0 - std::cos(-6.2);
        Monitor m;
        ls.run(x, f, 2000, m);
        QVERIFY2(std::abs(x[0] - 3.1) < 1e-6, qPrintable(QString::number(x[0])));
        QCOMPARE(p.violations, 0LL);
    }

    void endsAndBudget()
    {
        Function p(10, -5, 10, rosenbrock);
        LocalSearch ls(p);
        const Eigen::VectorXd start = Eigen::VectorXd::Zero(10);
        {  // the budget: never passed, and the point only ever improves
            Eigen::VectorXd x = start;
            double f = rosenbrock(x);
            Monitor m;
            const auto out = ls.run(x, f, 100, m);
            QCOMPARE(out.end, LocalSearch::End::Budget);
            QVERIFY(out.evaluations <= 100);
            QVERIFY(f < rosenbrock(start));
            QCOMPARE(f, rosenbrock(x));
        }
        {  // a budget below one gradient spends nothing
            Eigen::VectorXd x = start;
            double f = rosenbrock(x);
            Monitor m;
            const auto out = ls.run(x, f, ls.gradientCost() - 1, m);
            QCOMPARE(out.end, LocalSearch::End::Budget);
            QCOMPARE(out.evaluations, 0LL);
            QCOMPARE(x, start);
        }
        {  // the goal: the monitor's word ends it at once
            Eigen::VectorXd x = start;
            double f = rosenbrock(x);
            Monitor m;
            m.goal = 1.0;
            const auto out = ls.run(x, f, 100000, m);
            QCOMPARE(out.end, LocalSearch::End::GoalMet);
            QVERIFY(f <= 1.0);
            QVERIFY(f > 1e-6);  // it stopped there, not at the minimum
        }
        {  // interrupted before its third batch
            Eigen::VectorXd x = start;
            double f = rosenbrock(x);
            Monitor m;
            m.interruptAfter = 2;
            const long long before = p.batches;
            const auto out = ls.run(x, f, 100000, m);
            QCOMPARE(out.end, LocalSearch::End::Interrupted);
            QCOMPARE(p.batches - before, 2LL);
        }
        {  // flat: one gradient and one line search find nothing, and it says so
            Function flat(3, -1, 1, [](const Eigen::VectorXd&) { return 2.0; });
            LocalSearch lf(flat);
            Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
            double f = 2.0;
            Monitor m;
            const auto out = lf.run(x, f, 100000, m);
            QCOMPARE(out.end, LocalSearch::End::Stationary);
            QCOMPARE(out.evaluations, (long long)lf.gradientCost());  // a zero gradient: no step to try
            QCOMPARE(m.improvements, 0);
        }
    }

    void theSwarmPolishesItsBest()
    {
        // 10-D Rosenbrock: 'general' alone ends in the valley; with 10% of the same budget kept for the local
        // search it ends at the minimum, within the budget, and its inertia schedule ends 10% earlier.
        Function p(10, -5, 10, rosenbrock);
        PsoSettings s = *psoPreset(QStringLiteral("general"));
        s.particles = 20;
        s.maxIterations = 1000;
        s.targetFitness = -std::numeric_limits<double>::infinity();
        s.localSearch = 0.0;
        const PsoResult plain = Swarm(p, s).run();
        s.localSearch = 0.1;
        Swarm polished(p, s);
        QCOMPARE(polished.scheduledIterations(), (20 * 1001 - 2002) / 20 - 1);
        const long long before = p.evaluations;
        const PsoResult r = polished.run();
        QCOMPARE(r.reason, StopReason::MaxIterations);
        QVERIFY(r.evaluations <= 20 * 1001);
        QCOMPARE(r.evaluations, p.evaluations - before);
        QVERIFY(r.iterations <= polished.scheduledIterations());
        QVERIFY2(r.bestFitness < 1e-8, qPrintable(QString::number(r.bestFitness)));
        QVERIFY2(plain.bestFitness > 1e-3, qPrintable(QString::number(plain.bestFitness)));
        QCOMPARE(r.bestFitness, rosenbrock(r.best));
        QCOMPARE(p.violations, 0LL);

        // A goal met inside the local search (after the swarm's last iteration): converged, and the history's
        // last entry and the last snapshot show it.
        s.targetFitness = 1e-6;
        PsoControl watch;
        watch.recordHistory = true;
        double lastSnapshot = 0.0;
        watch.onSnapshot = [&](const SwarmSnapshot& snap) { lastSnapshot = snap.bestFitness; };
        Swarm goalSwarm(p, s);
        const PsoResult goal = goalSwarm.run(watch);
        QCOMPARE(goal.reason, StopReason::Converged);
        QCOMPARE(goal.iterations, goalSwarm.scheduledIterations());
        QVERIFY(goal.bestFitness <= 1e-6);
        QVERIFY(goal.evaluations < r.evaluations);
        QCOMPARE(goal.history.size(), size_t(goal.iterations) + 2);  // the initial swarm, each iteration, the search
        QCOMPARE(goal.history.back(), goal.bestFitness);
        QVERIFY(goal.history[goal.history.size() - 2] > 1e-6);  // the swarm alone had not met it
        QCOMPARE(lastSnapshot, goal.bestFitness);

        // Cancelled inside the local search (the first gradient's batch has 2 x 10 columns): cancelled, with the best.
        std::stop_source stop;
        s.targetFitness = -std::numeric_limits<double>::infinity();
        s.particles = 24;  // so that only the local search's gradient has 20 columns
        p.onBatch = [&](int columns) {
            if (columns == 20)
                stop.request_stop();
        };
        PsoControl control;
        control.stop = stop.get_token();
        control.recordHistory = true;
        const PsoResult cancelled = Swarm(p, s).run(control);
        p.onBatch = nullptr;
        QCOMPARE(cancelled.reason, StopReason::Cancelled);
        QVERIFY(stop.stop_requested());
        QCOMPARE(cancelled.bestFitness, rosenbrock(cancelled.best));  // the best, and what it scores
        QVERIFY(cancelled.bestFitness <= cancelled.history[cancelled.history.size() - 2]);

        // Both budgets set: the tighter one holds, the local search's share included.
        PsoSettings both = s;
        both.particles = 10;
        both.maxIterations = 50;
        both.maxEvaluations = 100000;
        Swarm bothSwarm(p, both);
        QCOMPARE(bothSwarm.scheduledIterations(), (510 - 51) / 10 - 1);
        QVERIFY(bothSwarm.run().evaluations <= 510);
        both.maxEvaluations = 300;
        QVERIFY(Swarm(p, both).run().evaluations <= 300);

        // Out of time inside the local search: the time budget is the reason, as for the swarm.
        PsoSettings slow = s;
        slow.maxIterations = 20;
        slow.localSearch = 0.9;  // about 450 evaluations: 14 batches or more, 70 ms or more
        slow.timeBudgetMs = 60;
        p.onBatch = [&](int columns) {
            if (columns != slow.particles)  // the local search's batches
                QThread::msleep(5);
        };
        const PsoResult timed = Swarm(p, slow).run();
        p.onBatch = nullptr;
        QCOMPARE(timed.reason, StopReason::TimeBudget);
        QVERIFY(timed.iterations < 20);
        QVERIFY(timed.evaluations < 24LL * 21);

        PsoSettings bad = s;  // a share of 0.95 would leave the swarm nothing
        bad.localSearch = 0.95;
        QVERIFY(formatErrors(bad.validate()).contains(QLatin1String("pso.local_search")));
    }

    void otherParticlesBestsWhenTheFirstEndsInALocalMinimum()
    {
        // A tilted double well, (x^2 - 1)^2 + 0.3 x on [-2, 2]: the global minimum at -1.035579 (-0.3054), a
        // local one at 0.960150 (0.2941). A swarm that never moves (w = c1 = c2 = 0) keeps its initial points;
        // with a seed whose best initial point lies in the right-hand (local) well and another in the left-hand
        // one, the search from the best ends in the local minimum, and the next start finds the global one.
        const auto well = [](const Eigen::VectorXd& x) { return std::pow(x[0] * x[0] - 1.0, 2) + 0.3 * x[0]; };
        Function p(1, -2, 2, well);
        PsoSettings s;
        s.particles = 4;
        s.maxIterations = 400;
        s.inertia = InertiaMode::Constant;
        s.w = s.c1 = s.c2 = 0.0;
        s.targetFitness = -std::numeric_limits<double>::infinity();
        s.localSearch = 0.8;  // room for a search from each of the four
        // The first seed whose initial swarm has its best in one well (bestInRight) and a particle in the other.
        const auto seedWith = [&](bool bestInRight) {
            for (int seed = 1; seed <= 200; ++seed) {
                s.seed = std::uint64_t(seed);
                Swarm probe(p, s);
                probe.initialize();
                int best = 0;
                probe.personalBestFitness().minCoeff(&best);
                const Eigen::RowVectorXd x = probe.positions().row(0);
                if (bestInRight ? x[best] > 0.2 && (x.array() < -0.2).any() : x[best] < -0.2 && (x.array() > 0.2).any())
                    return seed;
            }
            return 0;
        };
        const int chosen = seedWith(true);
        QVERIFY(chosen > 0);
        s.seed = std::uint64_t(chosen);
        PsoControl control;
        control.recordHistory = true;
        const PsoResult r = Swarm(p, s).run(control);
        QVERIFY2(std::abs(r.best[0] + 1.035579) < 1e-5, qPrintable(QString::number(r.best[0])));
        QVERIFY(r.history[r.history.size() - 2] > 0.0);  // the swarm's own best was in the local well
        QVERIFY(r.evaluations <= 4 * 401);

        // A goal that is not the fitness's minimum (as an IK goal with a pull toward the last pose can be): near
        // the right-hand well's bottom, met by a later start whose fitness stays above the best's (in the left-hand
        // well). The answer is the point that meets it, not the lower best.
        p.goal = [](const Eigen::VectorXd& x) { return x[0] > 0.9 && x[0] < 1.0; };
        s.seed = std::uint64_t(seedWith(false));  // the best in the left-hand (global) well this time
        QVERIFY(s.seed > 0);
        const PsoResult met = Swarm(p, s).run(control);
        QCOMPARE(met.reason, StopReason::Converged);
        QVERIFY2(met.best[0] > 0.9 && met.best[0] < 1.0, qPrintable(QString::number(met.best[0])));
        QVERIFY(met.history[met.history.size() - 2] < 0.0);  // the swarm's best was lower, in the other well
        QCOMPARE(met.bestFitness, well(met.best));
    }
};

QTEST_GUILESS_MAIN(TestLocalSearch)
#include "tst_localsearch.moc"
