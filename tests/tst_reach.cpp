// Reachability in words: a goal the geometry proves out of reach ends as "unreachable", quickly, with the closest
// pose and the distance no pose closes; a reachable (or merely hard) goal never does.

#include "gait/gaitgenerator.h"
#include "ik/iksolver.h"
#include "ik/reachability.h"
#include "io/gaitfile.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/chainmodel.h"
#include "kinematics/modelfactory.h"
#include "support/analyticik.h"

#include <QJsonDocument>
#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace gs;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

std::shared_ptr<const ChainModel> chain(const std::vector<double>& lengths,
                                        const std::vector<std::pair<double, double>>& limitsDeg,
                                        Eigen::Vector2d base = Eigen::Vector2d::Zero())
{
    ChainDescription c;
    c.base = base;
    for (size_t i = 0; i < lengths.size(); ++i)
        c.links.push_back({lengths[i],
                           0.1,
                           lengths[i] / 2,
                           {QStringLiteral("j%1").arg(i), limitsDeg[i].first * kDeg, limitsDeg[i].second * kDeg}});
    return std::make_shared<ChainModel>(c);
}

IkGoal pointAt(const QString& point, const Eigen::Vector2d& t)
{
    IkGoal g;
    g.points.push_back({point, t});
    return g;
}

Eigen::VectorXd randomPose(const KinematicModel& m, std::mt19937_64& rng, double atLimitShare = 0.0)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Eigen::VectorXd q(m.dof());
    for (int j = 0; j < m.dof(); ++j) {
        const double lo = m.lowerLimits()[j], hi = m.upperLimits()[j], x = u(rng);
        q[j] = x < atLimitShare / 2 ? lo : x < atLimitShare ? hi : lo + u(rng) * (hi - lo);
    }
    return q;
}

Eigen::Vector2d polar(double r, double a) { return {r * std::cos(a), r * std::sin(a)}; }

/// |a + b e(x)|.
double span(double a, double b, double x) { return std::sqrt(a * a + b * b + 2 * a * b * std::cos(x)); }
}  // namespace

class TestReach : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void ringsHoldEveryPose_data()
    {
        QTest::addColumn<int>("robot");
        QTest::addRow("2-link, no limits") << 0;
        QTest::addRow("2-link, limited") << 1;
        QTest::addRow("3-link, limited") << 2;
        QTest::addRow("5-link, mixed") << 3;
        QTest::addRow("biped, left stance") << 4;
        QTest::addRow("biped, right stance") << 5;
    }
    void ringsHoldEveryPose()
    {
        // The proof's foundation, checked against forward kinematics: in 20000 poses inside the limits (a fifth of
        // the joints exactly on a limit), no point of the model is ever proven unreachable from where it is.
        QFETCH(int, robot);
        std::shared_ptr<const KinematicModel> m;
        switch (robot) {
        case 0: m = chain({0.3, 0.2}, {{-180, 180}, {-180, 180}}); break;
        case 1: m = chain({0.3, 0.3}, {{-40, 100}, {-150, -20}}, {0.1, -0.2}); break;
        case 2: m = chain({0.3, 0.25, 0.15}, {{-90, 135}, {-150, 0}, {20, 90}}); break;
        case 3:
            m = chain({0.1, 0.4, 0.05, 0.2, 0.1}, {{-360, 360}, {-30, 30}, {90, 200}, {-180, 180}, {-10, 0}});
            break;
        default: m = makeModel(defaultRobot(), robot == 4 ? Side::Left : Side::Right, {0.07, 0.01}); break;
        }
        IkSettings s;
        s.tolerance = 1e-12;  // the strictest: even a 1e-12 m gap would be claimed
        IkProblem problem(m, 1);
        problem.setTolerances(s.tolerance, 1e-4);
        const Reachability reach(*m, m->lowerLimits(), m->upperLimits());
        std::mt19937_64 rng(3);
        Eigen::VectorXd witness(m->dof());
        int checked = 0;
        for (int i = 0; i < 20000; ++i) {
            const Eigen::VectorXd q = randomPose(*m, rng, 0.2);
            const KinematicModel::Pose pose = m->pose(q);
            const QString name = m->pointNames()[i % m->pointNames().size()];
            QVERIFY(problem.setGoal(pointAt(name, pose.point(*m, name))).isEmpty());
            const Reachability::Verdict v = reach.exact(problem, witness);
            QVERIFY2(!v.proven,
                     qPrintable(QStringLiteral("pose %1, point %2: %3").arg(i).arg(name, reach.explain(problem, v))));
            ++checked;
        }
        QCOMPARE(checked, 20000);
    }

    void farTargetsAreProvenAtOnce_data()
    {
        QTest::addColumn<int>("links");
        QTest::addColumn<bool>("refine");
        QTest::addRow("2 links") << 2 << true;
        QTest::addRow("3 links") << 3 << true;
        QTest::addRow("2 links, pure swarm") << 2 << false;
    }
    void farTargetsAreProvenAtOnce()
    {
        // The straight arm toward the target is the closest pose: |t - base| - reach short, known without a search.
        QFETCH(int, links);
        QFETCH(bool, refine);
        const Eigen::Vector2d base(0.2, -0.1);
        const auto m = links == 2 ? chain({0.3, 0.2}, {{-180, 180}, {-150, 150}}, base)
                                  : chain({0.3, 0.25, 0.15}, {{-180, 180}, {-150, 10}, {-90, 90}}, base);
        const double reach = m->lengthScale();
        IkSettings s;
        s.refine = refine;
        IkSolver solver(m, s);
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> dir(-M_PI, M_PI), beyond(1e-5, 2.0);
        for (int i = 0; i < 100; ++i) {
            const Eigen::Vector2d target = base + polar(reach + beyond(rng), dir(rng));
            const IkResult r = solver.solve(pointAt(QStringLiteral("tip"), target));
            const QString where = QStringLiteral("target %1").arg(i);
            QCOMPARE(r.status, StopReason::Unreachable);
            QCOMPARE(r.iterations, 0);
            QVERIFY2(r.evaluations <= 3, qPrintable(QString::number(r.evaluations)));
            QVERIFY2(std::abs(r.residual - ((target - base).norm() - reach)) <= 1e-9, qPrintable(where));
            QVERIFY(std::abs(r.unreachableBy - r.residual) <= 1e-12);
            QVERIFY2(r.message.contains(QLatin1String("beyond")), qPrintable(r.message));
            QVERIFY((r.angles.array() >= m->lowerLimits().array()).all() &&
                    (r.angles.array() <= m->upperLimits().array()).all());
        }
    }

    void theDeadZoneIsProven()
    {
        // The elbow bends at most 120 degrees: the tip never comes closer to the shoulder than |l1 + l2 e(120)|.
        // Inside that, the most folded arm pointed at the target is the closest pose.
        const double l1 = 0.3, l2 = 0.25;
        const auto m = chain({l1, l2}, {{-180, 180}, {-120, 120}});
        const double inner = span(l1, l2, 120 * kDeg);
        IkSolver solver(m, IkSettings{});
        std::mt19937_64 rng(6);
        std::uniform_real_distribution<double> dir(-M_PI, M_PI), within(0.0, 1.0);
        for (int i = 0; i < 100; ++i) {
            const double d = within(rng) * (inner - 2e-6);
            const IkResult r = solver.solve(pointAt(QStringLiteral("tip"), polar(d, dir(rng))));
            QCOMPARE(r.status, StopReason::Unreachable);
            QCOMPARE(r.iterations, 0);
            QVERIFY2(
                std::abs(r.residual - (inner - d)) <= 1e-9,
                qPrintable(QStringLiteral("d %1: residual %2, expected %3").arg(d).arg(r.residual).arg(inner - d)));
            QVERIFY(std::abs(std::abs(r.angles[1]) - 120 * kDeg) < 1e-12);
        }
        // The same dead zone on a longer chain is bounded by the triangle inequality: proven, and the best effort is
        // searched for (a short search: no restart) and never closer than the bound.
        const auto longer = chain({l1, l2, 0.02}, {{-180, 180}, {-120, 120}, {-30, 30}});
        IkSolver s3(longer, IkSettings{});
        const IkResult r = s3.solve(pointAt(QStringLiteral("tip"), {0.05, 0.0}));
        QCOMPARE(r.status, StopReason::Unreachable);
        QCOMPARE(r.restarts, 0);
        QVERIFY(r.unreachableBy >= inner - 0.02 - 0.05 - 1e-12);
        QVERIFY(r.residual >= r.unreachableBy);
        QVERIFY2(r.message.contains(QLatin1String("inside")), qPrintable(r.message));
    }

    void theFirstJointsRangeIsSolvedExactly()
    {
        // The shoulder turns only from 0 to 90 degrees: a target behind the base at a reachable distance is out of
        // reach. The answer is the exact closest pose: no pose on a 1500 x 1500 grid over the limits comes closer.
        const double l1 = 0.3, l2 = 0.2;
        const auto m = chain({l1, l2}, {{0, 90}, {-150, 150}});
        IkSolver solver(m, IkSettings{});
        for (const Eigen::Vector2d& target :
             {polar(0.4, 200 * kDeg), polar(0.15, -60 * kDeg), polar(0.45, 135 * kDeg)}) {
            const IkResult r = solver.solve(pointAt(QStringLiteral("tip"), target));
            QCOMPARE(r.status, StopReason::Unreachable);
            QVERIFY2(r.message.contains(QLatin1String("no pose")), qPrintable(r.message));
            QVERIFY(std::abs(r.unreachableBy - r.residual) <= 1e-12);
            double bestGrid = 1e300;
            for (int a = 0; a <= 1500; ++a)
                for (int b = 0; b <= 1500; ++b) {
                    const double q1 = 90 * kDeg * a / 1500, q2 = (-150 + 300.0 * b / 1500) * kDeg;
                    bestGrid = std::min(bestGrid, (test::twoLinkTip(l1, l2, q1, q2) - target).norm());
                }
            QVERIFY2(r.residual <= bestGrid + 1e-12 && r.residual >= bestGrid - 1e-3,
                     qPrintable(QStringLiteral("residual %1, grid %2").arg(r.residual).arg(bestGrid)));
        }
    }

    void reachableOrHardTargetsAreNeverUnreachable_data()
    {
        QTest::addColumn<int>("robot");
        QTest::addRow("2-link leg") << 0;
        QTest::addRow("2-link, shoulder limited") << 1;
        QTest::addRow("3-link arm") << 2;
    }
    void reachableOrHardTargetsAreNeverUnreachable()
    {
        // Targets on the workspace's boundaries: made by FK of poses with joints on or near their limits (the
        // stretched, the folded, the first joint's edge), some pushed out by half the tolerance (reachable within
        // it). Each must converge; pushed out by three tolerances, the far and inner ones must be unreachable.
        QFETCH(int, robot);
        const auto m = robot == 0   ? chain({0.075, 0.075}, {{-150, 0}, {-130, 0}})
                       : robot == 1 ? chain({0.3, 0.2}, {{0, 90}, {-150, 150}})
                                    : chain({0.3, 0.25, 0.15}, {{-90, 135}, {-150, 0}, {-90, 90}});
        const double reach = m->lengthScale(), tol = IkSettings{}.tolerance;
        IkSolver solver(m, IkSettings{});
        std::mt19937_64 rng(robot + 40);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        int unreachable = 0, pushedOut = 0;
        for (int i = 0; i < 400; ++i) {
            Eigen::VectorXd q = randomPose(*m, rng, 0.6);
            if (i % 4 == 0)
                q.tail(m->dof() - 1).setZero();  // stretched (0 is inside every relative range here)
            Eigen::Vector2d t = m->pose(q).point(*m, QStringLiteral("tip"));
            const Eigen::Vector2d radial = t.normalized();
            const bool stretched = i % 4 == 0;
            if (stretched && i % 8 == 0)
                t += 0.5 * tol * radial;  // beyond the reach by half the tolerance: still reachable within it
            solver.setSeed(std::uint64_t(i) + 1);
            const IkResult r = solver.solve(pointAt(QStringLiteral("tip"), t));
            QVERIFY2(r.converged(),
                     qPrintable(QStringLiteral("target %1: %2 %3").arg(i).arg(nameOf(r.status), r.message)));
            if (stretched) {  // three tolerances out: proven
                const IkResult far = solver.solve(pointAt(QStringLiteral("tip"), t + 3.0 * tol * radial));
                ++pushedOut;
                unreachable += far.status == StopReason::Unreachable;
                QVERIFY(std::abs(far.residual - ((t + 3.0 * tol * radial).norm() - reach)) <= 1e-9);
            }
        }
        QCOMPARE(unreachable, pushedOut);
    }

    void bipedComIsNeverProvenAndItsLegsAre()
    {
        const auto m = makeModel(defaultRobot(), Side::Left, {0.05, 0.0});
        IkSolver solver(m, IkSettings{});
        std::mt19937_64 rng(9);
        std::uniform_real_distribution<double> u(-2.0, 2.0);
        // COM targets anywhere (most of them far out of reach): never proven, so never "unreachable".
        const Reachability reach(*m, m->lowerLimits(), m->upperLimits());
        IkProblem problem(m, 1);
        problem.setTolerances(1e-6, 1e-4);
        Eigen::VectorXd witness(6);
        for (int i = 0; i < 2000; ++i) {
            IkGoal g = pointAt(QStringLiteral("com"), {u(rng), u(rng)});
            if (i % 2)
                g.points.push_back({QStringLiteral("swing_foot"),
                                    m->pose(randomPose(*m, rng)).point(*m, QStringLiteral("swing_foot"))});
            QVERIFY(problem.setGoal(g).isEmpty());
            QVERIFY(!reach.exact(problem, witness).proven);
        }
        // Solved: a reachable COM with a reachable foot converges; an out-of-reach COM alone stalls, not unreachable.
        for (int i = 0; i < 20; ++i) {
            const KinematicModel::Pose p = m->pose(randomPose(*m, rng));
            IkGoal g = pointAt(QStringLiteral("com"), p.com());
            g.points.push_back({QStringLiteral("swing_foot"), p.point(*m, QStringLiteral("swing_foot"))});
            solver.setSeed(std::uint64_t(i) + 1);
            QVERIFY(solver.solve(g).converged());
        }
        IkSettings quick;
        quick.pso.restarts = 0;
        const IkResult com = IkSolver(m, quick).solve(pointAt(QStringLiteral("com"), {0.05, 0.5}));
        QCOMPARE(com.status, StopReason::Stalled);
        // The swing foot a metre away (the legs are 0.15 m): proven; so is a stance foot asked to move.
        const IkResult foot = solver.solve(pointAt(QStringLiteral("swing_foot"), {1.05, 0.0}));
        QCOMPARE(foot.status, StopReason::Unreachable);
        QVERIFY(foot.restarts == 0 && foot.residual >= foot.unreachableBy && foot.unreachableBy > 0.5);
        QVERIFY2(foot.message.contains(QLatin1String("stance ankle")), qPrintable(foot.message));
        const IkResult stance = solver.solve(pointAt(QStringLiteral("left_foot"), {0.08, 0.04}));
        QCOMPARE(stance.status, StopReason::Unreachable);
        QVERIFY(std::abs(stance.residual - 0.05) <= 1e-12);
        QVERIFY(std::abs(stance.unreachableBy - 0.05) <= 1e-12);
        QVERIFY(stance.iterations <= 1);  // no pose can do better: the search stops at once
    }

    void aProvenGoalIsSearchedBrieflyForItsBestEffort()
    {
        // Two goals, one out of reach: the best effort (the tip as close as it gets while the angle holds) is
        // searched for, but briefly: no restart, and no more than 50 iterations even with stalls turned off.
        const auto m = chain({0.3, 0.2}, {{-180, 180}, {-150, 150}});
        IkSettings s;
        s.pso.stallIterations = 0;
        IkGoal g = pointAt(QStringLiteral("tip"), {1.0, 0.0});
        g.angles.push_back({QStringLiteral("j1_abs"), 30 * kDeg});
        const IkResult r = IkSolver(m, s).solve(g);
        QCOMPARE(r.status, StopReason::Unreachable);
        QCOMPARE(r.restarts, 0);
        QVERIFY2(r.iterations <= 50, qPrintable(QString::number(r.iterations)));
        QVERIFY(std::abs(r.unreachableBy - 0.5) <= 1e-12);
        QVERIFY(r.residual >= 0.5);
    }

    void aGaitFileKeepsTheUnreachableStatus()
    {
        // Gait files store each frame's status by name: the new one reads back as itself. (The report is
        // recomputed after the edit, since a reader refuses a report its frames contradict.)
        Project p = defaultProject();
        p.gait.steps = 1;
        GaitOutcome o = generateGait(p.robot, p.gait);
        QVERIFY(o.gait);
        o.gait->frames[3].status = StopReason::Unreachable;
        evaluateFrames(o.gait->robot, o.gait->parameters, o.gait->frames, o.gait->quality);
        QCOMPARE(o.gait->quality.framesNotConverged, 1);
        const QByteArray json = QJsonDocument(gaitToJson(*o.gait)).toJson();
        QVERIFY(json.contains("\"unreachable\""));
        const GaitLoad back = parseGaitJson(json, QStringLiteral("walk.json"));
        QVERIFY2(back.gait, qPrintable(back.error));
        QCOMPARE(back.gait->frames[3].status, StopReason::Unreachable);
        QCOMPARE(back.gait->frames[4].status, StopReason::Converged);
    }

    void aSwarmBesideAKnownMinimumStallsInsteadOfCreeping()
    {
        // docs/gait-file.md's flagged walk: with the COM at 0.13 m and a 25 mm lift, 24 frames need the stance
        // ankle past its limit. Every refinement there lands on the same boundary minimum, kept from the swarm;
        // a swarm creeping toward that known minimum is not progress, so each such frame stalls and restarts and
        // ends `stalled` after its restarts, not after the whole 5000-iteration budget (it did, at 125000
        // evaluations a frame, before the swarm was told of the minimum).
        Project p = defaultProject();
        p.gait.steps = 2;
        p.gait.liftHeight = 0.025;
        p.gait.comHeight = 0.13;
        const GaitOutcome o = generateGait(p.robot, p.gait);
        QVERIFY2(o.gait, qPrintable(o.error));
        const IkSettings& s = p.gait.ik;
        const int bound = (s.pso.restarts + 1) * s.pso.stallIterations * 4;  // generous; the budget is 5000
        int flagged = 0;
        for (const GaitFrame& f : o.gait->frames) {
            if (f.status == StopReason::Converged)
                continue;
            ++flagged;
            QVERIFY2(f.status == StopReason::Stalled && f.iterations <= bound,
                     qPrintable(QStringLiteral("t = %1 s: %2 after %3 iterations")
                                    .arg(f.time)
                                    .arg(nameOf(f.status))
                                    .arg(f.iterations)));
        }
        QCOMPARE(flagged, 24);
        QVERIFY2(o.gait->quality.evaluations < 400000, qPrintable(QString::number(o.gait->quality.evaluations)));
        // The best effort is no worse for it: the largest COM error is the boundary's, 3.16 mm.
        QVERIFY(std::abs(o.gait->quality.maxComError - 0.00316) < 0.00005);
    }

    void setLimitsChangesWhatIsProven()
    {
        // The same target: reachable with the model's limits, proven out of reach once the elbow is held straight.
        const auto m = chain({0.3, 0.2}, {{-180, 180}, {-150, 150}});
        IkSolver solver(m, IkSettings{});
        const Eigen::Vector2d t = test::twoLinkTip(0.3, 0.2, 0.3, -1.0);
        QVERIFY(solver.solve(pointAt(QStringLiteral("tip"), t)).converged());
        Eigen::VectorXd lo = m->lowerLimits(), hi = m->upperLimits();
        lo[1] = hi[1] = 0.0;
        QVERIFY(solver.setLimits(lo, hi).isEmpty());
        const IkResult r = solver.solve(pointAt(QStringLiteral("tip"), t));
        QCOMPARE(r.status, StopReason::Unreachable);
        QVERIFY(std::abs(r.residual - (0.5 - t.norm())) <= 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestReach)
#include "tst_reach.moc"
