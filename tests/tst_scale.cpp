// Scale invariance: a robot and the same robot scaled by k, given targets and the tolerance scaled by k, are solved
// alike: the same iterations, evaluations and refinements, the same angles. With k a power of two every length is
// scaled exactly (only the exponent changes), so any absolute length left in the solver would show as a difference:
// every count must be identical and the angles equal to an ulp (1e-15 rad; the biped's differ by 1.4e-17 on two
// solves of a hundred, the chains' not at all). With k = 0.1 or 10 the scaled lengths are rounded, so a comparison
// between two nearly equal particles could flip in its last bit and fork the swarm's path: the counts may differ on
// a few solves (at most 5%), and the angles must still agree to 1e-9 rad.

#include "ik/iksolver.h"
#include "io/robotfile.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/chainmodel.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace gs;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

ChainDescription chain(const std::vector<double>& lengths, const std::vector<std::pair<double, double>>& limitsDeg,
                       double k)
{
    ChainDescription c;
    c.base = Eigen::Vector2d(0.05, -0.02) * k;
    for (size_t i = 0; i < lengths.size(); ++i)
        c.links.push_back({lengths[i] * k,
                           0.1,
                           0.4 * lengths[i] * k,
                           {QStringLiteral("j%1").arg(i), limitsDeg[i].first * kDeg, limitsDeg[i].second * kDeg}});
    c.pointMasses.push_back({QStringLiteral("servo"), QStringLiteral("j1"), 0.05});
    return c;
}

BipedDescription scaledBiped(double k)
{
    BipedDescription b = defaultRobot().biped;
    for (Segment* s : {&b.torso, &b.thigh, &b.shank}) {
        s->length *= k;
        s->comOffset *= k;
    }
    b.foot.ankleHeight *= k;
    b.foot.heel *= k;
    b.foot.toe *= k;
    b.foot.com *= k;
    return b;
}

/// Seeded targets: FK of joint vectors uniform inside the limits (reachable), on the unscaled model.
std::vector<Eigen::VectorXd> poses(const KinematicModel& m, int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Eigen::VectorXd> out;
    const Eigen::VectorXd lo = m.lowerLimits(), hi = m.upperLimits();
    for (int i = 0; i < count; ++i) {
        Eigen::VectorXd q(m.dof());
        for (int j = 0; j < m.dof(); ++j)
            q[j] = lo[j] + u(rng) * (hi[j] - lo[j]);
        out.push_back(q);
    }
    return out;
}

/// The goal at k = 1 (targets from `q`), scaled by k: targets times k, point weights times 1/k^2 when `scaleWeights`.
IkGoal goalFor(const KinematicModel& unit, const Eigen::VectorXd& q, const QStringList& points,
               const QStringList& angles, double k, bool scaleWeights)
{
    const KinematicModel::Pose p = unit.pose(q);
    IkGoal g;
    for (const QString& name : points)
        g.points.push_back({name, p.point(unit, name) * k, scaleWeights ? 1.0 / (k * k) : 1.0});
    for (const QString& name : angles)
        g.angles.push_back({name, p.angles[size_t(unit.angleIndex(name))], 0.01});
    return g;
}

struct Totals {
    int solves = 0, sameCounts = 0, converged = 0;
    double worstAngle = 0.0;  ///< rad, largest joint difference against k = 1
};

/// Solves every goal on `unit` (k = 1) and on `scaled` (k), seed by seed, and compares them.
Totals compare(std::shared_ptr<const KinematicModel> unit, std::shared_ptr<const KinematicModel> scaled, double k,
               const QStringList& points, const QStringList& angles, bool scaleWeights, IkSettings s, int count,
               bool exact)
{
    IkSolver a(unit, s);
    s.tolerance *= k;
    IkSolver b(scaled, s);
    Totals t;
    int i = 0;
    for (const Eigen::VectorXd& q : poses(*unit, count, 42)) {
        a.setSeed(std::uint64_t(100 + i));
        b.setSeed(std::uint64_t(100 + i));
        ++i;
        const IkResult ra = a.solve(goalFor(*unit, q, points, angles, 1.0, false));
        const IkResult rb = b.solve(goalFor(*unit, q, points, angles, k, scaleWeights));
        ++t.solves;
        t.converged += ra.converged() && rb.converged();
        const bool same = ra.iterations == rb.iterations && ra.evaluations == rb.evaluations &&
                          ra.refinements == rb.refinements && ra.status == rb.status;
        t.sameCounts += same;
        t.worstAngle = std::max(t.worstAngle, (ra.angles - rb.angles).cwiseAbs().maxCoeff());
        if (exact && !same)
            qWarning("solve %d: %d/%d iterations, %lld/%lld evaluations", i, ra.iterations, rb.iterations,
                     ra.evaluations, rb.evaluations);
        // Converged on one scale means converged on the other, with the residual scaled (tolerance * k).
        if (ra.converged() != rb.converged())
            qWarning("solve %d: %s at k = 1, %s at k = %g", i, qPrintable(nameOf(ra.status)),
                     qPrintable(nameOf(rb.status)), k);
    }
    return t;
}
/// Every solve converged; with `exact`, the same counts and angles to 1e-15 rad; otherwise the same counts for
/// at least 95% of them and angles to 1e-9 rad (floating-point order may differ at other scales).
void checkAlike(const Totals& t, int count, bool exact)
{
    QCOMPARE(t.converged, count);
    if (exact) {
        QCOMPARE(t.sameCounts, count);
        QVERIFY2(t.worstAngle <= 1e-15, qPrintable(QString::number(t.worstAngle)));
    } else {
        QVERIFY2(t.sameCounts >= count * 95 / 100, qPrintable(QString::number(t.sameCounts)));
        QVERIFY2(t.worstAngle <= 1e-9, qPrintable(QString::number(t.worstAngle)));
    }
}

}  // namespace

class TestScale : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void lengthScales()
    {
        QCOMPARE(ChainModel(chain({0.3, 0.2}, {{-90, 90}, {-90, 90}}, 1.0)).lengthScale(), 0.5);
        const BipedDescription b = defaultRobot().biped;
        QCOMPARE(BipedModel(b, Side::Left).lengthScale(), b.thigh.length + b.shank.length + b.foot.ankleHeight);
        QCOMPARE(BipedModel(scaledBiped(8.0), Side::Right).lengthScale(),
                 8.0 * BipedModel(b, Side::Left).lengthScale());
    }

    void scaledChainsSolveAlike_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<int>("links");
        QTest::addColumn<bool>("refine");
        QTest::addColumn<bool>("exact");
        for (const double k : {0.125, 8.0, 1024.0})
            for (const int links : {2, 3})
                QTest::addRow("%d links, k = %g (power of 2)", links, k) << k << links << true << true;
        for (const double k : {0.1, 10.0})
            for (const int links : {2, 3})
                QTest::addRow("%d links, k = %g", links, k) << k << links << true << false;
        QTest::addRow("pure swarm, k = 8") << 8.0 << 2 << false << true;
        QTest::addRow("pure swarm, k = 0.1") << 0.1 << 2 << false << false;
    }
    void scaledChainsSolveAlike()
    {
        QFETCH(double, k);
        QFETCH(int, links);
        QFETCH(bool, refine);
        QFETCH(bool, exact);
        const std::vector<double> lengths = links == 2 ? std::vector<double>{0.3, 0.2} : std::vector{0.3, 0.25, 0.15};
        const std::vector<std::pair<double, double>> limits = {{-90, 135}, {-150, 0}, {-90, 90}};
        const auto unit = std::make_shared<ChainModel>(chain(lengths, limits, 1.0));
        const auto scaled = std::make_shared<ChainModel>(chain(lengths, limits, k));
        IkSettings s;
        s.refine = refine;
        const int count = refine ? 200 : 12;
        const Totals t = compare(unit, scaled, k, {QStringLiteral("tip")}, {}, false, s, count, exact);
        checkAlike(t, count, exact);
    }

    void scaledBipedsSolveAlike_data()
    {
        QTest::addColumn<double>("k");
        QTest::addColumn<bool>("exact");
        QTest::addRow("k = 0.25") << 0.25 << true;
        QTest::addRow("k = 8") << 8.0 << true;
        QTest::addRow("k = 0.1") << 0.1 << false;
        QTest::addRow("k = 10") << 10.0 << false;
    }
    void scaledBipedsSolveAlike()
    {
        // The gait's goal without its angles: swing foot and COM (weights 1), on a biped rooted at (0.02 k, 0).
        QFETCH(double, k);
        QFETCH(bool, exact);
        const auto unit = std::make_shared<BipedModel>(scaledBiped(1.0), Side::Left, Eigen::Vector2d(0.02, 0.0));
        const auto scaled = std::make_shared<BipedModel>(scaledBiped(k), Side::Left, Eigen::Vector2d(0.02 * k, 0.0));
        const int count = 100;
        const Totals t = compare(unit, scaled, k, {QStringLiteral("swing_foot"), QStringLiteral("com")}, {}, false,
                                 IkSettings{}, count, exact);
        checkAlike(t, count, exact);
    }

    void anglesNeedPointWeightsScaled()
    {
        // A goal that mixes points (m) and angles (rad) weighs them by the caller's weights: the same robot at k
        // times the size solves alike when its point weights are divided by k^2 (the documented rule), so that each
        // point's term of the fitness stays the same number.
        const double k = 4.0;
        const auto unit = std::make_shared<BipedModel>(scaledBiped(1.0), Side::Right, Eigen::Vector2d::Zero());
        const auto scaled = std::make_shared<BipedModel>(scaledBiped(k), Side::Right, Eigen::Vector2d::Zero());
        const int count = 60;
        const QStringList points = {QStringLiteral("swing_foot"), QStringLiteral("com")};
        const QStringList angles = {QStringLiteral("swing_sole"), QStringLiteral("torso_pitch")};
        const Totals t = compare(unit, scaled, k, points, angles, true, IkSettings{}, count, true);
        QCOMPARE(t.converged, count);
        QCOMPARE(t.sameCounts, count);
        QVERIFY2(t.worstAngle <= 1e-15, qPrintable(QString::number(t.worstAngle)));
    }
};

QTEST_GUILESS_MAIN(TestScale)
#include "tst_scale.moc"
