// MuJoCo's sagittal world (sim.engine = mujoco) against Box2D's planar one on the physics suites' walks, and against
// independent truths: a body at rest on the floor carries its weight, a compound pendulum's period, a dropped box's
// fall time. Each walk prints its figures in both engines side by side (docs/simulation.md#mujoco-against-box2d).

#include "io/projectfile.h"
#include "io/robotfile.h"
#include "sim/servomodel.h"
#include "sim/simfile.h"
#include "sim/simrobot.h"
#include "sim/simulator.h"
#include "sim/simverdict.h"
#include "sim/simworld.h"
#include "support/simwalks.h"

#include <QTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <thread>

using namespace gs;
using namespace gs::test;

namespace {

constexpr double kPiRef = std::numbers::pi;
constexpr double kDeg = kPiRef / 180.0;
constexpr double kG = 9.81;

struct Walk {
    Gait gait;
    SimSettings settings;
};

SimSettings withEngine(SimSettings s, SimEngine e)
{
    s.engine = e;
    return s;
}

QStringList failed(const SimReport& r)
{
    QStringList out;
    for (const SimCheck& c : r.checks)
        if (!c.met)
            out << c.name;
    return out;
}

QString figures(const SimReport& r)
{
    const QString walk = r.fell ? QStringLiteral("FELL %1 at %2 s (%3)")
                                      .arg(fallDirectionName(r.fallDirection))
                                      .arg(r.fallTime, 0, 'f', 3)
                                      .arg(fallReasonName(r.fallReason))
                                : QStringLiteral("walked");
    const QStringList f = failed(r);
    return QStringLiteral("%1; distance %2 m; max pitch %3 deg; end pitch %4 deg; max slip %5 mm; %6")
        .arg(walk)
        .arg(r.distance, 0, 'f', 4)
        .arg(r.maxTorsoPitch / kDeg, 0, 'f', 1)
        .arg(r.endTorsoPitch / kDeg, 0, 'f', 1)
        .arg(r.maxSlip * 1e3, 0, 'f', 2)
        .arg(f.isEmpty() ? QStringLiteral("ok") : QStringLiteral("failed: ") + f.join(QStringLiteral(", ")));
}

/// The walks of tst_sim and tst_simverdict whose verdicts the engines must share.
Walk walkNamed(const QString& name)
{
    Walk w;
    const RobotDescription robot = defaultRobot();
    const Eigen::VectorXd crouch = pose(0.35, -0.7, 0.35);
    if (name == QLatin1String("built-in walk")) {
        w.gait = builtInWalk();
    } else if (name == QLatin1String("crouch held 5 s")) {
        w.gait = holdPose(robot, crouch, 5.0);
    } else if (name == QLatin1String("leaning 45 deg, no settle")) {
        w.gait = holdPose(robot, pose(0.0, 0.0, 45.0 * kDeg), 3.0);
        w.settings.settleTime = 0.0;
    } else if (name == QLatin1String("leaning 45 deg, settling")) {
        w.gait = holdPose(robot, pose(0.0, 0.0, 45.0 * kDeg), 1.0);
    } else if (name == QLatin1String("walking backwards")) {
        w.gait = projectWalk(-0.04);
        for (GaitFrame& f : w.gait.frames)
            f.stanceX = -f.stanceX;
    } else if (name == QLatin1String("1 deg/s servos")) {
        w.gait = builtInWalk();
        for (ServoCalibration& c : w.gait.robot.calibration)
            c.maxSpeed = 1.0 * kDeg;
    } else if (name == QLatin1String("2 kg sandbag, 0.2 N m servos")) {
        RobotDescription heavy = robot;
        heavy.biped.pointMasses = {{QStringLiteral("sandbag"), QStringLiteral("torso_top"), 2.0}};
        w.gait = holdPose(heavy, crouch, 2.0);
        w.settings.servo.stallTorqueOverride.fill(0.2);
    } else if (name == QLatin1String("every frame double support")) {
        w.gait = builtInWalk();
        for (GaitFrame& f : w.gait.frames)
            f.phase = GaitPhase::DoubleSupport;
    } else if (name == QLatin1String("ice, friction 0.02")) {
        w.gait = builtInWalk();
        w.settings.friction = 0.02;
    } else if (name == QLatin1String("0.3 N m servos")) {
        w.gait = builtInWalk();
        w.settings.servo.stallTorqueOverride.fill(0.3);
    } else if (name == QLatin1String("0.5 N m servos")) {
        w.gait = builtInWalk();
        w.settings.servo.stallTorqueOverride.fill(0.5);
    } else if (name == QLatin1String("min distance share 1.5")) {
        w.gait = builtInWalk();
        w.settings.verdict.minDistanceShare = 1.5;
    } else {
        qFatal("no walk %s", qPrintable(name));
    }
    return w;
}

/// Checks a walk's engines may disagree on, and why (docs/simulation.md#mujoco-against-box2d).
QStringList knownDisagreement(const QString& name)
{
    // Servos this slow (D = 86 N m s/rad) hold the robot rigid on both feet: how its weight splits between the soles
    // is statically indeterminate, decided by the contacts' compliance. Box2D's rigid contacts keep both soles
    // loaded; in MuJoCo's soft ones one sole carries under 1% of the weight (off the ground, for the verdict) for
    // about 0.9 s. Both stay up and fail tracking and distance, which is what tst_simverdict asks of this walk.
    if (name == QLatin1String("1 deg/s servos"))
        return {QStringLiteral("feet_down")};
    return {};
}

QStringList without(QStringList checks, const QStringList& drop)
{
    for (const QString& d : drop)
        checks.removeAll(d);
    return checks;
}

/// A box body of `mass` on the floor (or `height` above it), its origin at the middle of its bottom face.
int addBlock(SimWorld& w, double mass, double height, double mu)
{
    SimWorld::BodySpec spec;
    spec.position = {0.0, height};
    spec.mass = mass;
    spec.com = {0.0, 0.02};
    spec.inertia = mass * (0.1 * 0.1 + 0.04 * 0.04) / 12.0;
    const int body = w.addBody(spec);
    w.addBox(body, -0.05, 0.05, 0.0, 0.04, mu);
    return body;
}

Eigen::Vector2d groundForce(const SimWorld& w)
{
    std::array<SimWorld::Contact, 16> contacts;
    const int n = w.groundContacts(contacts);
    Eigen::Vector2d f = Eigen::Vector2d::Zero();
    for (int c = 0; c < std::min(n, int(contacts.size())); ++c)
        f += contacts[size_t(c)].force;
    return f;
}

const char* const kWalks[] = {"built-in walk",
                              "crouch held 5 s",
                              "leaning 45 deg, no settle",
                              "leaning 45 deg, settling",
                              "walking backwards",
                              "1 deg/s servos",
                              "2 kg sandbag, 0.2 N m servos",
                              "every frame double support",
                              "ice, friction 0.02",
                              "0.3 N m servos",
                              "0.5 N m servos",
                              "min distance share 1.5"};

}  // namespace

class TestSimMujoco : public QObject {
    Q_OBJECT
private Q_SLOTS:
    /// Each walk: the same verdict (the same failed checks, a fall in the same direction) in both engines, and
    /// distance and pitch close. Prints both engines' figures.
    void verdictsMatchBox2D_data()
    {
        QTest::addColumn<QString>("name");
        for (const char* n : kWalks)
            QTest::newRow(n) << QString::fromLatin1(n);
    }
    void verdictsMatchBox2D()
    {
        QFETCH(QString, name);
        const Walk w = walkNamed(name);
        const SimResult box2d = simulate(w.gait, withEngine(w.settings, SimEngine::Box2D));
        const SimResult mujoco = simulate(w.gait, withEngine(w.settings, SimEngine::MuJoCo));
        const SimReport &b = box2d.report, &m = mujoco.report;
        for (const SimReport* r : {&b, &m})
            for (const SimCheck& c : r->checks)
                qDebug("  %s %s %g / %g: %s", r == &b ? "box2d " : "mujoco", qPrintable(c.name), c.value, c.limit,
                       qPrintable(c.detail));
        qInfo("%s\n  box2d   %s (%.1f ms)\n  mujoco  %s (%.1f ms)", qPrintable(name), qPrintable(figures(b)), b.wallMs,
              qPrintable(figures(m)), m.wallMs);
        QCOMPARE(m.fell, b.fell);
        QCOMPARE(m.fallDirection, b.fallDirection);
        const QStringList known = knownDisagreement(name);
        QCOMPARE(without(failed(m), known), without(failed(b), known));
        if (!b.fell && known.isEmpty()) {
            QVERIFY2(std::abs(m.distance - b.distance) < 0.005 + 0.05 * std::abs(b.distance),
                     qPrintable(QStringLiteral("%1 m against %2 m").arg(m.distance).arg(b.distance)));
            QVERIFY(std::abs(m.maxTorsoPitch - b.maxTorsoPitch) < 3.0 * kDeg);
        }
    }

    /// A block at rest on the floor: the floor carries exactly its weight, and no sideways force.
    void blockAtRestCarriesItsWeight()
    {
        SimWorld w(SimEngine::MuJoCo, 10.0, kG, 0.0005, 8, 3);
        w.addGround(-5.0, 5.0, 0.8);
        const int block = addBlock(w, 0.75, 0.0, 0.8);
        w.findContacts();
        for (int k = 0; k < 2000; ++k)  // 1 s
            w.step();
        const Eigen::Vector2d f = groundForce(w);
        QVERIFY2(std::abs(f.y() - 0.75 * kG) < 1e-6 * 0.75 * kG,
                 qPrintable(QStringLiteral("%1 N, weight %2 N").arg(f.y(), 0, 'g', 12).arg(0.75 * kG)));
        QVERIFY(std::abs(f.x()) < 1e-9);
        QVERIFY2(std::abs(w.position(block).y()) < 1e-4, qPrintable(QString::number(w.position(block).y())));
        QVERIFY(w.warning().isEmpty());
    }

    /// The robot standing in its crouch: the floor carries M g, M summed by hand from the file's masses.
    void robotStandingCarriesItsWeight()
    {
        const double weight = (0.360 + 2.0 * (0.080 + 0.075 + 0.040)) * kG;
        SimSettings s;
        s.engine = SimEngine::MuJoCo;
        const SimResult r = simulate(holdPose(defaultRobot(), pose(0.35, -0.7, 0.35), 2.0), s);
        QVERIFY(r.report.walked());
        double fy = 0.0;
        int n = 0;
        for (const SimFrame& f : r.frames)
            if (f.time >= 1.0) {
                fy += f.groundForce.y();
                ++n;
                QVERIFY(f.contact[0] && f.contact[1]);
            }
        fy /= n;
        QVERIFY2(std::abs(fy - weight) < 1e-4 * weight,
                 qPrintable(QStringLiteral("%1 N, weight %2 N").arg(fy).arg(weight)));
    }

    /// A block dropped from 0.2 m touches the floor after sqrt(2 h / g) (to a step).
    void droppedBlockFallsInItsTime()
    {
        const double h = 0.2, dt = 0.0005;
        SimWorld w(SimEngine::MuJoCo, 10.0, kG, dt, 8, 3);
        w.addGround(-5.0, 5.0, 0.8);
        const int block = addBlock(w, 0.3, h, 0.8);
        double touch = -1.0;
        for (int k = 1; k * dt < 1.0 && touch < 0.0; ++k) {
            w.step();
            if (w.position(block).y() <= 0.0)
                touch = (k - 1) * dt;  // it crossed during this step
        }
        const double expected = std::sqrt(2.0 * h / kG);
        QVERIFY2(std::abs(touch - expected) <= 2.0 * dt,
                 qPrintable(QStringLiteral("%1 s, free fall %2 s").arg(touch).arg(expected)));
    }

    /// A thigh with a 30 g knee servo hung from its hip swings with the compound pendulum's period.
    void compoundPendulumPeriod()
    {
        BipedDescription d = defaultRobot().biped;
        d.pointMasses = {{QStringLiteral("knee servo"), QStringLiteral("left_knee"), 0.03}};
        const double m = 0.08, L = 0.075, c = 0.03, pm = 0.03, M = m + pm, dCom = (m * c + pm * L) / M;
        const double iPivot = m * L * L / 12.0 + m * c * c + pm * L * L;
        const double expected = 2.0 * kPiRef * std::sqrt(iPivot / (M * kG * dCom));
        const SimRobot::BodyMass bm = SimRobot::bodyMass(d, SimRobot::LeftThigh);
        const double step = 0.0005, theta0 = 2.0 * kDeg;
        SimWorld w(SimEngine::MuJoCo, 10.0, kG, step, 8, 3);
        SimWorld::BodySpec spec;
        spec.position = {0.0, 1.0};
        spec.angle = -kPiRef / 2 + theta0;
        spec.mass = bm.mass;
        spec.com = bm.com;
        spec.inertia = bm.inertia;
        const int body = w.addBody(spec);
        w.addRevolute(-1, body, {0.0, 1.0}, 0.0, 0.0, 0.0, false);
        std::vector<double> crossings;
        double prev = theta0;
        for (int k = 1; k * step <= 6.0; ++k) {
            w.step();
            const double a = w.angle(body) + kPiRef / 2;
            if (prev < 0.0 && a >= 0.0)
                crossings.push_back((k - 1 + prev / (prev - a)) * step);
            prev = a;
        }
        QVERIFY(crossings.size() >= 5);
        const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
        QVERIFY2(std::abs(period - expected) < 1e-3 * expected,
                 qPrintable(QStringLiteral("period %1 s, analytic %2 s").arg(period).arg(expected)));
    }

    /// Coulomb: a block pushed along the floor below mu N stays (within MuJoCo's soft friction's creep), above it
    /// slides with (F - mu N) / m.
    void frictionSlipsAtMuTimesTheLoad_data()
    {
        QTest::addColumn<double>("mu");
        QTest::addColumn<double>("ratio");
        for (double mu : {0.3, 0.8})
            for (double ratio : {0.9, 1.1})
                QTest::addRow("mu %.1f, F = %.2f mu N", mu, ratio) << mu << ratio;
    }
    void frictionSlipsAtMuTimesTheLoad()
    {
        QFETCH(double, mu);
        QFETCH(double, ratio);
        const double m = 0.5, T = 0.5, dt = 0.0005;
        SimWorld w(SimEngine::MuJoCo, 10.0, kG, dt, 8, 3);
        w.addGround(-5.0, 5.0, mu);
        const int block = addBlock(w, m, 0.0, mu);
        for (int k = 0; k < 400; ++k)
            w.step();
        const double x0 = w.position(block).x(), F = ratio * mu * m * kG;
        for (int k = 0; k < int(T / dt); ++k) {
            w.applyForce(block, {F, 0.0}, w.centreOfMass(block));
            w.step();
        }
        const double dx = w.position(block).x() - x0;
        if (ratio < 1.0) {
            QVERIFY2(std::abs(dx) < 1e-4, qPrintable(QStringLiteral("moved %1 m").arg(dx)));
        } else {
            const double expected = 0.5 * (F - mu * m * kG) / m * T * T;
            QVERIFY2(std::abs(dx - expected) < 0.03 * expected,
                     qPrintable(QStringLiteral("slid %1 m, Coulomb %2 m").arg(dx).arg(expected)));
        }
    }

    /// The servo in MuJoCo: a 60 degree step never faster than the max speed nor stronger than the stall torque;
    /// and a 2 N m load back-drives a 1.5 N m servo at exactly its stall torque.
    void servoRespectsSpeedAndTorque_data()
    {
        QTest::addColumn<double>("inertia");
        QTest::addRow("leg-sized load") << 2e-3;
        QTest::addRow("light foot") << 1e-5;
    }
    void servoRespectsSpeedAndTorque()
    {
        QFETCH(double, inertia);
        const double wMax = 300.0 * kDeg, stall = 1.5, dt = 0.0005, target = 60.0 * kDeg;
        SimWorld w(SimEngine::MuJoCo, 10.0, 0.0, dt, 8, 3);
        SimWorld::BodySpec spec;
        spec.mass = 1.0;
        spec.inertia = inertia;
        const int body = w.addBody(spec);
        const int joint = w.addRevolute(-1, body, {0.0, 0.0}, 0.0, -kPiRef, kPiRef, true);
        double fastest = 0.0, strongest = 0.0;
        for (int k = 1; k * dt <= 2.0; ++k) {
            const ServoDrive drive =
                servoDrive(target, 0.0, w.jointAngle(joint), w.jointSpeed(joint), 40.0, false, wMax, stall);
            w.setMotor(joint, drive.speed, drive.maxTorque, stall / wMax);
            w.step();
            fastest = std::max(fastest, std::abs(w.jointSpeed(joint)));
            strongest = std::max(strongest, std::abs(w.motorTorque(joint)));
        }
        QVERIFY2(fastest <= wMax * (1.0 + 1e-5), qPrintable(QStringLiteral("%1 rad/s").arg(fastest)));
        QVERIFY2(strongest <= stall * (1.0 + 1e-9), qPrintable(QStringLiteral("%1 N m").arg(strongest)));
        QVERIFY(std::abs(w.jointAngle(joint) - target) < 0.01 * kDeg);
    }

    /// A 2 N m load back-drives a 1.5 N m servo, which gives exactly its stall torque (as tst_sim's Box2D test).
    void servoUnderTooMuchLoadGivesItsStallTorque()
    {
        const double stall = 1.5, wMax = 300.0 * kDeg, dt = 0.0005;
        SimWorld w(SimEngine::MuJoCo, 10.0, 0.0, dt, 8, 3);
        SimWorld::BodySpec spec;
        spec.mass = 1.0;
        spec.inertia = 2e-3;
        const int body = w.addBody(spec);
        const int joint = w.addRevolute(-1, body, {0.0, 0.0}, 0.0, -kPiRef, kPiRef, true);
        int atStall = 0;
        for (int k = 0; k < 400; ++k) {
            const ServoDrive drive =
                servoDrive(0.0, 0.0, w.jointAngle(joint), w.jointSpeed(joint), 40.0, false, wMax, stall);
            w.setMotor(joint, drive.speed, drive.maxTorque, stall / wMax);
            const Eigen::Vector2d n(-std::sin(w.angle(body)), std::cos(w.angle(body)));
            w.applyForce(body, 20.0 * n, w.worldPoint(body, {0.05, 0.0}));  // 2 N m: a couple about the pivot
            w.applyForce(body, -20.0 * n, w.worldPoint(body, {-0.05, 0.0}));
            w.step();
            QVERIFY(std::abs(w.motorTorque(joint)) <= stall * (1.0 + 1e-9));
            atStall += std::abs(w.motorTorque(joint)) >= stall * (1.0 - 1e-5);
        }
        QVERIFY(w.jointAngle(joint) > 0.1);  // turned by the load
        QVERIFY2(atStall > 300, qPrintable(QString::number(atStall)));
    }

    /// The same gait and settings give the same files bit for bit, and the world refuses nothing it was given.
    void sameGaitGivesIdenticalFiles()
    {
        SimSettings s;
        s.engine = SimEngine::MuJoCo;
        const Gait g = projectWalk(0.03);
        const SimResult a = simulate(g, s), b = simulate(g, s);
        QCOMPARE(simToCsv(a), simToCsv(b));
        QCOMPARE(simSettingsToJson(a.settings).value(QLatin1String("engine")).toString(), QStringLiteral("mujoco"));
    }

    /// MuJoCo's failures are values: a model it refuses is an exception with its message (simulateGait returns it
    /// as an error), a step that goes unstable is the world's warning, and nothing exits the process.
    void mujocoErrorsAreValues()
    {
        SimWorld bad(SimEngine::MuJoCo, 10.0, kG, 0.0005, 8, 3);
        SimWorld::BodySpec spec;
        spec.mass = 1.0;
        spec.inertia = 1e-3;
        const int body = bad.addBody(spec);
        bad.addRevolute(-1, body, {0.0, 0.0}, 0.0, 1.0, -1.0, true);  // a range upside down
        try {
            bad.step();
            QFAIL("MuJoCo took a joint range of [1, -1]");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString::fromUtf8(e.what()).startsWith(QLatin1String("SimWorld: MuJoCo refused the model: ")),
                     e.what());
        }
        SimWorld w(SimEngine::MuJoCo, 10.0, kG, 0.0005, 8, 3);
        w.addGround(-5.0, 5.0, 0.8);
        const int block = addBlock(w, 1.0, 0.0, 0.8);
        w.step();
        QVERIFY(w.warning().isEmpty());
        w.applyForce(block, {std::nan(""), 0.0}, w.centreOfMass(block));
        w.step();
        QVERIFY2(w.warning().contains(QLatin1String("unstable")), qPrintable(w.warning()));
        QVERIFY(w.position(block).allFinite());  // MuJoCo reset its state
    }

    /// The free world (a free joint at the torso, the legs 6 cm apart): the crouch stands on its two feet, and the
    /// built-in walk, which has no lateral balance (no weight shift over the stance foot), falls sideways there
    /// while it walks in the sagittal world.
    void walkWithoutLateralBalanceFallsSidewaysInTheFreeWorld()
    {
        SimSettings s;
        s.engine = SimEngine::MuJoCo;
        s.world = SimWorldKind::Free;
        const SimReport stand = simulate(holdPose(defaultRobot(), pose(0.35, -0.7, 0.35), 2.0), s).report;
        QVERIFY2(!stand.fell, qPrintable(stand.fallPart));
        QVERIFY2(std::abs(stand.maxTorsoRoll) < 1.0 * kDeg, qPrintable(QString::number(stand.maxTorsoRoll / kDeg)));
        const SimReport free = simulate(builtInWalk(), s).report;
        qInfo("free world: %s; max roll %.1f deg", qPrintable(figures(free)), free.maxTorsoRoll / kDeg);
        QVERIFY(free.fell);
        QVERIFY2(free.fallDirection == FallDirection::Left || free.fallDirection == FallDirection::Right,
                 qPrintable(fallDirectionName(free.fallDirection)));
        QVERIFY(std::abs(free.maxTorsoRoll) > 20.0 * kDeg);
        s.world = SimWorldKind::Sagittal;
        const SimReport sagittal = simulate(builtInWalk(), s).report;
        QVERIFY(sagittal.ok());
        QCOMPARE(sagittal.maxTorsoRoll, 0.0);
        s.engine = SimEngine::Box2D;
        s.world = SimWorldKind::Free;
        QCOMPARE(s.validate(),
                 QStringLiteral("sim.world = \"free\": needs sim.engine = \"mujoco\" (Box2D's world is planar)"));
    }

    /// Two MuJoCo simulations at once on two threads give what each gives alone (the models are built one at a time,
    /// MuJoCo's warnings are kept per thread).
    void simulationsOnTwoThreadsMatch()
    {
        const Gait& g = builtInWalk();
        SimSettings one, other;
        one.engine = other.engine = SimEngine::MuJoCo;
        other.friction = 0.3;
        const QByteArray alone[2] = {simToCsv(simulate(g, one)), simToCsv(simulate(g, other))};
        QByteArray together[2];
        {
            std::jthread a([&] { together[0] = simToCsv(simulate(g, one)); });
            std::jthread b([&] { together[1] = simToCsv(simulate(g, other)); });
        }
        QCOMPARE(together[0], alone[0]);
        QCOMPARE(together[1], alone[1]);
    }

    /// sim.engine is a field: named in a refusal, read from its name.
    void engineIsAField()
    {
        SimSettings s;
        QCOMPARE(s.engine, SimEngine::Box2D);
        const Field<SimSettings>* f = findField(simFields(), QStringLiteral("engine"));
        QVERIFY(f);
        f->setFileValue(s, 1);
        QCOMPARE(s.engine, SimEngine::MuJoCo);
        QVERIFY(s.validate().isEmpty());
        f->setFileValue(s, 2);
        QCOMPARE(s.validate(), QStringLiteral("sim.engine = 2: expected one of: box2d, mujoco"));
    }
};

QTEST_GUILESS_MAIN(TestSimMujoco)
#include "tst_simmujoco.moc"
