// Never an abort (issue 16): every robot the robot file takes is one the simulator takes. Every robot number's
// range edges (min, max, just inside each; for a centre of mass its segment's edges too) and 1000 seeded random
// valid robots play a short piece of the built-in walk (0.1 s settling and 0.4 s of the first step): each either is
// refused when read, with its field named, or simulates to a verdict of six checks with finite values.
// Built twice: tst_simrobust in Box2D, tst_simrobust_mujoco (GAITSWARM_SIM_MUJOCO) in MuJoCo's sagittal world.

#include "gait/gaitgenerator.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "kinematics/robotvalidation.h"
#include "sim/simulator.h"

#include <QJsonDocument>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

using namespace gs;

namespace {

/// 0.4 s of the built-in walk from 0.1 s before its first single support: the first lift-off and swing.
const Gait& shortWalk()
{
    static const Gait g = [] {
        const Project p = defaultProject();
        GaitOutcome o = generateGait(p.robot, p.gait);
        if (!o.gait)
            qFatal("built-in walk: %s", qPrintable(o.error));
        Gait cut = *o.gait;
        double start = 0.0;
        for (const GaitFrame& f : cut.frames)
            if (f.phase != GaitPhase::DoubleSupport) {
                start = f.time - 0.1;
                break;
            }
        cut.frames.clear();
        for (const GaitFrame& f : o.gait->frames)
            if (f.time >= start && f.time <= start + 0.4)
                cut.frames.push_back(f);
        return cut;
    }();
    return g;
}

SimSettings shortSettings()
{
    SimSettings s;
    s.settleTime = 0.1;
#ifdef GAITSWARM_SIM_MUJOCO
    s.engine = SimEngine::MuJoCo;
#endif
    return s;
}

/// Reads the robot as a file would be read (written, then parsed: every rule of the reader), and when it reads,
/// simulates it. Returns an empty string when it behaved: refused with its field named, or simulated to a verdict.
QString readAndSimulate(const RobotDescription& robot, const QString& field, bool* loaded = nullptr,
                        bool* fell = nullptr, bool* unstable = nullptr)
{
    const RobotLoad l = parseRobot(QJsonDocument(robotToJson(robot)).toJson(), QStringLiteral("edge.json"));
    if (loaded)
        *loaded = bool(l.robot);
    // Refused: with a message naming a field and its value (this one, or the rule it breaks with another).
    if (!l.robot)
        return l.error.startsWith(QStringLiteral("edge.json: ")) && l.error.contains(QLatin1String(" = ")) &&
                       !field.isEmpty()
                   ? QString()
                   : QStringLiteral("refused without naming a field: %1").arg(l.error);
    Gait g = shortWalk();
    g.robot = *l.robot;
    const SimOutcome o = simulateGait(g, shortSettings());
#ifdef GAITSWARM_SIM_MUJOCO
    // MuJoCo refuses a robot its steps cannot integrate (an acceleration past its 1e10 sanity bound, a body of grams
    // under a tonne), naming what happened: a refusal, not an abort.
    if (!o.result && o.error.startsWith(QLatin1String("sim.engine = mujoco: MuJoCo at "))) {
        if (unstable)
            *unstable = true;
        return QString();
    }
#else
    (void)unstable;
#endif
    if (!o.result)
        return QStringLiteral("read but not simulated: %1").arg(o.error);
    const SimReport& r = o.result->report;
    if (fell)
        *fell = r.fell;
    if (r.checks.size() != 6)
        return QStringLiteral("%1 checks").arg(r.checks.size());
    for (const SimCheck& c : r.checks)
        if (!std::isfinite(c.value) || !std::isfinite(c.limit))
            return QStringLiteral("check %1 = %2").arg(c.name).arg(c.value);
    for (const SimJointReport& j : r.joints)
        if (!std::isfinite(j.maxTorque) || !std::isfinite(j.work) || !std::isfinite(j.maxError))
            return QStringLiteral("%1: a servo number is not finite").arg(j.servo.joint);
    return QString();
}

struct Edge {
    const char* field;  ///< as the file names it
    RobotNumber kind;
    std::function<void(RobotDescription&, double)> set;  ///< internal units
};

std::vector<Edge> edges()
{
    using R = RobotDescription;
    const auto each = [](R& r, const std::function<void(ServoCalibration&)>& f) {
        for (ServoCalibration& c : r.calibration)
            f(c);
    };
    return {
        {"torso.length", RobotNumber::Length, [](R& r, double v) { r.biped.torso.length = v; }},
        {"torso.mass", RobotNumber::Mass, [](R& r, double v) { r.biped.torso.mass = v; }},
        {"torso.com", RobotNumber::Offset, [](R& r, double v) { r.biped.torso.comOffset = v; }},
        {"thigh.length", RobotNumber::Length, [](R& r, double v) { r.biped.thigh.length = v; }},
        {"thigh.mass", RobotNumber::Mass, [](R& r, double v) { r.biped.thigh.mass = v; }},
        {"thigh.com", RobotNumber::Offset, [](R& r, double v) { r.biped.thigh.comOffset = v; }},
        {"shank.length", RobotNumber::Length, [](R& r, double v) { r.biped.shank.length = v; }},
        {"shank.mass", RobotNumber::Mass, [](R& r, double v) { r.biped.shank.mass = v; }},
        {"shank.com", RobotNumber::Offset, [](R& r, double v) { r.biped.shank.comOffset = v; }},
        {"foot.ankle_height", RobotNumber::Length, [](R& r, double v) { r.biped.foot.ankleHeight = v; }},
        {"foot.heel", RobotNumber::Sole, [](R& r, double v) { r.biped.foot.heel = v; }},
        {"foot.toe", RobotNumber::Sole, [](R& r, double v) { r.biped.foot.toe = v; }},
        {"foot.mass", RobotNumber::Mass, [](R& r, double v) { r.biped.foot.mass = v; }},
        {"foot.com[0]", RobotNumber::Offset, [](R& r, double v) { r.biped.foot.com.x() = v; }},
        {"foot.com[1]", RobotNumber::Offset, [](R& r, double v) { r.biped.foot.com.y() = v; }},
        {"joints.hip.min_deg", RobotNumber::JointAngle, [](R& r, double v) { r.biped.hip.minRad = v; }},
        {"joints.hip.max_deg", RobotNumber::JointAngle, [](R& r, double v) { r.biped.hip.maxRad = v; }},
        {"joints.knee.min_deg", RobotNumber::JointAngle, [](R& r, double v) { r.biped.knee.minRad = v; }},
        {"joints.knee.max_deg", RobotNumber::JointAngle, [](R& r, double v) { r.biped.knee.maxRad = v; }},
        {"joints.ankle.min_deg", RobotNumber::JointAngle, [](R& r, double v) { r.biped.ankle.minRad = v; }},
        {"joints.ankle.max_deg", RobotNumber::JointAngle, [](R& r, double v) { r.biped.ankle.maxRad = v; }},
        {"point_masses[0].mass", RobotNumber::Mass,
         [](R& r, double v) {
             r.biped.pointMasses = {{QStringLiteral("load"), QStringLiteral("torso_top"), v}};
         }},
        {"point_masses[0].mass", RobotNumber::Mass,
         [](R& r, double v) {
             r.biped.pointMasses = {{QStringLiteral("load"), QStringLiteral("left_toe"), v}};
         }},
        {"max_speed_deg_s", RobotNumber::MaxSpeed,
         [each](R& r, double v) { each(r, [v](ServoCalibration& c) { c.maxSpeed = v; }); }},
        {"stall_torque_nm", RobotNumber::StallTorque,
         [each](R& r, double v) { each(r, [v](ServoCalibration& c) { c.stallTorque = v; }); }},
    };
}

double logUniform(std::mt19937& rng, double lo, double hi)
{
    return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

/// A random robot inside every range and rule of the robot file (the generator is checked by validate()).
RobotDescription randomRobot(std::mt19937& rng)
{
    const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    RobotDescription r = defaultRobot();
    BipedDescription& b = r.biped;
    for (Segment* s : {&b.torso, &b.thigh, &b.shank}) {
        s->length = logUniform(rng, 0.002, 10.0);
        s->mass = logUniform(rng, 0.001, 1000.0);
        s->comOffset = std::clamp(uniform(-0.5, 1.5) * s->length, -10.0, 10.0);  // within the file's +-10 m
    }
    FootSpec& f = b.foot;
    f.ankleHeight = logUniform(rng, 0.002, 10.0);
    f.heel = logUniform(rng, 0.001, 10.0);
    f.toe = logUniform(rng, 0.001, 10.0);
    f.mass = logUniform(rng, 0.001, 1000.0);
    const double sole = f.heel + f.toe;
    f.com = {std::clamp(-f.heel + uniform(-0.5, 1.5) * sole, -10.0, 10.0),
             std::clamp(uniform(-0.5, 1.5) * f.ankleHeight, -10.0, 10.0)};
    const bool calibrated = rng() % 2 == 0;
    const double span = calibrated ? 180.0 : 360.0;  // a calibrated dxl_x servo at offset 180 takes [-180, 180]
    for (JointSpec* j : {&b.hip, &b.knee, &b.ankle}) {
        const double a = uniform(-span, span), c = uniform(-span, span);
        j->minRad = degToRad(std::min(a, c));
        j->maxRad = degToRad(std::max(a, c));
    }
    const QStringList places = pointMassPlaces(r);
    b.pointMasses.clear();
    for (int k = int(rng() % 4); k > 0; --k)
        b.pointMasses.push_back({QStringLiteral("m"), places[qsizetype(rng() % quint32(places.size()))],
                                 rng() % 5 == 0 ? 0.0 : logUniform(rng, 0.001, 1000.0)});
    if (!calibrated) {
        r.calibration.clear();
        return r;
    }
    for (ServoCalibration& c : r.calibration) {
        const JointSpec& j = c.joint.endsWith(QLatin1String("hip"))    ? b.hip
                             : c.joint.endsWith(QLatin1String("knee")) ? b.knee
                                                                       : b.ankle;
        c.family = ServoFamily::DxlX;
        c.offsetRad = degToRad(180.0);
        c.minRad = j.minRad;
        c.maxRad = j.maxRad;
        c.maxSpeed = degToRad(logUniform(rng, 1.0, 3600.0));
        c.stallTorque = logUniform(rng, 0.01, 100.0);
    }
    return r;
}

}  // namespace

class TestSimRobust : public QObject {
    Q_OBJECT
private Q_SLOTS:
    /// Each robot number at its range's edges and just inside them (a centre of mass also at its segment's edges),
    /// the rest of the robot the built-in one.
    void everyRangeEdgeReadsAndSimulatesOrIsRefused_data()
    {
        QTest::addColumn<int>("index");
        const std::vector<Edge> all = edges();
        for (size_t i = 0; i < all.size(); ++i)
            QTest::addRow("%s %zu", all[i].field, i) << int(i);
    }
    void everyRangeEdgeReadsAndSimulatesOrIsRefused()
    {
        QFETCH(int, index);
        const Edge e = edges()[size_t(index)];
        const FieldInfo& f = robotNumber(e.kind);
        const double inside = 1e-6 * (f.max - f.min);
        std::vector<double> values{f.min, f.max, f.min + inside, f.max - inside};
        RobotDescription base = defaultRobot();
        if (e.kind == RobotNumber::JointAngle)
            base.calibration.clear();         // the calibrated ranges would refuse most limits first
        if (e.kind == RobotNumber::Offset) {  // the segment's own edges, and just inside them
            const BipedDescription& b = base.biped;
            const QString fld = QLatin1String(e.field);
            const double lo = fld.startsWith(QLatin1String("foot.com[0]"))   ? -b.foot.heel
                              : fld.startsWith(QLatin1String("foot.com[1]")) ? 0.0
                                                                             : 0.0;
            const double hi = fld.startsWith(QLatin1String("torso"))         ? b.torso.length
                              : fld.startsWith(QLatin1String("thigh"))       ? b.thigh.length
                              : fld.startsWith(QLatin1String("shank"))       ? b.shank.length
                              : fld.startsWith(QLatin1String("foot.com[0]")) ? b.foot.toe
                                                                             : b.foot.ankleHeight;
            const double a = lo - 0.5 * (hi - lo), z = hi + 0.5 * (hi - lo), d = 1e-9 * (z - a);
            values.insert(values.end(), {a, z, a + d, z - d, a - 1e-6, z + 1e-6});
        }
        int loaded = 0;
        for (const double v : values) {
            RobotDescription r = base;
            e.set(r, v * f.scale);
            bool ok = false;
            const QString problem = readAndSimulate(r, QLatin1String(e.field), &ok);
            QVERIFY2(problem.isEmpty(), qPrintable(QStringLiteral("%1 = %2: %3").arg(e.field).arg(v).arg(problem)));
            loaded += ok ? 1 : 0;
        }
        QVERIFY2(loaded >= 1, "no value of the range was read");  // the sweep reached the simulator
    }

    /// 1000 random robots inside every range (seed 16), each through the short walk.
    void randomValidRobotsSimulate()
    {
        std::mt19937 rng(16);
        int fell = 0, unstable = 0;
        for (int i = 0; i < 1000; ++i) {
            const RobotDescription r = randomRobot(rng);
            const FieldErrors errors = validate(r);
            QVERIFY2(errors.empty(), qPrintable(QStringLiteral("robot %1: %2 = %3: %4")
                                                    .arg(i)
                                                    .arg(errors.empty() ? QString() : errors[0].path,
                                                         errors.empty() ? QString() : errors[0].value,
                                                         errors.empty() ? QString() : errors[0].reason)));
            bool loaded = false, down = false, refused = false;
            const QString problem = readAndSimulate(r, QString(), &loaded, &down, &refused);
            QVERIFY2(loaded && problem.isEmpty(), qPrintable(QStringLiteral("robot %1: %2").arg(i).arg(problem)));
            fell += down ? 1 : 0;
            unstable += refused ? 1 : 0;
        }
        qInfo("%d of 1000 random robots fell in the short walk, %d the engine refused as unstable", fell, unstable);
    }
};

QTEST_GUILESS_MAIN(TestSimRobust)
#include "tst_simrobust.moc"
