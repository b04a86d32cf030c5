// "The hot solver loop allocates nothing", measured: every operator new in this process is counted.

#include "ik/ikproblem.h"
#include "ik/iksolver.h"
#include "ik/refiner.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "kinematics/modelfactory.h"
#include "pso/localsearch.h"
#include "pso/psopresets.h"
#include "pso/swarm.h"
#include "sim/simulator.h"

#include <QTest>

#include <array>
#include <atomic>
#include <vector>

// Every heap allocation of the process goes through malloc (operator new and Eigen's aligned_malloc too), so the
// test interposes malloc, calloc and realloc over glibc's own. AddressSanitizer owns malloc itself (memory from
// glibc's allocator, freed through ASan's, aborts), so under ASan nothing is interposed and every test skips, saying
// why.
#if defined(__SANITIZE_ADDRESS__)
#define GS_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GS_UNDER_ASAN 1
#endif
#endif

namespace {
std::atomic<long long> g_allocations{0};
}
#ifndef GS_UNDER_ASAN
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* malloc(size_t n)
{
    ++g_allocations;
    return __libc_malloc(n);
}
void* calloc(size_t n, size_t m)
{
    ++g_allocations;
    return __libc_calloc(n, m);
}
void* realloc(void* p, size_t n)
{
    ++g_allocations;
    return __libc_realloc(p, n);
}
}
#endif

using namespace gs;

class TestAllocations : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void init()
    {
#ifdef GS_UNDER_ASAN
        QSKIP("built with AddressSanitizer, which replaces malloc itself: the allocation counter cannot run here "
              "(the release build runs it)");
#endif
    }

    void swarmStepsAndBatchFitnessAllocateNothing()
    {
        const auto model = makeModel(defaultRobot(), Side::Left);
        IkProblem problem(model, 24);
        IkGoal goal;
        goal.points = {{QStringLiteral("com"), {0.01, 0.145}}, {QStringLiteral("swing_foot"), {0.03, 0.01}}};
        goal.angles = {{QStringLiteral("torso_pitch"), 0.0, 0.01}, {QStringLiteral("swing_sole"), 0.0, 0.01}};
        goal.reference = Eigen::VectorXd::Constant(6, 0.2);
        goal.referenceWeight = 1e-6;
        QVERIFY(problem.setGoal(goal).isEmpty());
        for (int k = 0; k < 6; ++k) {  // each topology, with its particle in its neighbourhood and without
            PsoSettings s = k < 3 ? PsoSettings{} : *psoPreset(QStringLiteral("general"));
            s.particles = 24;
            s.topology = std::array{Topology::Global, Topology::Ring, Topology::VonNeumann}[size_t(k % 3)];
            Swarm swarm(problem, s);
            const Eigen::VectorXd warm = Eigen::VectorXd::Constant(6, 0.3);
            const long long before = g_allocations;
            swarm.initialize(&warm);
            for (int i = 0; i < 200; ++i)
                swarm.step();
            swarm.restart();
            swarm.step();
            QCOMPARE(g_allocations - before, 0LL);
            QVERIFY(swarm.bestFitness() < 1e-2);  // it did work
        }
    }

    void refinementAllocatesNothing()
    {
        const auto model = makeModel(defaultRobot(), Side::Left);
        IkProblem problem(model, 24);
        IkGoal goal;
        goal.points = {{QStringLiteral("swing_foot"), {0.03, 0.01}}};
        goal.angles = {{QStringLiteral("swing_sole"), 0.0, 0.01}};
        QVERIFY(problem.setGoal(goal).isEmpty());
        Refiner refiner(problem);
        Eigen::VectorXd x = Eigen::VectorXd::Constant(6, 0.3);
        const long long before = g_allocations;
        const Refiner::Outcome o = refiner.refine(x, 40);
        QCOMPARE(g_allocations - before, 0LL);
        QVERIFY(o.residual < 1e-6);
    }

    void localSearchAllocatesNothing()
    {
        // The swarm's local search (PsoSettings::localSearch) on an IK problem: its gradient batches (2 x 6 columns)
        // and line searches (12) land in the problem's prepared workspaces after a first run.
        const auto model = makeModel(defaultRobot(), Side::Left);
        IkProblem problem(model, 24);
        IkGoal goal;
        goal.points = {{QStringLiteral("swing_foot"), {0.03, 0.01}}};
        QVERIFY(problem.setGoal(goal).isEmpty());
        LocalSearch search(problem);
        struct GoOn final : LocalSearch::Monitor {
            bool improved(const Eigen::VectorXd&, double) override { return false; }
            bool interrupted() override { return false; }
        } monitor;
        Eigen::VectorXd x = Eigen::VectorXd::Constant(6, 0.3), fx(1);
        problem.evaluate(x, fx);
        double f = fx[0];
        search.run(x, f, 2000, monitor);  // warm-up
        x = Eigen::VectorXd::Constant(6, -0.2);
        problem.evaluate(x, fx);
        f = fx[0];
        const double start = f;
        const long long before = g_allocations;
        const LocalSearch::Outcome o = search.run(x, f, 2000, monitor);
        QCOMPARE(g_allocations - before, 0LL);
        QVERIFY(o.evaluations > 100);  // it did work
        QVERIFY(f < 1e-3 * start);
    }

    void solveLoopAllocatesNothingPerIteration()
    {
        // A whole IK solve allocates its result (angles, achieved points) and nothing that grows with the work:
        // a COM goal no pose can reach (and that the solver cannot prove so) keeps the swarm stepping and the
        // refinement hook refining, trapping and skipping; 20 and 400 iterations must allocate the same.
        const auto model = makeModel(defaultRobot(), Side::Left);
        IkGoal goal;
        goal.points = {{QStringLiteral("com"), {0.0, 0.3}}, {QStringLiteral("swing_foot"), {0.05, 0.02}}};
        // The same with the swarm's local search at the end (pso.local_search), from every particle's best.
        for (const double share : {0.0, 0.1}) {
            IkSettings s;
            s.pso.stallIterations = 0;
            s.pso.localSearch = share;
            long long counts[2] = {0, 0};
            for (int k = 0; k < 2; ++k) {
                s.pso.maxIterations = k == 0 ? 20 : 400;
                IkSolver solver(model, s);
                const int iterations = solver.solve(goal).iterations;  // warm-up: the lazily made buffers
                if (share == 0.0)
                    QCOMPARE(iterations, s.pso.maxIterations);
                else  // the budget less the local search's share (and the refinements' evaluations)
                    QVERIFY(iterations >= s.pso.maxIterations / 2 && iterations < s.pso.maxIterations);
                const long long before = g_allocations;
                const IkResult r = solver.solve(goal);
                counts[k] = g_allocations - before;
                QCOMPARE(r.iterations, iterations);
                QVERIFY(r.refinements >= 2);
            }
            QCOMPARE(counts[1], counts[0]);
        }
    }

    /// The physics check's step loop: once the feet have touched down (the engine pools its contacts), a walk's
    /// steps allocate nothing. Counted between two progress calls, which come from inside the loop.
    void simulationStepsAllocateNothing()
    {
        const Project p = defaultProject();
        const GaitOutcome g = generateGait(p.robot, p.gait);
        QVERIFY(g.gait);
        long long at50 = -1, at400 = -1;
        SimControl c;
        c.progress = [&](int done, int) {
            if (done == 50)
                at50 = g_allocations;
            if (done == 400)
                at400 = g_allocations;
        };
        const SimOutcome o = simulateGait(*g.gait, {}, c);
        QVERIFY(o.result && o.result->report.walked());
        QVERIFY(at50 >= 0 && at400 >= 0);
        QCOMPARE(at400 - at50, 0LL);
    }

    void theCounterCounts()
    {
        // A test that cannot fail is a defect: show that an Eigen allocation and an operator new are both seen.
        long long before = g_allocations;
        Eigen::VectorXd v(100);
        v.setZero();
        QVERIFY(g_allocations - before >= 1);
        before = g_allocations;
        auto* p = new std::vector<int>(10);
        QVERIFY(g_allocations - before >= 2);
        delete p;
    }
};

QTEST_GUILESS_MAIN(TestAllocations)
#include "tst_allocations.moc"
