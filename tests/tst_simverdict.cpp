// The simulation's verdict (core/sim/simverdict.h): every check made to fail on purpose by a gait or a robot built
// for it, the findings of issue 16 as regressions (a centre of mass far off its segment, a walk that goes
// backwards, servos that cannot move, the loads of a fall while settling), and the servos' mechanical work against
// the potential energy a slow rise needs.

#include "gait/gaitgenerator.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "sim/simfile.h"
#include "sim/simrobot.h"
#include "sim/simulator.h"
#include "sim/simverdict.h"
#include "sim/simworld.h"
#include "support/simwalks.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

using namespace gs;
using namespace gs::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const SimCheck& check(const SimReport& r, const char* name)
{
    for (const SimCheck& c : r.checks)
        if (c.name == QLatin1String(name))
            return c;
    qFatal("no check %s", name);
}

QStringList failed(const SimReport& r)
{
    QStringList out;
    for (const SimCheck& c : r.checks)
        if (!c.met)
            out << c.name;
    return out;
}

/// The default robot file with one field replaced (a JSON path of object keys; a trailing [i] picks an element).
QByteArray robotWith(const QStringList& path, const QJsonValue& value)
{
    const std::function<QJsonValue(QJsonValue, int)> set = [&](QJsonValue at, int k) -> QJsonValue {
        if (k == path.size())
            return value;
        QString key = path[k];
        int index = -1;
        if (const qsizetype b = key.indexOf(u'['); b >= 0) {
            index = key.mid(b + 1, key.size() - b - 2).toInt();
            key = key.left(b);
        }
        QJsonObject o = at.toObject();
        if (index < 0) {
            o[key] = set(o.value(key), k + 1);
        } else {
            QJsonArray a = o.value(key).toArray();
            a[index] = set(a[index], k + 1);
            o[key] = a;
        }
        return o;
    };
    return QJsonDocument(set(robotToJson(defaultRobot()), 0).toObject()).toJson();
}

}  // namespace

class TestSimVerdict : public QObject {
    Q_OBJECT
private Q_SLOTS:
    /// The built-in walk: six checks, in the documented order, every one met with its default limit.
    void builtInWalkMeetsEveryCheck()
    {
        const SimReport r = simulate(builtInWalk()).report;
        QStringList names;
        for (const SimCheck& c : r.checks)
            names << c.name;
        QCOMPARE(names, (QStringList{"upright", "distance", "tracking", "stall_torque", "feet_down", "no_fall"}));
        QVERIFY2(r.ok(), qPrintable(failed(r).join(u',')));
        const SimVerdictSettings v;
        QCOMPARE(check(r, "distance").limit, v.minDistanceShare);
        QVERIFY(check(r, "distance").value > 0.9 && check(r, "distance").value < 1.1);
        QCOMPARE(check(r, "upright").unit, QStringLiteral("deg"));
        QVERIFY(std::abs(check(r, "upright").limit - 20.0) < 1e-9);
        QVERIFY(check(r, "tracking").value > 1.0 && check(r, "tracking").value < 15.0);  // the servos' lag, ~5 deg
        const QJsonArray json = simReportToJson(r).value(QLatin1String("checks")).toArray();
        QCOMPARE(json.size(), 6);
        QCOMPARE(json[1].toObject().value(QLatin1String("name")).toString(), QStringLiteral("distance"));
        QCOMPARE(json[1].toObject().value(QLatin1String("limit")).toDouble(), 0.8);
        QVERIFY(json[1].toObject().value(QLatin1String("met")).toBool());
    }

    /// The checks of a report made by hand: each value, limit and verdict follows from the numbers.
    void checksOfAHandMadeReport()
    {
        SimReport r;
        r.duration = 4.0;
        r.distance = 0.05;
        r.plannedWalkDistance = 0.1;  // half the plan: below 0.8
        r.endTorsoPitch = -25.0 * kDeg;
        r.feet[1].offWhilePlannedDown = 0.2;
        SimJointReport j;
        j.servo.joint = QStringLiteral("left_knee");
        j.servo.stallTorque = 2.0;
        j.maxTorque = 1.0;
        j.maxError = 3.0 * kDeg;
        r.joints = {j};
        std::vector<SimCheck> c = simChecks(r, SimVerdictSettings{});
        QCOMPARE(c[0].value, 25.0);
        QVERIFY(!c[0].met);
        QCOMPARE(c[1].value, 0.5);
        QVERIFY(!c[1].met);
        QVERIFY(std::abs(c[2].value - 3.0) < 1e-12 && c[2].met);
        QCOMPARE(c[3].value, 0.5);
        QVERIFY(c[3].met);
        QCOMPARE(c[4].value, 0.2);
        QVERIFY(!c[4].met && c[4].detail.contains(QLatin1String("right")));
        QVERIFY(c[5].met && c[5].value == 4.0 && c[5].limit == 4.0);
        r.joints[0].saturatedTime = 0.001;  // at its stall torque once: counts as 1, never below a limit of 1
        r.fell = true;
        r.fallTime = 1.5;
        c = simChecks(r, SimVerdictSettings{});
        QCOMPARE(c[3].value, 1.0);
        QVERIFY(!c[3].met);
        QVERIFY(!c[5].met && c[5].value == 1.5);
        r.checks = c;
        QVERIFY(!r.ok());
        QVERIFY(!SimReport{}.ok());  // no verdict, no ok
    }

    /// Finding 1: a centre of mass far off its segment (inside the old documented range) is refused when the file
    /// is read, naming the field and the value; before, Box2D aborted on m_I > 0.
    void comOffItsSegmentIsRefused_data()
    {
        QTest::addColumn<QStringList>("path");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("message");
        QTest::addRow("thigh.com 100") << QStringList{"thigh", "com"} << QJsonValue(100)
                                       << "thigh.com = 100: must lie in [-10, 10] m";
        QTest::addRow("thigh.com -100") << QStringList{"thigh", "com"} << QJsonValue(-100) << "thigh.com = -100:";
        QTest::addRow("thigh.com 70") << QStringList{"thigh", "com"} << QJsonValue(70) << "thigh.com = 70:";
        QTest::addRow("thigh.com 0.2") << QStringList{"thigh", "com"} << QJsonValue(0.2)
                                       << "thigh.com = 0.2: must lie within the segment's length plus half of it "
                                          "beyond either end: [-0.0375, 0.1125] m";
        QTest::addRow("shank.com 100") << QStringList{"shank", "com"} << QJsonValue(100) << "shank.com = 100:";
        QTest::addRow("shank.com -100") << QStringList{"shank", "com"} << QJsonValue(-100) << "shank.com = -100:";
        QTest::addRow("torso.com 3") << QStringList{"torso", "com"} << QJsonValue(3)
                                     << "torso.com = 3: must lie within the segment's length plus half of it "
                                        "beyond either end: [-0.06, 0.18] m";
        QTest::addRow("foot.com [-100, -100]")
            << QStringList{"foot", "com"} << QJsonValue(QJsonArray{-100, -100}) << "foot.com[0] = -100:";
        QTest::addRow("foot.com up -100")
            << QStringList{"foot", "com"} << QJsonValue(QJsonArray{0.01, -100}) << "foot.com[1] = -100:";
        QTest::addRow("max_speed 1e-6") << QStringList{"calibration[0]", "max_speed_deg_s"} << QJsonValue(1e-6)
                                        << "calibration[0].max_speed_deg_s = 1e-06: must lie in [1, 3600] deg/s";
        QTest::addRow("max_speed 10000") << QStringList{"calibration[0]", "max_speed_deg_s"} << QJsonValue(10000)
                                         << "calibration[0].max_speed_deg_s = 10000:";
        QTest::addRow("massless shank") << QStringList{"shank", "mass"} << QJsonValue(0)
                                        << "shank.mass = 0: a biped's body must weigh at least 0.001 kg";
    }
    void comOffItsSegmentIsRefused()
    {
        QFETCH(QStringList, path);
        QFETCH(QJsonValue, value);
        QFETCH(QString, message);
        const RobotLoad l = parseRobot(robotWith(path, value), QStringLiteral("hostile.json"));
        QVERIFY(!l.robot);
        QVERIFY2(l.error.contains(QStringLiteral("hostile.json: ") + message), qPrintable(l.error));
    }

    /// Finding 1 at the engine: a body whose centre of mass is 100 m from its origin (a rod of 7.5 cm, its own
    /// inertia 3.75e-5 kg m^2, 8e-9 of m |c|^2: below float's resolution of the inertia about the origin). Built
    /// without an abort, and as a pendulum hung from its origin it swings with T = 2 pi sqrt((I + m d^2) / (m g d)),
    /// the parallel-axis inertia about the pivot. A mass or inertia float cannot hold is refused before Box2D.
    void massDataFarFromTheOriginIsKept()
    {
        const double m = 0.08, L = 0.075, icom = m * L * L / 12.0, g = 9.81;
        for (const double d : {100.0, 1.0}) {
            SimWorld w(10.0, g, 0.0005, 8, 3);
            SimWorld::BodySpec spec;
            spec.position = {0.0, 200.0};
            spec.angle = -std::numbers::pi / 2 + 2.0 * kDeg;  // 2 degrees off hanging straight down
            spec.mass = m;
            spec.com = {d, 0.0};
            spec.inertia = icom;
            QVERIFY(SimWorld::representable(spec, 10.0));
            const int body = w.addBody(spec);
            QVERIFY((w.centreOfMass(body) - w.worldPoint(body, spec.com)).norm() < 1e-6 * d);
            QVERIFY((w.position(body) - spec.position).norm() < 1e-6 * d);
            w.addRevolute(-1, body, spec.position, 0.0, 0.0, 0.0, false);
            const double expected = 2.0 * std::numbers::pi * std::sqrt((icom + m * d * d) / (m * g * d));
            double prev = 2.0 * kDeg, first = -1.0, last = -1.0;
            int crossings = 0;
            for (int k = 1; k * 0.0005 <= 3.0 * expected; ++k) {
                w.step();
                const double a = w.angle(body) + std::numbers::pi / 2;
                if (prev < 0.0 && a >= 0.0) {
                    last = (k - 1 + prev / (prev - a)) * 0.0005;
                    first = first < 0.0 ? last : first;
                    ++crossings;
                }
                prev = a;
            }
            QVERIFY(crossings >= 2);
            const double period = (last - first) / (crossings - 1);
            QVERIFY2(std::abs(period - expected) < 0.01 * expected,
                     qPrintable(QStringLiteral("d %1 m: period %2 s, expected %3 s").arg(d).arg(period).arg(expected)));
        }
        SimWorld::BodySpec tiny;
        tiny.mass = 0.08;
        tiny.inertia = 1e-50;  // 0 in float
        QVERIFY(!SimWorld::representable(tiny, 10.0));
        SimWorld w(10.0, 9.81, 0.0005, 8, 3);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, w.addBody(tiny));
    }

    /// Every centre of mass the file takes, from half a segment behind its proximal joint to half beyond its far
    /// end, simulates (a short walk) with the mass data Box2D needs; none aborts.
    void everyComThatLoadsSimulates_data()
    {
        QTest::addColumn<QStringList>("path");
        QTest::addColumn<double>("length");
        const RobotDescription d = defaultRobot();
        QTest::addRow("torso") << QStringList{"torso", "com"} << d.biped.torso.length;
        QTest::addRow("thigh") << QStringList{"thigh", "com"} << d.biped.thigh.length;
        QTest::addRow("shank") << QStringList{"shank", "com"} << d.biped.shank.length;
    }
    void everyComThatLoadsSimulates()
    {
        QFETCH(QStringList, path);
        QFETCH(double, length);
        Gait g = builtInWalk();
        g.frames.resize(60);  // 0.6 s of the walk
        for (int k = 0; k <= 8; ++k) {
            const double com = (-0.5 + 0.25 * k) * length;
            const RobotLoad l = parseRobot(robotWith(path, com), QStringLiteral("edge.json"));
            QVERIFY2(l.robot, qPrintable(l.error));
            g.robot = *l.robot;
            SimSettings s;
            s.settleTime = 0.1;
            const SimOutcome o = simulateGait(g, s);
            QVERIFY2(o.result, qPrintable(o.error));
            QCOMPARE(o.result->report.checks.size(), size_t(6));
            for (int b = 0; b < SimRobot::BodyCount; ++b) {
                const SimRobot::BodyMass m = SimRobot::bodyMass(g.robot.biped, SimRobot::Body(b));
                QVERIFY(m.inertia > 0.0);  // about the centre of mass: what the engine is given
            }
        }
        const RobotLoad beyond = parseRobot(robotWith(path, 1.51 * length), QStringLiteral("edge.json"));
        QVERIFY(!beyond.robot);
    }

    /// Finding 2 and the "distance" check: a gait whose plan goes forward while its angles walk backwards (a
    /// backward walk with its footprints mirrored forward) is not ok, and distance is the check that fails.
    void walkingBackwardsFailsDistance()
    {
        Gait g = projectWalk(-0.04);
        for (GaitFrame& f : g.frames)
            f.stanceX = -f.stanceX;
        const SimReport r = simulate(g).report;
        QVERIFY2(r.distance < -0.05, qPrintable(QString::number(r.distance)));
        QVERIFY(r.plannedWalkDistance > 0.05);
        QVERIFY(!r.ok());
        QVERIFY(!check(r, "distance").met);
        QVERIFY(check(r, "distance").value < 0.0);
    }

    /// Finding 2 and "tracking": servos at the slowest the file takes (1 deg/s) cannot follow the walk: not ok.
    void servosThatCannotMoveFailTracking()
    {
        Gait g = builtInWalk();
        for (ServoCalibration& c : g.robot.calibration)
            c.maxSpeed = 1.0 * kDeg;
        const SimReport r = simulate(g).report;
        QVERIFY(!r.ok());
        QVERIFY2(!check(r, "tracking").met, qPrintable(check(r, "tracking").detail));
        QVERIFY2(!check(r, "distance").met || r.fell, qPrintable(check(r, "distance").detail));
    }

    /// "no_fall" and "upright": straight legs leaning 45 degrees on the ankles fall while settling; the servos'
    /// loads until the fall are reported (finding 3: they were all 0).
    void fallAtTheStartFailsNoFallAndUpright()
    {
        const SimReport r = simulate(holdPose(defaultRobot(), pose(0.0, 0.0, 45.0 * kDeg), 1.0)).report;
        QVERIFY(r.fell);
        QVERIFY2(r.fallTime < 0.0, qPrintable(QString::number(r.fallTime)));  // while settling
        QVERIFY(!check(r, "no_fall").met);
        QVERIFY(check(r, "no_fall").value < 0.0);
        QVERIFY2(!check(r, "upright").met, qPrintable(check(r, "upright").detail));
        double most = 0.0;
        for (const SimJointReport& j : r.joints)
            most = std::max(most, j.maxTorque);
        QVERIFY2(most > 0.05, qPrintable(QString::number(most)));  // the ankles hold the lean until it tips
        QVERIFY(check(r, "stall_torque").value > 0.0);
    }

    /// Finding 3: the fastest servos the file takes, held in the built-in walk's first pose: whatever happens while
    /// settling, the torques of the settle are counted.
    void settleTorquesAreCounted()
    {
        Gait g = holdPose(defaultRobot(), builtInWalk().frames.front().angles, 0.2);
        for (ServoCalibration& c : g.robot.calibration)
            c.maxSpeed = 3600.0 * kDeg;
        SimSettings s;
        s.settleTime = 1.0;
        const SimReport r = simulate(g, s).report;
        // The knees hold the crouched robot up: about half its weight times the knee's lever each.
        QVERIFY2(r.joints[1].maxTorque > 0.1 && r.joints[4].maxTorque > 0.1,
                 qPrintable(QString::number(r.joints[1].maxTorque)));
        QVERIFY(r.joints[1].maxTorqueTime < 0.0);  // the settle's, not a walk frame's
    }

    /// "stall_torque": 2 kg on the torso of a robot with 0.2 N m servos.
    void overloadFailsStallTorque()
    {
        RobotDescription robot = defaultRobot();
        robot.biped.pointMasses = {{QStringLiteral("sandbag"), QStringLiteral("torso_top"), 2.0}};
        for (ServoCalibration& c : robot.calibration)
            c.stallTorque = 0.2;
        const SimReport r = simulate(holdPose(robot, pose(0.35, -0.7, 0.35), 1.0)).report;
        QVERIFY(!check(r, "stall_torque").met);
        QVERIFY(check(r, "stall_torque").value >= 1.0);
        QVERIFY2(check(r, "stall_torque").detail.contains(QLatin1String("s at its stall torque")),
                 qPrintable(check(r, "stall_torque").detail));
    }

    /// "feet_down": the built-in walk with every frame marked double support: each swing foot is in the air while
    /// the plan has it down.
    void liftedFootFailsFeetDown()
    {
        Gait g = builtInWalk();
        for (GaitFrame& f : g.frames)
            f.phase = GaitPhase::DoubleSupport;
        const SimReport r = simulate(g).report;
        QVERIFY2(!check(r, "feet_down").met, qPrintable(check(r, "feet_down").detail));
        QVERIFY(check(r, "feet_down").value > 0.3);  // two swings of ~0.6 s each per foot
        QVERIFY(!r.ok());
    }

    /// The limits come from SimSettings::verdict and are validated like every sim setting.
    void limitsAreSettingsAndValidated()
    {
        SimSettings s;
        s.verdict.minDistanceShare = 1.5;  // more than the walk goes
        const SimReport r = simulate(builtInWalk(), s).report;
        QCOMPARE(failed(r), QStringList{QStringLiteral("distance")});
        s.verdict.maxTorqueShare = 2.0;
        QCOMPARE(s.validate(), QStringLiteral("sim.verdict.torque_share = 2: must lie in (0, 1]"));
        s = SimSettings{};
        s.verdict.maxEndTorsoPitch = 100.0 * kDeg;
        QCOMPARE(s.validate(), QStringLiteral("sim.verdict.upright_deg = 100: must lie in [0, 90] degrees"));
        QVERIFY(!simulateGait(builtInWalk(), s).result);
    }

    /// The servos' mechanical work: a slow rise from a deep crouch to a shallow one (2 s, double support) lifts
    /// the robot's COM by dh, which takes M g dh of work; with both legs in one loop through the floor the servos
    /// also work against each other a little, so the sum of |tau w| dt is M g dh and a little more.
    void workOfASlowRiseIsThePotentialEnergy()
    {
        const RobotDescription robot = defaultRobot();
        const Eigen::VectorXd low = pose(0.45, -0.9, 0.45), high = pose(0.15, -0.3, 0.15);
        Gait g;
        g.robot = robot;
        for (int i = 0; i <= 300; ++i) {  // 0.5 s held low, 2 s rising, 0.5 s held high
            GaitFrame f;
            f.time = i / 100.0;
            const double u = std::clamp((f.time - 0.5) / 2.0, 0.0, 1.0);
            const double s = u * u * (3.0 - 2.0 * u);  // smooth start and stop
            f.angles = low + s * (high - low);
            g.frames.push_back(f);
        }
        const BipedModel model(robot.biped, Side::Left);
        const double dh = model.pose(high).com().y() - model.pose(low).com().y();
        double mass = 0.0;
        for (int b = 0; b < SimRobot::BodyCount; ++b)
            mass += SimRobot::bodyMass(robot.biped, SimRobot::Body(b)).mass;
        const double expected = mass * 9.81 * dh;
        const SimReport r = simulate(g).report;
        QVERIFY(!r.fell);
        double work = 0.0;
        for (const SimJointReport& j : r.joints)
            work += j.work;
        QVERIFY2(work > 0.97 * expected && work < 1.25 * expected,
                 qPrintable(QStringLiteral("work %1 J, M g dh %2 J").arg(work).arg(expected)));
        // Holding still does no work: the same robot held low for 1 s.
        const SimReport still = simulate(holdPose(robot, low, 1.0)).report;
        double held = 0.0;
        for (const SimJointReport& j : still.joints)
            held += j.work;
        QVERIFY2(held < 0.01 * expected, qPrintable(QString::number(held)));
        QVERIFY(simReportToJson(r)
                    .value(QLatin1String("joints"))
                    .toArray()[1]
                    .toObject()
                    .contains(QLatin1String("work_j")));
    }
};

QTEST_GUILESS_MAIN(TestSimVerdict)
#include "tst_simverdict.moc"
