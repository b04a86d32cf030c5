// IK-PSO against the closed-form 2-link solution, unreachable targets, the biped, bad input, control.

#include "ik/iksolver.h"
#include "io/robotfile.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/chainmodel.h"
#include "kinematics/modelfactory.h"
#include "support/analyticik.h"
#include "support/twolinkchain.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace gs;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
using test::L1;
using test::L2;
using test::tipAt;
using test::twoLink;

bool withinLimits(const KinematicModel& m, const Eigen::VectorXd& q)
{
    return (q.array() >= m.lowerLimits().array()).all() && (q.array() <= m.upperLimits().array()).all();
}

/// The same chain without an analytic Jacobian: exercises the refiner's central-difference path.
class NumericOnlyChain final : public KinematicModel {
public:
    explicit NumericOnlyChain(std::shared_ptr<const ChainModel> inner)
        : m_inner(std::move(inner))
    {
        m_joints = m_inner->joints();
        m_pointNames = m_inner->pointNames();
        m_angleNames = m_inner->angleNames();
        m_totalMass = m_inner->totalMass();
    }
    void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& q, BatchWorkspace& ws) const override
    {
        m_inner->evaluate(q, ws);
    }
    double lengthScale() const override { return m_inner->lengthScale(); }

private:
    std::shared_ptr<const ChainModel> m_inner;
};

double angleDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return std::max(std::abs(std::remainder(a[0] - b[0], 2 * M_PI)), std::abs(std::remainder(a[1] - b[1], 2 * M_PI)));
}
}  // namespace

class TestIk : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void matchesAnalyticTwoLinkWithinLimits()
    {
        // Targets made by FK of random angles inside the limits: all reachable inside the limits.
        const auto model = twoLink(-90, 135, -150, 150);
        IkSolver solver(model, IkSettings{});
        std::mt19937_64 rng(2026);
        std::uniform_real_distribution<double> q1(-90 * kDeg, 135 * kDeg), q2(-150 * kDeg, 150 * kDeg);
        int branchChecked = 0;
        long long evaluations = 0;
        const int targets = 1000;
        for (int i = 0; i < targets; ++i) {
            const Eigen::Vector2d truth(q1(rng), q2(rng));
            const Eigen::Vector2d target = test::twoLinkTip(L1, L2, truth[0], truth[1]);
            solver.setSeed(std::uint64_t(i) + 1);
            const IkResult r = solver.solve(tipAt(target));
            const QString where = QStringLiteral("target %1 (%2, %3)").arg(i).arg(target.x()).arg(target.y());
            QVERIFY2(r.converged(), qPrintable(where + QStringLiteral(": ") + nameOf(r.status)));
            QVERIFY2(r.residual <= 1e-6, qPrintable(where));
            QVERIFY2(withinLimits(*model, r.angles), qPrintable(where));
            // Independent check: the closed-form FK of the returned angles.
            const Eigen::Vector2d tip = test::twoLinkTip(L1, L2, r.angles[0], r.angles[1]);
            QVERIFY2((tip - target).norm() <= 1e-6, qPrintable(where));
            QVERIFY2(std::abs((tip - target).norm() - r.residual) < 1e-12, qPrintable(where));
            // The answer is one of the two analytic elbow branches.
            const auto branches = test::twoLinkIk(L1, L2, target);
            QVERIFY(branches);
            const double d =
                std::min(angleDistance(r.angles, branches->first), angleDistance(r.angles, branches->second));
            if (std::abs(truth[1]) > 5 * kDeg) {  // away from the singular straight arm
                QVERIFY2(d < 1e-4, qPrintable(where + QStringLiteral(": %1 rad from both branches").arg(d)));
                ++branchChecked;
            }
            evaluations += r.evaluations;
        }
        QVERIFY(branchChecked > 900);
        qInfo("mean FK evaluations per solve: %.1f", double(evaluations) / targets);
    }

    void refinementTriesDistinctParticlesBeforeTheSwarmSteps()
    {
        // A 3-link arm with limits: from the swarm's best initial particle the refinement sometimes ends in a local
        // minimum with joints pinned on their limits. The next-best particles apart from it are tried at once, so
        // no solve needs a swarm step; with one start only, the same targets wait for the swarm.
        ChainDescription c;
        const double lengths[3] = {0.3, 0.25, 0.15}, lo[3] = {-90, -150, -90}, hi[3] = {135, 0, 90};
        for (int i = 0; i < 3; ++i)
            c.links.push_back(
                {lengths[i], 0.1, lengths[i] / 2, {QStringLiteral("j%1").arg(i), lo[i] * kDeg, hi[i] * kDeg}});
        const auto model = std::make_shared<ChainModel>(c);
        std::mt19937_64 rng(20240611);
        std::vector<Eigen::Vector2d> targets;
        for (int i = 0; i < 300; ++i) {
            Eigen::VectorXd q(3);
            for (int j = 0; j < 3; ++j)
                q[j] = std::uniform_real_distribution<double>(lo[j] * kDeg, hi[j] * kDeg)(rng);
            targets.push_back(model->pose(q).point(*model, QStringLiteral("tip")));
        }
        int stepped[2] = {0, 0}, multiStart = 0;
        for (const int starts : {4, 1}) {
            IkSettings s;
            s.refineStarts = starts;
            IkSolver solver(model, s);
            for (size_t i = 0; i < targets.size(); ++i) {
                solver.setSeed(std::uint64_t(i) + 1000);
                const IkResult r = solver.solve(tipAt(targets[i]));
                QVERIFY2(r.converged(), qPrintable(QStringLiteral("target %1, %2 starts").arg(i).arg(starts)));
                QVERIFY(withinLimits(*model, r.angles));
                QVERIFY((model->pose(r.angles).point(*model, QStringLiteral("tip")) - targets[i]).norm() <= 1e-6);
                stepped[starts == 1] += r.iterations > 0;
                multiStart += starts == 4 && r.iterations == 0 && r.refinements >= 2;
            }
        }
        QVERIFY2(multiStart >= 3, qPrintable(QString::number(multiStart)));  // the later starts did land
        QCOMPARE(stepped[0], 0);
        QVERIFY2(stepped[1] >= 3, qPrintable(QString::number(stepped[1])));
    }

    void unreachableGivesTrueResidual()
    {
        // No joint limits: the best effort points the straight arm at the target, |t| - (l1 + l2) short, proven at
        // once (no iteration).
        const auto model = twoLink(-180, 180, -180, 180);
        IkSolver solver(model, IkSettings{});
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> dir(-M_PI, M_PI), dist(0.52, 1.5);
        for (int i = 0; i < 60; ++i) {
            const double a = dir(rng), d = dist(rng);
            const Eigen::Vector2d target(d * std::cos(a), d * std::sin(a));
            solver.setSeed(std::uint64_t(i) + 1);
            const IkResult r = solver.solve(tipAt(target));
            QVERIFY2(!r.converged(), qPrintable(nameOf(r.status)));
            QCOMPARE(r.status, StopReason::Unreachable);
            QCOMPARE(r.iterations, 0);
            QVERIFY2(std::abs(r.residual - (d - (L1 + L2))) <= 1e-9,
                     qPrintable(QStringLiteral("target %1: residual %2, expected %3")
                                    .arg(i)
                                    .arg(r.residual, 0, 'g', 12)
                                    .arg(d - 0.5, 0, 'g', 12)));
            QVERIFY2(std::abs((r.achieved.front() - target).norm() - r.residual) < 1e-12,
                     "the residual is the achieved distance");
        }
        // Inside the inner workspace boundary: |t| < l1 - l2. The folded arm is (l1 - l2) - |t| short.
        const IkResult inner = solver.solve(tipAt({0.03, 0.0}));
        QCOMPARE(inner.status, StopReason::Unreachable);
        QVERIFY2(std::abs(inner.residual - (0.1 - 0.03)) <= 1e-9, qPrintable(QString::number(inner.residual, 'g', 12)));
    }

    void notFoundIsStalledNotUnreachable()
    {
        // The tip out along +x with the upper arm straight up: no pose meets both, but each target alone is
        // reachable, so nothing is proven: the solve stalls out with its best effort.
        const auto model = twoLink(-180, 180, -180, 180);
        IkGoal g = tipAt({0.45, 0.0});
        g.angles.push_back({QStringLiteral("shoulder_abs"), 90 * kDeg});
        const IkResult r = IkSolver(model, IkSettings{}).solve(g);
        QCOMPARE(r.status, StopReason::Stalled);
        QCOMPARE(r.restarts, 4);
        QCOMPARE(r.unreachableBy, 0.0);
        QVERIFY(r.message.isEmpty());
    }

    void limitsMakeATargetUnreachable()
    {
        // The target needs the elbow at +90 but the elbow may only bend to -10..+10: not a claimed success.
        const auto model = twoLink(-180, 180, -10, 10);
        IkSolver solver(model, IkSettings{});
        const IkResult r = solver.solve(tipAt(test::twoLinkTip(L1, L2, 0.0, 90 * kDeg)));
        QVERIFY(!r.converged());
        QVERIFY(r.residual > 0.05);
        QVERIFY(withinLimits(*model, r.angles));
    }

    void aSwarmOfOneStillWorks()
    {
        IkSettings s;
        s.pso.particles = 1;
        IkSolver solver(twoLink(-90, 135, -150, 150), s);
        const Eigen::Vector2d target = test::twoLinkTip(L1, L2, 0.4, -1.1);
        const IkResult r = solver.solve(tipAt(target));
        QVERIFY2(r.converged(), qPrintable(nameOf(r.status)));
        QVERIFY((r.achieved.front() - target).norm() <= 1e-6);
        QVERIFY(std::abs((test::twoLinkTip(L1, L2, r.angles[0], r.angles[1]) - target).norm() - r.residual) < 1e-12);
    }

    void numericJacobianPathAlsoConverges()
    {
        const auto model = std::make_shared<NumericOnlyChain>(twoLink(-90, 135, -150, 150));
        IkSolver solver(model, IkSettings{});
        std::mt19937_64 rng(8);
        std::uniform_real_distribution<double> q1(-90 * kDeg, 135 * kDeg), q2(-150 * kDeg, 150 * kDeg);
        for (int i = 0; i < 100; ++i) {
            const double a = q1(rng), b = q2(rng);
            const Eigen::Vector2d target = test::twoLinkTip(L1, L2, a, b);
            solver.setSeed(std::uint64_t(i) + 1);
            const IkResult r = solver.solve(tipAt(target));
            QVERIFY2(r.converged(), qPrintable(QString::number(i)));
            QVERIFY(r.refinements >= 1);
            QVERIFY((test::twoLinkTip(L1, L2, r.angles[0], r.angles[1]) - target).norm() <= 1e-6);
        }
    }

    void pureSwarmAlsoConverges()
    {
        const auto model = twoLink(-90, 135, -150, 150);
        IkSettings s;
        s.refine = false;
        IkSolver solver(model, s);
        const Eigen::Vector2d target = test::twoLinkTip(L1, L2, 0.4, -1.1);
        const IkResult r = solver.solve(tipAt(target));
        QVERIFY2(r.converged(), qPrintable(nameOf(r.status)));
        QCOMPARE(r.refinements, 0);
        QVERIFY(r.residual <= 1e-6);
    }

    void deterministic()
    {
        const auto model = makeModel(defaultRobot(), Side::Left);
        IkGoal g;
        g.points.push_back({QStringLiteral("swing_foot"), {0.04, 0.02}});
        g.points.push_back({QStringLiteral("com"), {0.01, 0.15}});
        IkSettings s;
        s.pso.seed = 99;
        const IkResult a = IkSolver(model, s).solve(g), b = IkSolver(model, s).solve(g);
        QCOMPARE(a.angles, b.angles);
        QCOMPARE(a.evaluations, b.evaluations);
    }

    void bipedSwingFootAndCom()
    {
        const RobotDescription robot = defaultRobot();
        const auto model = makeModel(robot, Side::Right, {0.1, 0.0});
        IkSolver solver(model, IkSettings{});
        IkGoal g;
        g.points.push_back({QStringLiteral("swing_foot"), {0.16, 0.02}});
        g.points.push_back({QStringLiteral("com"), {0.11, 0.145}});
        g.angles.push_back({QStringLiteral("swing_sole"), 0.0});
        g.angles.push_back({QStringLiteral("torso_pitch"), 0.0});
        const IkResult r = solver.solve(g);
        QVERIFY2(r.converged(), qPrintable(nameOf(r.status)));
        QVERIFY(withinLimits(*model, r.angles));
        const auto pose = model->pose(r.angles);
        QVERIFY((pose.point(*model, QStringLiteral("left_foot")) - Eigen::Vector2d(0.16, 0.02)).norm() <= 1e-6);
        QVERIFY((pose.com() - Eigen::Vector2d(0.11, 0.145)).norm() <= 1e-6);
        QVERIFY((pose.point(*model, QStringLiteral("right_foot")) - Eigen::Vector2d(0.1, 0.0)).norm() < 1e-15);
        QVERIFY(std::abs(pose.angles[size_t(model->angleIndex(QStringLiteral("swing_sole")))]) <= 1e-4);
    }

    void warmStartAndPullKeepTheBranch()
    {
        // Both elbow branches reach the target. Tracking (a gait frame after frame) warm-starts from the previous
        // pose and pulls toward it: the answer must stay on that pose's branch, whichever it is.
        const auto model = twoLink(-180, 180, -180, 180);
        const Eigen::Vector2d target = test::twoLinkTip(L1, L2, 0.3, 1.2);
        const auto branches = *test::twoLinkIk(L1, L2, target);
        for (const Eigen::Vector2d& wanted : {branches.first, branches.second}) {
            IkGoal g = tipAt(target);
            g.reference = wanted + Eigen::Vector2d(0.05, -0.05);
            g.referenceWeight = 1e-4;
            for (std::uint64_t seed = 1; seed <= 10; ++seed) {
                IkSettings s;
                s.pso.seed = seed;
                const Eigen::VectorXd previous = g.reference;
                const IkResult r = IkSolver(model, s).solve(g, {}, &previous);
                QVERIFY(r.converged());
                QVERIFY2(angleDistance(r.angles, wanted) < 1e-4, qPrintable(QStringLiteral("seed %1").arg(seed)));
            }
        }
    }

    void aWarmStartIsRefinedAloneFirst()
    {
        // Tracking: a target moved a little from the previous pose's is met by refining that pose alone, before any
        // swarm (no iteration, one refinement, a handful of evaluations).
        const auto model = twoLink(-90, 135, -150, 0);
        const Eigen::VectorXd previous = Eigen::Vector2d(0.4, -1.1);
        const Eigen::Vector2d moved = test::twoLinkTip(L1, L2, 0.41, -1.12);
        IkSolver solver(model, IkSettings{});
        PsoControl c;
        int snapshots = 0;
        c.onSnapshot = [&](const SwarmSnapshot& s) {
            ++snapshots;
            QCOMPARE(s.positions.cols(), 1);  // the one pose the solve used
            QCOMPARE(s.pointsX.cols(), 1);
        };
        const IkResult r = solver.solve(tipAt(moved), c, &previous);
        QVERIFY(r.converged());
        QCOMPARE(r.iterations, 0);
        QCOMPARE(r.refinements, 1);
        QVERIFY2(r.evaluations <= 12, qPrintable(QString::number(r.evaluations)));
        QCOMPARE(snapshots, 1);
        QVERIFY((test::twoLinkTip(L1, L2, r.angles[0], r.angles[1]) - moved).norm() <= 1e-6);
        // A warm start whose refinement ends in a local minimum (found here by trying poses until the refiner alone
        // is trapped) hands over to the swarm, which still solves it.
        const Eigen::Vector2d target = test::twoLinkTip(L1, L2, 1.2, -0.3);
        IkProblem problem(model, 1);
        QVERIFY(problem.setGoal(tipAt(target)).isEmpty());
        Refiner refiner(problem);
        Eigen::VectorXd trapped;
        for (int a = 0; a <= 20 && trapped.size() == 0; ++a)
            for (int b = 0; b <= 20 && trapped.size() == 0; ++b) {
                Eigen::VectorXd x = Eigen::Vector2d((-90 + 225.0 * a / 20) * kDeg, -150.0 * b / 20 * kDeg);
                const Eigen::VectorXd start = x;
                const Refiner::Outcome o = refiner.refine(x, IkSettings{}.refineMaxIterations);
                if (o.atMinimum && o.residual > 1e-3)
                    trapped = start;
            }
        QVERIFY(trapped.size() == 2);
        const IkResult fallback = solver.solve(tipAt(target), {}, &trapped);
        QVERIFY(fallback.converged());
        QVERIFY(fallback.refinements >= 2);
        QVERIFY((test::twoLinkTip(L1, L2, fallback.angles[0], fallback.angles[1]) - target).norm() <= 1e-6);
    }

    void rerootedChainCarriesThePoseOver()
    {
        // Put the swing foot flat on the ground, then root the model at that foot: every point stays put.
        const RobotDescription robot = defaultRobot();
        const auto left = makeModel(robot, Side::Left, {0.0, 0.0});
        IkGoal g;
        g.points.push_back({QStringLiteral("swing_foot"), {0.06, 0.0}});
        g.angles.push_back({QStringLiteral("swing_sole"), 0.0});
        g.angles.push_back({QStringLiteral("torso_pitch"), 0.0});
        const IkResult r = IkSolver(left, IkSettings{}).solve(g);
        QVERIFY(r.converged());
        const Eigen::Vector2d rightFoot = left->pose(r.angles).point(*left, QStringLiteral("right_foot"));
        const auto right = makeModel(robot, Side::Right, {rightFoot.x(), 0.0});
        const auto a = left->pose(r.angles), b = right->pose(r.angles);
        for (int k = 0; k < left->pointNames().size(); ++k) {
            const QString& name = left->pointNames()[k];
            if (name.startsWith(QLatin1String("stance")) || name.startsWith(QLatin1String("swing")))
                continue;  // those names swap meaning
            QVERIFY2((a.points[size_t(k)] - b.points[size_t(right->pointIndex(name))]).norm() < 2e-6, qPrintable(name));
        }
    }

    void invalidInputIsReported_data()
    {
        QTest::addColumn<QString>("point");
        QTest::addColumn<double>("x");
        QTest::addColumn<QString>("expected");
        QTest::addRow("unknown point") << QStringLiteral("nose") << 0.1 << QStringLiteral("unknown point \"nose\"");
        QTest::addRow("NaN target") << QStringLiteral("tip") << std::nan("") << QStringLiteral("must be finite");
        QTest::addRow("infinite target") << QStringLiteral("tip") << double(INFINITY)
                                         << QStringLiteral("must be finite");
    }
    void invalidInputIsReported()
    {
        QFETCH(QString, point);
        QFETCH(double, x);
        QFETCH(QString, expected);
        IkSolver solver(twoLink(-90, 90, -90, 90), IkSettings{});
        IkGoal g;
        g.points.push_back({point, {x, 0.1}});
        const IkResult r = solver.solve(g);
        QCOMPARE(r.status, StopReason::InvalidInput);
        QVERIFY2(r.message.contains(expected), qPrintable(r.message));
    }

    void invalidWarmStartAndSettings()
    {
        IkSolver solver(twoLink(-90, 90, -90, 90), IkSettings{});
        const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(3);
        const IkResult r = solver.solve(tipAt({0.2, 0.2}), {}, &wrong);
        QCOMPARE(r.status, StopReason::InvalidInput);
        QVERIFY2(r.message.contains(QLatin1String("3 angles")), qPrintable(r.message));
        IkSettings bad;
        bad.tolerance = -1;
        const IkResult r2 = IkSolver(twoLink(-90, 90, -90, 90), bad).solve(tipAt({0.2, 0.2}));
        QCOMPARE(r2.status, StopReason::InvalidInput);
        QVERIFY2(r2.message.contains(QLatin1String("tolerance")), qPrintable(r2.message));
        QVERIFY(IkSolver(twoLink(-90, 90, -90, 90), IkSettings{})
                    .solve(IkGoal{})
                    .message.contains(QLatin1String("no target")));
    }

    void cancelledAndObserved()
    {
        const auto model = twoLink(-180, 180, -180, 180);
        IkSettings s;
        s.pso.stallIterations = 0;     // an unreachable target would otherwise stall out
        s.pso.maxIterations = 100000;  // the bound; cancelled at 50
        IkSolver solver(model, s);
        std::stop_source source;
        PsoControl c;
        c.stop = source.get_token();
        int snapshots = 0;
        c.snapshotIntervalMs = 0;
        c.onSnapshot = [&](const SwarmSnapshot& snap) {
            ++snapshots;
            QCOMPARE(snap.positions.rows(), 2);
            QVERIFY((snap.positions.array() >= -M_PI).all() && (snap.positions.array() <= M_PI).all());
            if (snap.iteration >= 50)
                source.request_stop();
        };
        IkGoal g = tipAt({0.45, 0.0});  // with the upper arm straight up: met by no pose, proven by nothing
        g.angles.push_back({QStringLiteral("shoulder_abs"), 90 * kDeg});
        const IkResult r = solver.solve(g, c);
        QCOMPARE(r.status, StopReason::Cancelled);
        QCOMPARE(r.iterations, 50);
        QVERIFY(snapshots >= 50);
        // The best so far, with its true residual: the tip's distance from the target, as the model places it.
        QVERIFY(
            std::abs((model->pose(r.angles).point(*model, QStringLiteral("tip")) - Eigen::Vector2d(0.45, 0.0)).norm() -
                     r.residual) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestIk)
#include "tst_ik.moc"
