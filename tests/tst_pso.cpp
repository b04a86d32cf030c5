// The swarm on plain test functions: optimum reached within stated budgets and seeds, determinism,
// neighbourhoods, bounds never violated, every stop condition.

#include "ik/iksettings.h"
#include "pso/psopresets.h"
#include "pso/swarm.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <thread>

using namespace gs;

namespace {

/// A test function in a box; every evaluated position is checked against the box.
class TestFunction final : public Problem {
public:
    enum Kind { Sphere, Rosenbrock, Rastrigin, ShiftedSphere, Constant, Schwefel };
    TestFunction(Kind k, int dim, double lo, double hi)
        : m_kind(k)
        , m_lb(Eigen::VectorXd::Constant(dim, lo))
        , m_ub(Eigen::VectorXd::Constant(dim, hi))
    {
    }
    int dimension() const override { return int(m_lb.size()); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lb; }
    const Eigen::VectorXd& upperBounds() const override { return m_ub; }
    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) override
    {
        for (Eigen::Index i = 0; i < x.cols(); ++i) {
            const auto c = x.col(i);
            if ((c.array() < m_lb.array()).any() || (c.array() > m_ub.array()).any())
                ++violations;
            switch (m_kind) {
            case Sphere: f[i] = c.squaredNorm(); break;
            case ShiftedSphere: f[i] = (c.array() - 10.0).square().sum(); break;  // optimum outside the box
            case Constant: f[i] = 1.0; break;
            case Rosenbrock: {
                double s = 0;
                for (Eigen::Index d = 0; d + 1 < c.size(); ++d)
                    s += 100.0 * std::pow(c[d + 1] - c[d] * c[d], 2) + std::pow(1.0 - c[d], 2);
                f[i] = s;
                break;
            }
            case Rastrigin:
                f[i] = 10.0 * double(c.size()) + (c.array().square() - 10.0 * (2.0 * M_PI * c.array()).cos()).sum();
                break;
            case Schwefel:  // pagmo's form: minimum ~0 at 420.9687 in every coordinate, next best 118.4 (2-D)
                f[i] = 418.9828872724338 * double(c.size()) - (c.array() * c.array().abs().sqrt().sin()).sum();
                break;
            }
        }
        evaluations += x.cols();
    }
    long long violations = 0;
    long long evaluations = 0;

private:
    Kind m_kind;
    Eigen::VectorXd m_lb, m_ub;
};

PsoSettings settings(int particles, int iterations, std::uint64_t seed)
{
    PsoSettings s;
    s.particles = particles;
    s.maxIterations = iterations;
    s.seed = seed;
    return s;
}
}  // namespace

class TestPso : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void reachesOptimum_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("dim");
        QTest::addColumn<double>("bound");
        QTest::addColumn<int>("particles");
        QTest::addColumn<int>("iterations");
        QTest::addColumn<double>("target");
        QTest::addColumn<int>("topology");
        QTest::addColumn<int>("inertia");
        // Budgets stated here: every seed 1..5 must reach the target fitness within them.
        QTest::addRow("sphere 10-D") << int(TestFunction::Sphere) << 10 << 5.0 << 30 << 2000 << 1e-10
                                     << int(Topology::Global) << int(InertiaMode::Constant);
        QTest::addRow("sphere 10-D constriction") << int(TestFunction::Sphere) << 10 << 5.0 << 30 << 2000 << 1e-10
                                                  << int(Topology::Global) << int(InertiaMode::Constriction);
        QTest::addRow("sphere 5-D linear 0.9-0.4") << int(TestFunction::Sphere) << 5 << 5.0 << 30 << 3000 << 1e-10
                                                   << int(Topology::Global) << int(InertiaMode::Linear);
        QTest::addRow("sphere 10-D ring") << int(TestFunction::Sphere) << 10 << 5.0 << 30 << 3000 << 1e-10
                                          << int(Topology::Ring) << int(InertiaMode::Constant);
        QTest::addRow("sphere 10-D von Neumann") << int(TestFunction::Sphere) << 10 << 5.0 << 30 << 3000 << 1e-10
                                                 << int(Topology::VonNeumann) << int(InertiaMode::Constant);
        QTest::addRow("rosenbrock 2-D") << int(TestFunction::Rosenbrock) << 2 << 2.048 << 30 << 5000 << 1e-8
                                        << int(Topology::Global) << int(InertiaMode::Constant);
        QTest::addRow("rosenbrock 4-D") << int(TestFunction::Rosenbrock) << 4 << 2.048 << 40 << 5000 << 1e-6
                                        << int(Topology::Global) << int(InertiaMode::Constant);
        QTest::addRow("rastrigin 2-D von Neumann") << int(TestFunction::Rastrigin) << 2 << 5.12 << 40 << 5000 << 1e-8
                                                   << int(Topology::VonNeumann) << int(InertiaMode::Constant);
    }
    void reachesOptimum()
    {
        QFETCH(int, kind);
        QFETCH(int, dim);
        QFETCH(double, bound);
        QFETCH(int, particles);
        QFETCH(int, iterations);
        QFETCH(double, target);
        QFETCH(int, topology);
        QFETCH(int, inertia);
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            TestFunction f(TestFunction::Kind(kind), dim, -bound, bound);
            PsoSettings s = settings(particles, iterations, seed);
            s.targetFitness = target;
            s.topology = Topology(topology);
            s.inertia = InertiaMode(inertia);
            if (s.inertia == InertiaMode::Constriction)
                s.useConstriction();
            Swarm swarm(f, s);
            const PsoResult r = swarm.run();
            if (r.reason != StopReason::Converged)
                QFAIL(qPrintable(QStringLiteral("seed %1: %2 after %3 iterations, best %4")
                                     .arg(seed)
                                     .arg(nameOf(r.reason))
                                     .arg(r.iterations)
                                     .arg(r.bestFitness)));
            QVERIFY(r.bestFitness <= target);
            QCOMPARE(r.evaluations, f.evaluations);
        }
    }

    void deterministicWithSeed()
    {
        auto once = [](std::uint64_t seed, Topology t) {
            TestFunction f(TestFunction::Rastrigin, 4, -5.12, 5.12);
            PsoSettings s = settings(20, 200, seed);
            s.topology = t;
            Swarm swarm(f, s);
            PsoControl c;
            c.recordHistory = true;
            return swarm.run(c);
        };
        for (Topology t : {Topology::Global, Topology::Ring, Topology::VonNeumann}) {
            const PsoResult a = once(42, t), b = once(42, t), other = once(43, t);
            QCOMPARE(a.best, b.best);  // bit-identical
            QCOMPARE(a.history, b.history);
            QCOMPARE(a.history.size(), size_t(201));
            QVERIFY(a.best != other.best);
        }
    }

    void neighbourhoods()
    {
        TestFunction f(TestFunction::Sphere, 2, -1, 1);
        auto hood = [&](Topology t, int n, int i, int k = 1) {
            PsoSettings s = settings(n, 1, 1);
            s.topology = t;
            s.ringNeighbours = k;
            return Swarm(f, s).neighbourhood(i);
        };
        using V = std::vector<int>;
        QCOMPARE(hood(Topology::Global, 5, 3), V({0, 1, 2, 3, 4}));
        QCOMPARE(hood(Topology::Ring, 10, 0), V({0, 1, 9}));
        QCOMPARE(hood(Topology::Ring, 10, 5, 2), V({3, 4, 5, 6, 7}));
        QCOMPARE(hood(Topology::Ring, 4, 0, 5), V({0, 1, 2, 3}));  // k larger than the swarm: everyone
        // 3 x 3 torus.
        QCOMPARE(hood(Topology::VonNeumann, 9, 4), V({1, 3, 4, 5, 7}));
        QCOMPARE(hood(Topology::VonNeumann, 9, 0), V({0, 1, 2, 3, 6}));
        // 10 particles: rows of 4, 4, 2; each row and column wraps at its own length.
        QCOMPARE(hood(Topology::VonNeumann, 10, 9), V({1, 5, 8, 9}));
        QCOMPARE(hood(Topology::VonNeumann, 10, 3), V({0, 2, 3, 7}));
    }

    void topologySlowsTheSpreadOfInformation()
    {
        // Same seed, same sphere: the ring's smaller neighbourhoods converge later than the global best.
        auto iterationsTo = [](Topology t) {
            TestFunction f(TestFunction::Sphere, 10, -5, 5);
            PsoSettings s = settings(30, 5000, 3);
            s.targetFitness = 1e-10;
            s.topology = t;
            return Swarm(f, s).run().iterations;
        };
        QVERIFY2(iterationsTo(Topology::Global) < iterationsTo(Topology::Ring),
                 qPrintable(QStringLiteral("global %1, ring %2")
                                .arg(iterationsTo(Topology::Global))
                                .arg(iterationsTo(Topology::Ring))));
    }

    void boundsNeverViolated_data()
    {
        QTest::addColumn<int>("handling");
        QTest::addColumn<double>("reach");  // how close to the wall nearest the optimum the best must get
        QTest::addRow("clamp") << int(BoundHandling::Clamp) << 1.999;
        QTest::addRow("reflect") << int(BoundHandling::Reflect) << 1.9;
        // Re-seeding throws a particle that hits the wall back into the box: it explores, it never sits on a wall.
        QTest::addRow("reseed") << int(BoundHandling::Reseed) << 1.0;
    }
    void boundsNeverViolated()
    {
        QFETCH(int, handling);
        QFETCH(double, reach);
        for (std::uint64_t seed = 1; seed <= 50; ++seed) {
            // The optimum at (10, 10, 10) lies outside [-1, 2]^3: the swarm keeps pushing against the walls.
            TestFunction f(TestFunction::ShiftedSphere, 3, -1.0, 2.0);
            PsoSettings s = settings(16, 100, seed);
            s.bounds = BoundHandling(handling);
            s.vmaxFraction = 2.0;  // steps longer than the box
            Swarm swarm(f, s);
            long long snapshotViolations = 0;
            PsoControl c;
            c.snapshotIntervalMs = 0.0;
            c.onSnapshot = [&](const SwarmSnapshot& snap) {
                snapshotViolations += ((snap.positions.array() < -1.0) || (snap.positions.array() > 2.0)).count();
            };
            const PsoResult r = swarm.run(c);
            QCOMPARE(f.violations, 0LL);
            QCOMPARE(snapshotViolations, 0LL);
            QCOMPARE(r.iterations, 100);
            QVERIFY((r.best.array() > reach).all());  // it went toward the corner nearest the optimum
        }
    }

    void stopsOnEveryCondition()
    {
        {  // max iterations
            TestFunction f(TestFunction::Rastrigin, 3, -5, 5);
            const PsoResult r = Swarm(f, settings(10, 17, 1)).run();
            QCOMPARE(r.reason, StopReason::MaxIterations);
            QCOMPARE(r.iterations, 17);
            QCOMPARE(r.evaluations, 10LL * 18);
        }
        {  // stagnation: a flat function never gains
            TestFunction f(TestFunction::Constant, 3, -5, 5);
            PsoSettings s = settings(10, 5000, 1);
            s.stallIterations = 25;
            const PsoResult r = Swarm(f, s).run();
            QCOMPARE(r.reason, StopReason::Stalled);
            QCOMPARE(r.iterations, 25);
        }
        {  // restarts after a stall, then stalled for good
            TestFunction f(TestFunction::Constant, 3, -5, 5);
            PsoSettings s = settings(10, 5000, 1);
            s.stallIterations = 25;
            s.restarts = 2;
            const PsoResult r = Swarm(f, s).run();
            QCOMPARE(r.reason, StopReason::Stalled);
            QCOMPARE(r.restarts, 2);
            QCOMPARE(r.iterations, 75);
        }
        {  // time budget
            TestFunction f(TestFunction::Rastrigin, 8, -5, 5);
            PsoSettings s = settings(50, 100000, 1);
            s.timeBudgetMs = 60;
            const PsoResult r = Swarm(f, s).run();
            QCOMPARE(r.reason, StopReason::TimeBudget);
            QVERIFY2(r.timeMs >= 60 && r.timeMs < 2000, qPrintable(QString::number(r.timeMs)));
        }
        {  // fitness satisfied
            TestFunction f(TestFunction::Sphere, 2, -5, 5);
            PsoSettings s = settings(10, 5000, 1);
            s.targetFitness = 1e-4;
            const PsoResult r = Swarm(f, s).run();
            QCOMPARE(r.reason, StopReason::Converged);
            QVERIFY(r.bestFitness <= 1e-4);
            QVERIFY(r.iterations < 5000);
        }
    }

    void cancelledFromAnotherThread()
    {
        TestFunction f(TestFunction::Rastrigin, 8, -5, 5);
        PsoSettings s = settings(50, 100000, 1);
        Swarm swarm(f, s);
        std::stop_source source;
        PsoControl c;
        c.stop = source.get_token();
        std::atomic<int> seen{0};
        c.onIteration = [&](int it, double) { seen = it; };
        std::thread canceller([&] {
            while (seen.load() < 20)
                std::this_thread::yield();
            source.request_stop();
        });
        const PsoResult r = swarm.run(c);
        canceller.join();
        QCOMPARE(r.reason, StopReason::Cancelled);
        QVERIFY(r.iterations >= 20);
        QVERIFY(r.iterations < 100000);
        QCOMPARE(r.best.size(), 8);  // the best so far is still returned
    }

    void warmStartSeedsTheSwarmAroundThePose()
    {
        TestFunction f(TestFunction::Sphere, 3, -5, 5);
        PsoSettings s = settings(20, 0, 1);
        s.warmFraction = 0.5;
        s.warmSpread = 0.01;  // +-0.1 around the pose in a range of 10
        Swarm swarm(f, s);
        const Eigen::VectorXd pose = Eigen::Vector3d(1.0, -2.0, 3.0);
        swarm.initialize(&pose);
        QCOMPARE(Eigen::VectorXd(swarm.positions().col(0)), pose);
        for (int i = 1; i < 10; ++i)
            QVERIFY((swarm.positions().col(i) - pose).cwiseAbs().maxCoeff() <= 0.1 + 1e-12);
        int far = 0;
        for (int i = 10; i < 20; ++i)
            far += (swarm.positions().col(i) - pose).cwiseAbs().maxCoeff() > 0.1;
        QVERIFY(far >= 8);
    }

    void invalidSettingsAreReported()
    {
        TestFunction f(TestFunction::Sphere, 2, -1, 1);
        PsoSettings s = settings(10, 10, 1);
        s.c1 = -1;
        const PsoResult r = Swarm(f, s).run();
        QCOMPARE(r.reason, StopReason::InvalidInput);
        QVERIFY2(r.message.contains(QLatin1String("c1")) && r.message.contains(QLatin1String("-1")),
                 qPrintable(r.message));

        TestFunction inverted(TestFunction::Sphere, 2, 1, -1);
        const PsoResult r2 = Swarm(inverted, settings(10, 10, 1)).run();
        QCOMPARE(r2.reason, StopReason::InvalidInput);
        QVERIFY2(r2.message.contains(QLatin1String("bounds")), qPrintable(r2.message));
    }

    void presetsAreCompleteAndValid()
    {
        const std::vector<PsoPresetInfo>& list = psoPresets();
        QVERIFY(list.size() >= 3);
        QCOMPARE(list.front().name, defaultPsoPresetName());
        QCOMPARE(defaultPsoPresetName(), QStringLiteral("general"));
        QStringList names;
        for (const PsoPresetInfo& p : list) {
            QVERIFY2(!names.contains(p.name), qPrintable(p.name));
            names << p.name;
            QVERIFY(!p.description.isEmpty());
            const std::optional<PsoSettings> s = psoPreset(p.name);
            QVERIFY2(s, qPrintable(p.name));
            QVERIFY2(s->validate().empty(), qPrintable(p.name + QStringLiteral(": ") + formatErrors(s->validate())));
        }
        for (const char* n : {"general", "paper", "gaitswarm"})
            QVERIFY2(names.contains(QLatin1String(n)), n);
        QVERIFY(!psoPreset(QStringLiteral("Paper")));  // names are exact
        QVERIFY(!psoPreset(QString()));

        // The paper's swarm (Shi and Eberhart's schedule), and the IK defaults exactly as IkSettings builds them.
        const PsoSettings paper = *psoPreset(QStringLiteral("paper"));
        QCOMPARE(paper.inertia, InertiaMode::Linear);
        QCOMPARE(paper.wStart, 0.9);
        QCOMPARE(paper.wEnd, 0.4);
        QCOMPARE(paper.c1, 2.0);
        QCOMPARE(paper.c2, 2.0);
        QCOMPARE(paper.topology, Topology::Global);
        QVERIFY(*psoPreset(QStringLiteral("gaitswarm")) == IkSettings::defaultPso());
        QVERIFY(!(*psoPreset(QStringLiteral("general")) == PsoSettings{}));
    }

    void generalPresetFindsSchwefelsOptimum()
    {
        // 2-D Schwefel in pagmo's box [-500, 500]^2: the optimum (420.97, 420.97) sits near a wall and the next
        // best minimum is 118.4 away in fitness. Budget: 20 particles, 300 iterations, seeds 1..10. The general
        // preset finds the optimum with every seed; the generic defaults (global best, clamping walls) and the
        // paper's swarm miss it with some (3 of 10 each when this was written).
        auto run = [](const PsoSettings& base, std::uint64_t seed) {
            TestFunction f(TestFunction::Schwefel, 2, -500.0, 500.0);
            PsoSettings s = base;
            s.particles = 20;
            s.maxIterations = 300;
            s.seed = seed;
            s.targetFitness = -1.0;  // never met: every run spends the whole budget
            const PsoResult r = Swarm(f, s).run();
            return r.bestFitness;
        };
        int defaultsMissed = 0, paperMissed = 0;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            const double g = run(*psoPreset(QStringLiteral("general")), seed);
            QVERIFY2(g < 1e-6, qPrintable(QStringLiteral("seed %1: %2").arg(seed).arg(g)));
            defaultsMissed += run(PsoSettings{}, seed) > 100.0;
            paperMissed += run(*psoPreset(QStringLiteral("paper")), seed) > 100.0;
        }
        QVERIFY2(defaultsMissed > 0 && paperMissed > 0, "the test no longer tells the presets apart");
    }

    void reflectingWallsDoNotTrapTheSwarm()
    {
        // What the paper's swarm does on 30-D Rosenbrock in pagmo's box [-5, 10] (bench_pso --log): a coordinate
        // that overshoots is clamped onto the wall with zero velocity; once the best has it there, the attractors
        // agree and it never leaves (seeds 2 and 4 end near 1000 with x_29 = 10). Reflecting walls: it never
        // stays on the wall.
        for (std::uint64_t seed : {2, 4}) {
            TestFunction f(TestFunction::Rosenbrock, 30, -5.0, 10.0);
            PsoSettings s = *psoPreset(QStringLiteral("paper"));
            s.particles = 40;
            s.maxIterations = 2000;
            s.seed = seed;
            s.targetFitness = -1.0;
            const PsoResult clamped = Swarm(f, s).run();
            QVERIFY2(clamped.best[29] == 10.0, qPrintable(QString::number(clamped.best[29])));
            s.bounds = BoundHandling::Reflect;
            const PsoResult reflected = Swarm(f, s).run();
            QVERIFY2(reflected.best[29] < 10.0, qPrintable(QString::number(reflected.best[29])));
            QVERIFY2(reflected.bestFitness < 0.2 * clamped.bestFitness,
                     qPrintable(QStringLiteral("%1 against %2").arg(reflected.bestFitness).arg(clamped.bestFitness)));
        }
    }

    void neighbourhoodsWithoutSelf()
    {
        TestFunction f(TestFunction::Sphere, 2, -1, 1);
        auto hood = [&](Topology t, int n, int i, int k = 1) {
            PsoSettings s = settings(n, 1, 1);
            s.topology = t;
            s.ringNeighbours = k;
            s.excludeSelf = true;
            return Swarm(f, s).neighbourhood(i);
        };
        using V = std::vector<int>;
        QCOMPARE(hood(Topology::Global, 5, 3), V({0, 1, 2, 4}));
        QCOMPARE(hood(Topology::Ring, 10, 0), V({1, 9}));
        QCOMPARE(hood(Topology::Ring, 10, 5, 2), V({3, 4, 6, 7}));
        QCOMPARE(hood(Topology::VonNeumann, 9, 4), V({1, 3, 5, 7}));
        QCOMPARE(hood(Topology::Ring, 2, 1), V({0}));

        PsoSettings one = settings(1, 10, 1);
        one.excludeSelf = true;
        QVERIFY(formatErrors(one.validate()).contains(QLatin1String("particles")));
    }

    void theLeaderFollowsTheRunnerUp()
    {
        // Global best without self: every particle but the leader is pulled toward the leader's best, and the
        // leader toward the runner-up. On a 1-D sphere with c1 = 0 and w = 0, a particle's next position lies
        // between where it is and its attractor: the leader must move toward the runner-up's best.
        TestFunction f(TestFunction::Sphere, 1, -10, 10);
        PsoSettings s = settings(3, 1, 5);
        s.excludeSelf = true;
        s.w = 0.0;
        s.c1 = 0.0;
        s.c2 = 1.0;
        Swarm swarm(f, s);
        swarm.initialize();
        const Eigen::MatrixXd x0 = swarm.positions();
        int leader = 0, runnerUp = -1;
        for (int i = 1; i < 3; ++i)
            if (std::abs(x0(0, i)) < std::abs(x0(0, leader)))
                leader = i;
        for (int i = 0; i < 3; ++i)
            if (i != leader && (runnerUp < 0 || std::abs(x0(0, i)) < std::abs(x0(0, runnerUp))))
                runnerUp = i;
        swarm.step();
        const double from = x0(0, leader), to = x0(0, runnerUp), now = swarm.positions()(0, leader);
        QVERIFY2(now != from, "the leader did not move");
        QVERIFY2((now - from) * (to - from) > 0.0 && std::abs(now - from) <= std::abs(to - from),
                 qPrintable(QStringLiteral("from %1 toward %2, now %3").arg(from).arg(to).arg(now)));
    }

    void evaluationBudgetBoundsRestartsToo()
    {
        // A flat function never gains: with stalls of 25 and many restarts, only the evaluation budget stops it.
        TestFunction f(TestFunction::Constant, 3, -5, 5);
        PsoSettings s = settings(10, 5000, 1);
        s.stallIterations = 25;
        s.restarts = 1000;
        s.maxEvaluations = 555;  // the initial 10, then 54 steps or restarts of 10; a 56th would pass 555
        const PsoResult r = Swarm(f, s).run();
        QCOMPARE(r.reason, StopReason::MaxIterations);
        QCOMPARE(r.evaluations, 550LL);
        QCOMPARE(f.evaluations, 550LL);
        QCOMPARE(r.restarts, 2);                  // after iterations 25 and 50
        QCOMPARE(r.iterations, 54 - r.restarts);  // the rest were steps

        PsoSettings bad = settings(10, 10, 1);
        bad.maxEvaluations = -1;
        QVERIFY(formatErrors(bad.validate()).contains(QLatin1String("max_evaluations")));
        // Off by default: the iteration budget alone, as before.
        QCOMPARE(Swarm(f, settings(10, 17, 1)).run().evaluations, 10LL * 18);
    }

    void namesRoundTrip()
    {
        for (StopReason r :
             {StopReason::Converged, StopReason::MaxIterations, StopReason::Stalled, StopReason::TimeBudget,
              StopReason::Cancelled, StopReason::InvalidInput, StopReason::Unreachable})
            QCOMPARE(stopReasonFromString(nameOf(r)), std::optional<StopReason>(r));
        QCOMPARE(nameOf(StopReason::MaxIterations), QStringLiteral("max_iterations"));
        QCOMPARE(nameOf(StopReason::Unreachable), QStringLiteral("unreachable"));
        QVERIFY(!stopReasonFromString(QStringLiteral("unreached")));
        QCOMPARE(topologyFromString(QStringLiteral("vonneumann")), std::optional<Topology>(Topology::VonNeumann));
        QVERIFY(!topologyFromString(QStringLiteral("star")));
    }
};

QTEST_GUILESS_MAIN(TestPso)
#include "tst_pso.moc"
