// The physics check (core/sim) against independent truths: the compound pendulum's period, the weight on the ground,
// Coulomb's friction law, a DC servo's step response, standing and falling, and the built-in walk.

#include "gait/gaitgenerator.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "sim/servomodel.h"
#include "sim/simfile.h"
#include "sim/simrobot.h"
#include "sim/simulator.h"
#include "sim/simworld.h"
#include "support/simwalks.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <cmath>
#include <numbers>
#include <stop_token>
#include <thread>

using namespace gs;
using namespace gs::test;

namespace {

constexpr double kPiRef = std::numbers::pi;
constexpr double kDeg = kPiRef / 180.0;
constexpr double kG = 9.81;

/// The default robot's crouch (the built-in walk starts near it): COM over the ankles.
Eigen::VectorXd crouch() { return pose(0.35, -0.7, 0.35); }

}  // namespace

class TestSim : public QObject {
    Q_OBJECT
private Q_SLOTS:
    /// A thigh with a servo at its knee, hung from its hip: T = 2 pi sqrt(I_pivot / (M g d)), with I_pivot from the
    /// documented shape (a uniform rod, m L^2 / 12 about its centre of mass) and the point mass at the knee.
    void compoundPendulumPeriod_data()
    {
        QTest::addColumn<double>("scale");
        QTest::addColumn<double>("step");
        QTest::addRow("scale 1, 0.5 ms") << 1.0 << 0.0005;
        QTest::addRow("scale 10, 0.5 ms") << 10.0 << 0.0005;
        QTest::addRow("scale 10, 1 ms") << 10.0 << 0.001;
        QTest::addRow("scale 100, 0.5 ms") << 100.0 << 0.0005;
    }
    void compoundPendulumPeriod()
    {
        QFETCH(double, scale);
        QFETCH(double, step);
        BipedDescription d = defaultRobot().biped;
        d.pointMasses = {{QStringLiteral("knee servo"), QStringLiteral("left_knee"), 0.03}};
        // By hand: m = 0.08 kg, L = 0.075 m, c = 0.03 m, and 0.03 kg at L.
        const double m = 0.08, L = 0.075, c = 0.03, pm = 0.03;
        const double M = m + pm, dCom = (m * c + pm * L) / M;
        const double iPivot = m * L * L / 12.0 + m * c * c + pm * L * L;
        const double expected = 2.0 * kPiRef * std::sqrt(iPivot / (M * kG * dCom));
        const SimRobot::BodyMass bm = SimRobot::bodyMass(d, SimRobot::LeftThigh);
        QVERIFY(std::abs(bm.mass - M) < 1e-12);
        QVERIFY(std::abs(bm.com.x() - dCom) < 1e-12 && bm.com.y() == 0.0);
        QVERIFY(std::abs(bm.inertia + M * bm.com.squaredNorm() - iPivot) < 1e-12);

        SimWorld w(scale, kG, step, 8, 3);
        const double theta0 = 2.0 * kDeg;  // small: the finite-amplitude correction, theta0^2 / 16, is 8e-5
        SimWorld::BodySpec spec;
        spec.position = {0.0, 1.0};
        spec.angle = -kPiRef / 2 + theta0;  // the link's x axis points down from the pivot
        spec.mass = bm.mass;
        spec.com = bm.com;
        spec.inertia = bm.inertia;
        const int body = w.addBody(spec);
        w.addRevolute(-1, body, {0.0, 1.0}, 0.0, 0.0, 0.0, false);
        std::vector<double> crossings;  // upward zero crossings of the swing angle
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
        const double error = std::abs(period - expected) / expected;
        QVERIFY2(error < 0.01, qPrintable(QStringLiteral("period %1 s, analytic %2 s").arg(period).arg(expected)));
    }

    /// The robot standing still: the ground carries its weight, M g, M summed by hand from the file's masses.
    void groundReactionIsTheWeight_data()
    {
        QTest::addColumn<double>("scale");
        QTest::addColumn<double>("battery");
        QTest::addRow("scale 10") << 10.0 << 0.0;
        QTest::addRow("scale 5") << 5.0 << 0.0;
        QTest::addRow("scale 20") << 20.0 << 0.0;
        QTest::addRow("with a 0.2 kg battery at the hip") << 10.0 << 0.2;
    }
    void groundReactionIsTheWeight()
    {
        QFETCH(double, scale);
        QFETCH(double, battery);
        RobotDescription robot = defaultRobot();
        if (battery > 0.0)
            robot.biped.pointMasses = {{QStringLiteral("battery"), QStringLiteral("hip"), battery}};
        const double weight = (0.360 + 2.0 * (0.080 + 0.075 + 0.040) + battery) * kG;
        SimSettings s;
        s.lengthScale = scale;
        const SimResult r = simulate(holdPose(robot, crouch(), 2.0), s);
        QVERIFY(r.report.walked());
        double fy = 0.0, fx = 0.0;
        int n = 0;
        for (const SimFrame& f : r.frames)
            if (f.time >= 1.0) {
                fy += f.groundForce.y();
                fx += f.groundForce.x();
                ++n;
                QVERIFY(f.contact[0] && f.contact[1]);
            }
        fy /= n;
        fx /= n;
        QVERIFY2(std::abs(fy - weight) < 0.01 * weight,
                 qPrintable(QStringLiteral("%1 N, weight %2 N").arg(fy).arg(weight)));
        QVERIFY(std::abs(fx) < 0.01 * weight);
    }

    /// The crouch, COM over the feet (checked by forward kinematics), stands 5 s without moving.
    void standingPoseStands()
    {
        const RobotDescription robot = defaultRobot();
        const BipedModel model(robot.biped, Side::Left);
        const Eigen::Vector2d com = model.pose(crouch()).com();
        QVERIFY(com.x() > -robot.biped.foot.heel + 0.02 && com.x() < robot.biped.foot.toe - 0.02);
        const SimResult r = simulate(holdPose(robot, crouch(), 5.0));
        QVERIFY2(!r.report.fell, qPrintable(r.report.fallPart));
        QCOMPARE(r.frames.size(), size_t(501));
        const SimFrame& last = r.frames.back();
        QCOMPARE(last.time, 5.0);
        QVERIFY((last.com - r.frames.front().com).norm() < 0.002);
        QVERIFY(std::abs(last.pose.angles[0]) < 1.0 * kDeg);  // torso pitch
        QVERIFY(r.report.maxSlip < 1e-4);
        QVERIFY(!r.report.overStall());
    }

    /// The same legs, straight, leaning 45 degrees on the ankles: the COM is 2 cm ahead of the toes, and the robot
    /// tips over them. A rigid body tipping about the toe edge (integrated here by hand from the documented shapes)
    /// takes the time it reports, within the servos' give.
    void leaningPoseFallsForward()
    {
        const RobotDescription robot = defaultRobot();
        const Eigen::VectorXd q = pose(0.0, 0.0, 45.0 * kDeg);
        const BipedModel model(robot.biped, Side::Left);
        const auto p = model.pose(q);
        const Eigen::Vector2d com = p.com(), toe = p.point(model, QStringLiteral("left_toe"));
        QVERIFY(com.x() > toe.x() + 0.02);
        SimSettings s;
        s.settleTime = 0.0;  // it would fall while settling
        const SimResult r = simulate(holdPose(robot, q, 3.0), s);
        QVERIFY(r.report.fell);
        QCOMPARE(r.report.fallDirection, FallDirection::Forward);
        QVERIFY(r.report.fallReason != FallReason::None);
        QVERIFY2(r.report.fallTime > 0.05 && r.report.fallTime < 1.2, qPrintable(QString::number(r.report.fallTime)));

        // The rigid estimate: rotation phi about the toe, I_toe phi'' = M g (com - toe) x.
        const BipedDescription& d = robot.biped;
        double M = 0.0, iToe = 0.0;
        const auto rod = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double mass, double c) {
            const Eigen::Vector2d u = (b - a).normalized(), at = a + c * u;
            M += mass;
            iToe += mass * (b - a).squaredNorm() / 12.0 + mass * (at - toe).squaredNorm();
        };
        const auto P = [&](const char* n) { return p.point(model, QLatin1String(n)); };
        rod(P("hip"), P("torso_top"), d.torso.mass, d.torso.comOffset);
        for (const char* side : {"left_", "right_"}) {
            const QString s0 = QLatin1String(side);
            const auto Q = [&](const char* n) { return p.point(model, s0 + QLatin1String(n)); };
            rod(P("hip"), Q("knee"), d.thigh.mass, d.thigh.comOffset);
            rod(Q("knee"), Q("ankle"), d.shank.mass, d.shank.comOffset);
            const double l = d.foot.heel + d.foot.toe, h = d.foot.ankleHeight;
            const Eigen::Vector2d fc = Q("foot") + d.foot.com;
            M += d.foot.mass;
            iToe += d.foot.mass * (l * l + h * h) / 12.0 + d.foot.mass * (fc - toe).squaredNorm();
        }
        const Eigen::Vector2d r0 = com - toe, hip0 = P("hip") - toe;
        double phi = 0.0, w = 0.0, t = 0.0;
        const double h = 1e-5;
        while (true) {  // until the hip is as low as the report's fall height
            const double c = std::cos(phi), sn = std::sin(phi);
            const double hipY = toe.y() + sn * -hip0.x() + c * hip0.y();  // rotated clockwise by phi
            if (hipY < r.report.fallHipHeight || t > 5.0)
                break;
            const double rx = c * r0.x() + sn * r0.y();
            w += h * M * kG * rx / iToe;
            phi += h * w;
            t += h;
        }
        QVERIFY2(std::abs(r.report.fallTime - t) < 0.2 * t,
                 qPrintable(QStringLiteral("simulated %1 s, rigid tipping %2 s").arg(r.report.fallTime).arg(t)));
    }

    /// Coulomb: a loaded foot pushed along the ground stays put below mu N and slides with (F - mu N) / m above.
    void frictionSlipsAtMuTimesTheLoad_data()
    {
        QTest::addColumn<double>("mu");
        QTest::addColumn<double>("ratio");  // F / (mu N)
        for (double mu : {0.3, 0.8, 1.2})
            for (double ratio : {0.9, 0.98, 1.02, 1.1})
                QTest::addRow("mu %.1f, F = %.2f mu N", mu, ratio) << mu << ratio;
    }
    void frictionSlipsAtMuTimesTheLoad()
    {
        QFETCH(double, mu);
        QFETCH(double, ratio);
        const FootSpec f = defaultRobot().biped.foot;
        const double m = 0.5;  // kg: the foot under the robot's load
        SimWorld w(10.0, kG, 0.0005, 8, 3);
        w.addGround(-5.0, 5.0, mu);
        SimWorld::BodySpec spec;
        spec.position = {0.0, 0.0};  // origin on the ground under the ankle
        spec.mass = m;
        spec.com = {0.015, 0.5 * f.ankleHeight};
        spec.inertia = m * ((f.heel + f.toe) * (f.heel + f.toe) + f.ankleHeight * f.ankleHeight) / 12.0;
        const int foot = w.addBody(spec);
        w.addBox(foot, -f.heel, f.toe, 0.0, f.ankleHeight, mu);
        for (int k = 0; k < 400; ++k)  // 0.2 s to rest
            w.step();
        const double x0 = w.position(foot).x(), F = ratio * mu * m * kG, T = 0.5;
        for (int k = 0; k < int(T / 0.0005); ++k) {
            w.applyForce(foot, {F, 0.0}, w.centreOfMass(foot));
            w.step();
        }
        const double dx = w.position(foot).x() - x0;
        // The ground's force on the foot over the last step: the weight up, and friction against the push.
        std::array<SimWorld::Contact, 8> contacts;
        const int n = w.groundContacts(contacts);
        Eigen::Vector2d ground = Eigen::Vector2d::Zero();
        for (int c = 0; c < n; ++c)
            ground += contacts[size_t(c)].force;
        QVERIFY(n >= 1 && n <= 2);
        QVERIFY(std::abs(ground.y() - m * kG) < 1e-3 * m * kG);
        const double friction = ratio < 1.0 ? F : mu * m * kG;
        QVERIFY2(std::abs(ground.x() + friction) < 1e-3 * friction,
                 qPrintable(QStringLiteral("%1 N against %2 N").arg(ground.x()).arg(friction)));
        if (ratio < 1.0) {
            QVERIFY2(std::abs(dx) < 1e-5, qPrintable(QStringLiteral("moved %1 m").arg(dx)));
        } else {
            const double expected = 0.5 * (F - mu * m * kG) / m * T * T;
            QVERIFY2(std::abs(dx - expected) < 0.03 * expected,
                     qPrintable(QStringLiteral("slid %1 m, Coulomb %2 m").arg(dx).arg(expected)));
        }
        QVERIFY(std::abs(w.angle(foot)) < 1e-3);  // slid flat, did not tip
    }

    /// A joint asked for a 60 degree step: never faster than the max speed, never more than the stall torque, and
    /// in its run-up a DC motor's exponential, w = w_max (1 - exp(-t D / I)), D = stall / w_max.
    void servoStepRespectsSpeedAndTorque_data()
    {
        QTest::addColumn<double>("maxSpeed");  // deg/s
        QTest::addColumn<double>("stall");     // N m
        QTest::addColumn<double>("inertia");   // kg m^2 about the joint
        QTest::addRow("AX-12A, leg-sized load") << 300.0 << 1.5 << 2e-3;
        QTest::addRow("slow weak servo, heavy load") << 60.0 << 0.3 << 0.05;
        QTest::addRow("AX-12A, light foot") << 300.0 << 1.5 << 1e-5;
    }
    void servoStepRespectsSpeedAndTorque()
    {
        QFETCH(double, maxSpeed);
        QFETCH(double, stall);
        QFETCH(double, inertia);
        const double wMax = maxSpeed * kDeg, D = stall / wMax, dt = 0.0005, target = 60.0 * kDeg;
        SimWorld w(10.0, 0.0, dt, 8, 3);  // no gravity: the servo alone
        SimWorld::BodySpec spec;
        spec.mass = 1.0;
        spec.inertia = inertia;
        const int body = w.addBody(spec);
        const int joint = w.addRevolute(-1, body, {0.0, 0.0}, 0.0, -kPiRef, kPiRef, true);
        double fastest = 0.0, strongest = 0.0, at90 = -1.0, tau = inertia / D;
        double speedAtTau = std::nan("");
        for (int k = 1; k * dt <= 5.0; ++k) {
            const ServoDrive drive =
                servoDrive(target, 0.0, w.jointAngle(joint), w.jointSpeed(joint), 40.0, false, wMax, stall);
            w.setMotor(joint, drive.speed, drive.maxTorque);
            w.step();
            fastest = std::max(fastest, std::abs(w.jointSpeed(joint)));
            strongest = std::max(strongest, std::abs(w.motorTorque(joint)));
            if (at90 < 0.0 && w.jointAngle(joint) >= 0.9 * target)
                at90 = k * dt;
            if (std::isnan(speedAtTau) && k * dt >= tau)
                speedAtTau = w.jointSpeed(joint);
        }
        QVERIFY2(fastest <= wMax * (1.0 + 1e-5), qPrintable(QStringLiteral("%1 rad/s").arg(fastest)));
        QVERIFY2(strongest <= stall * (1.0 + 1e-5), qPrintable(QStringLiteral("%1 N m").arg(strongest)));
        QVERIFY(at90 >= 0.9 * target / wMax);  // the max speed bounds the time
        QVERIFY(std::abs(w.jointAngle(joint) - target) < 0.01 * kDeg);
        if (tau > 20.0 * dt && tau < 0.9 * target / wMax)  // the run-up is resolved and still at full drive
            QVERIFY2(std::abs(speedAtTau - wMax * (1.0 - std::exp(-1.0))) < 0.03 * wMax,
                     qPrintable(QStringLiteral("%1 rad/s at t = I / D").arg(speedAtTau)));
    }

    /// A load beyond the stall torque back-drives the servo, which gives exactly its stall torque and says so.
    void servoUnderTooMuchLoadGivesItsStallTorque()
    {
        const double stall = 1.5, wMax = 300.0 * kDeg, dt = 0.0005;
        SimWorld w(10.0, 0.0, dt, 8, 3);
        SimWorld::BodySpec spec;
        spec.mass = 1.0;
        spec.inertia = 2e-3;
        const int body = w.addBody(spec);
        const int joint = w.addRevolute(-1, body, {0.0, 0.0}, 0.0, -kPiRef, kPiRef, true);
        int atStall = 0;
        for (int k = 0; k < 400; ++k) {
            const ServoDrive drive =
                servoDrive(0.0, 0.0, w.jointAngle(joint), w.jointSpeed(joint), 40.0, false, wMax, stall);
            w.setMotor(joint, drive.speed, drive.maxTorque);
            // 2 N m about the pivot: a couple of 20 N, 0.05 m either side of the joint, square to the arm.
            const Eigen::Vector2d n(-std::sin(w.angle(body)), std::cos(w.angle(body)));
            w.applyForce(body, 20.0 * n, w.worldPoint(body, {0.05, 0.0}));
            w.applyForce(body, -20.0 * n, w.worldPoint(body, {-0.05, 0.0}));
            w.step();
            QVERIFY(std::abs(w.motorTorque(joint)) <= stall * (1.0 + 1e-5));
            atStall += std::abs(w.motorTorque(joint)) >= stall * (1.0 - 1e-5);
        }
        QVERIFY(w.jointAngle(joint) > 0.1);  // turned by the load
        QVERIFY(atStall > 300);
    }

    /// The robot overloaded (2 kg on its torso, 0.2 N m servos): its knees cannot hold, and the report names them.
    void overloadedRobotSaysWhichServo()
    {
        RobotDescription robot = defaultRobot();
        robot.biped.pointMasses = {{QStringLiteral("sandbag"), QStringLiteral("torso_top"), 2.0}};
        SimSettings s;
        s.servo.stallTorqueOverride.fill(0.2);
        const SimResult r = simulate(holdPose(robot, crouch(), 2.0), s);
        QVERIFY(r.report.overStall());
        QVERIFY(!r.report.ok());
        QVERIFY(r.report.joints[1].overStall() && r.report.joints[4].overStall());  // the knees
        for (const SimJointReport& j : r.report.joints)
            QVERIFY(j.peakTorque <= j.servo.stallTorque * (1.0 + 1e-5));
        const QJsonObject o = simReportToJson(r.report);
        QVERIFY(o.value(QLatin1String("over_stall_joints")).toArray().contains(QStringLiteral("left_knee")));
    }

    /// The servo numbers: a calibration entry's, else the settings' defaults; an override wins.
    void servoNumbersComeFromCalibrationDefaultsAndOverrides()
    {
        RobotDescription robot = defaultRobot();
        QCOMPARE(robot.calibration.size(), size_t(6));
        robot.calibration[0].stallTorque = 2.5;
        robot.calibration[0].maxSpeed = 1.0;
        robot.calibration.erase(robot.calibration.begin() + 1);  // left_knee uncalibrated
        ServoSettings s;
        s.stallTorque = 0.7;
        s.maxSpeed = 2.0;
        s.stallTorqueOverride[5] = 0.1;
        const std::vector<ServoSpec> v = servoSpecs(robot, s);
        QCOMPARE(v[0].stallTorque, 2.5);
        QCOMPARE(v[0].maxSpeed, 1.0);
        QCOMPARE(v[0].torqueFrom, ServoSource::Calibration);
        QCOMPARE(v[1].joint, QStringLiteral("left_knee"));
        QCOMPARE(v[1].stallTorque, 0.7);
        QCOMPARE(v[1].maxSpeed, 2.0);
        QCOMPARE(v[1].speedFrom, ServoSource::Default);
        QCOMPARE(v[2].stallTorque, 1.5);
        QCOMPARE(v[5].stallTorque, 0.1);
        QCOMPARE(v[5].torqueFrom, ServoSource::Override);
        QCOMPARE(v[5].speedFrom, ServoSource::Calibration);
    }

    /// The built-in walk walks in physics (docs/simulation.md gives its report).
    void builtInWalkWalks()
    {
        const Gait& g = builtInWalk();
        const SimResult r = simulate(g);
        const SimReport& rep = r.report;
        QVERIFY2(rep.ok(), qPrintable(QJsonDocument(simReportToJson(rep)).toJson()));
        QCOMPARE(r.frames.size(), g.frames.size());
        QCOMPARE(rep.steps.size(), size_t(g.parameters.steps));
        QVERIFY(std::abs(rep.plannedDistance - 0.12) < 1e-3);  // the plan's COM: 3 steps of 0.04 m
        QVERIFY(std::abs(rep.distance - rep.plannedDistance) < 0.03 * rep.plannedDistance);
        QVERIFY(rep.maxSlip < 5e-4);
        QVERIFY(std::abs(rep.maxTorsoPitch) < 5.0 * kDeg);
        for (const SimJointReport& j : rep.joints) {
            QVERIFY(j.maxTorque < 0.5 * j.servo.stallTorque);
            QVERIFY(j.rmsError < 3.0 * kDeg);
        }
        QVERIFY(rep.feet[0].offWhilePlannedDown < 0.05 && rep.feet[1].offWhilePlannedDown < 0.05);
        QVERIFY(rep.rmsZmpError < 0.01);
        QVERIFY(rep.maxComError < 0.01);
        QCOMPARE(rep.zmpFrames, int(g.frames.size()));
        // The feet end side by side where the plan put them, 0.12 m ahead (steps 1..3 of 0.04 m, then closing).
        const SimFrame& last = r.frames.back();
        QVERIFY(std::abs(last.pose.points[14].x() - 0.12) < 0.005);  // left_foot
        QVERIFY(std::abs(last.pose.points[19].x() - 0.12) < 0.005);  // right_foot
    }

    /// The world's length scale is the engine's business only: the walk comes out the same.
    void lengthScaleDoesNotChangeTheWalk()
    {
        const Gait& g = builtInWalk();
        const SimResult ref = simulate(g);
        for (double scale : {5.0, 20.0}) {
            SimSettings s;
            s.lengthScale = scale;
            const SimResult r = simulate(g, s);
            QVERIFY(r.report.ok());
            QVERIFY2(std::abs(r.report.distance - ref.report.distance) < 1e-3,
                     qPrintable(QStringLiteral("scale %1: %2 m against %3 m")
                                    .arg(scale)
                                    .arg(r.report.distance)
                                    .arg(ref.report.distance)));
        }
    }

    /// On ice the stance foot slides: the report's slip says so.
    void iceMakesTheFeetSlip()
    {
        SimSettings s;
        s.friction = 0.02;
        const SimResult r = simulate(builtInWalk(), s);
        QVERIFY2(r.report.maxSlip > 0.002 || r.report.fell, qPrintable(QString::number(r.report.maxSlip)));
    }

    void sameGaitGivesIdenticalFiles()
    {
        const Gait& g = builtInWalk();
        const SimResult a = simulate(g), b = simulate(g);
        QCOMPARE(simToCsv(a), simToCsv(b));
        const QByteArray ja = QJsonDocument(simToJson(a)).toJson(), jb = QJsonDocument(simToJson(b)).toJson();
        QCOMPARE(ja, jb);
        SimSettings other;
        other.friction = 0.7;
        QVERIFY(simToCsv(simulate(g, other)) != simToCsv(a));
        QCOMPARE(simCsvColumns().size(), simToCsv(a).split('\n').at(1).split(',').size());
    }

    /// Runs on two threads at once share nothing: each gives what it gives alone.
    void simulationsOnTwoThreadsMatch()
    {
        const Gait& g = builtInWalk();
        SimSettings other;
        other.friction = 0.3;
        const QByteArray alone[2] = {simToCsv(simulate(g)), simToCsv(simulate(g, other))};
        QByteArray together[2];
        {
            std::jthread a([&] { together[0] = simToCsv(simulate(g)); });
            std::jthread b([&] { together[1] = simToCsv(simulate(g, other)); });
        }
        QCOMPARE(together[0], alone[0]);
        QCOMPARE(together[1], alone[1]);
    }

    /// The simulated pose is in the model's order: after settling it sits on the planned one (the servos' give aside).
    void simulatedPoseDrawsLikeThePlan()
    {
        const Gait& g = builtInWalk();
        const SimResult r = simulate(g);
        const BipedModel model(g.robot.biped, g.frames[0].stance, {g.frames[0].stanceX, 0.0});
        const auto planned = model.pose(g.frames[0].angles);
        const SimFrame& f = r.frames[0];
        QCOMPARE(f.pose.points.size(), planned.points.size());
        QCOMPARE(f.pose.angles.size(), planned.angles.size());
        for (size_t k = 0; k < planned.points.size(); ++k)
            QVERIFY2((f.pose.points[k] - planned.points[k]).norm() < 0.004,
                     qPrintable(model.pointNames()[qsizetype(k)]));
        QVERIFY((f.com - f.planCom).norm() < 0.004);
    }

    void progressAndCancel()
    {
        const Gait& g = builtInWalk();
        std::stop_source stop;
        int calls = 0, last = 0;
        SimControl c;
        c.stop = stop.get_token();
        c.progress = [&](int done, int total) {
            ++calls;
            last = done;
            QCOMPARE(total, int(g.frames.size()));
            if (done == 100)
                stop.request_stop();
        };
        const SimOutcome o = simulateGait(g, {}, c);
        QVERIFY(o.result);
        QVERIFY(o.result->cancelled);
        QCOMPARE(o.result->frames.size(), size_t(100));
        QCOMPARE(last, 100);
        QCOMPARE(calls, 100);
    }

    void badInputIsAnError_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<QString>("message");
        QTest::addRow("no frames") << 0 << "no frames";
        QTest::addRow("time not rising") << 1 << "frames[3].time_s = 0.02: frame times must rise strictly";
        QTest::addRow("chain robot") << 2 << "needs a biped";
        QTest::addRow("massless shank") << 3 << "robot.shank.mass = 0: the simulation needs mass";
        QTest::addRow("five angles") << 4 << "frames[0].angles_deg";
        QTest::addRow("negative friction") << 5 << "sim.friction = -1: must lie in [0, 10]";
        QTest::addRow("skin thicker than the foot") << 6 << "robot.foot.ankle_height = 0.033: must exceed twice";
        QTest::addRow("stance foot far away") << 7 << "frames[2].stance_foot_x = 1000000: must lie within 1000 m";
        QTest::addRow("gravity zero") << 8 << "gait.gravity = 0: must lie in [0.1, 100]";
    }
    void badInputIsAnError()
    {
        QFETCH(int, kind);
        QFETCH(QString, message);
        Gait g = holdPose(defaultRobot(), crouch(), 0.1);
        SimSettings s;
        switch (kind) {
        case 0: g.frames.clear(); break;
        case 1: g.frames[3].time = 0.02; break;
        case 2: g.robot = *loadRobotFile(QStringLiteral(GAITSWARM_TEST_DATA "/arm.json")).robot; break;
        case 3: g.robot.biped.shank.mass = 0.0; break;
        case 4: g.frames[0].angles = Eigen::VectorXd::Zero(5); break;
        case 5: s.friction = -1.0; break;
        case 6: s.lengthScale = 0.5; break;
        case 7: g.frames[2].stanceX = 1e6; break;
        case 8: g.parameters.gravity = 0.0; break;
        }
        const SimOutcome o = simulateGait(g, s);
        QVERIFY(!o.result);
        QVERIFY2(o.error.contains(message), qPrintable(o.error));
    }
};

QTEST_GUILESS_MAIN(TestSim)
#include "tst_sim.moc"
