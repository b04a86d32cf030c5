#include "kinematics/robotvalidation.h"

#include "base/units.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/chainmodel.h"

#include <algorithm>
#include <cmath>

namespace gs {

namespace {
constexpr double kDegScale = kRadPerDeg;

const FieldInfo kNumbers[kRobotNumberCount] = {
    {.key = "length",
     .min = 0.002,
     .max = 10,
     .unit = "m",
     .description = "A segment or link length, or the ankle height above the sole."},
    {.key = "mass",
     .min = 0,
     .max = 1000,
     .unit = "kg",
     .description = "A segment, link, foot or point mass; a biped's torso, thigh, shank and foot at least 0.001 kg."},
    {.key = "offset",
     .min = -10,
     .max = 10,
     .unit = "m",
     .description = "A COM offset along a segment from its proximal joint, or a foot COM coordinate; within the "
                    "segment (the foot's sole, its ankle height) plus half its length beyond either end."},
    {.key = "sole",
     .min = 0,
     .max = 10,
     .unit = "m",
     .description = "The sole behind (heel) or ahead of (toe) the ankle; heel + toe at least 0.002 m."},
    {.key = "base", .min = -100, .max = 100, .unit = "m", .description = "A chain's base coordinate."},
    {.key = "joint_deg",
     .min = -360,
     .max = 360,
     .unit = "degrees",
     .description = "A joint limit or a calibrated range end; a span of exactly 360 degrees turns freely.",
     .scale = kDegScale},
    {.key = "servo_id",
     .type = FieldType::Integer,
     .min = 0,
     .max = 253,
     .description = "The servo's bus ID (Dynamixel) or controller channel (SSC-32, Maestro)."},
    {.key = "offset_deg",
     .min = -360,
     .max = 360,
     .unit = "degrees",
     .description = "Servo degrees at joint 0: servo_deg = offset_deg + direction * joint_deg.",
     .scale = kDegScale},
    {.key = "pulse_us",
     .min = 100,
     .max = 4000,
     .unit = "us",
     .description = "A hobby servo's pulse width at servo 0 or 180 degrees."},
    {.key = "max_speed_deg_s",
     .min = 1,
     .max = 3600,
     .unit = "deg/s",
     .description = "How fast the servo may turn: faster steps are slowed when streaming.",
     .scale = kDegScale},
    {.key = "stall_torque_nm",
     .min = 0.01,
     .max = 1000,
     .unit = "N m",
     .description = "The torque the servo can hold: a hobby servo's tenths of a N m to a full-size robot's actuators."},
};

/// How far a centre of mass may lie beyond its segment, as a share of the segment's extent (docs/robot-file.md): a
/// bracket or a servo body can hang past a joint, not a body's whole mass far from it.
constexpr double kComMargin = 0.5;
/// A biped body's least mass: the simulation gives every body the rotational inertia of its shape.
constexpr double kMinBodyMass = 0.001;
/// The least sole (heel + toe), as the least length.
constexpr double kMinSole = 0.002;

QString join(const QString& path, const char* key) { return path + u'.' + QLatin1String(key); }
QString index(const char* array, size_t i) { return QStringLiteral("%1[%2]").arg(QLatin1String(array)).arg(i); }

class Checker {
public:
    FieldErrors errors;
    void number(RobotNumber kind, double internal, const QString& path)
    {
        const FieldInfo& f = robotNumber(kind);
        const double v = internal / f.scale;
        if (const auto why = f.refusal(v))
            add(path, f.valueText(v), *why);
    }
    void add(const QString& path, const QString& value, const QString& reason)
    {
        errors.push_back({path, value, reason});
    }
    void joint(const JointSpec& j, const QString& path)
    {
        number(RobotNumber::JointAngle, j.minRad, join(path, "min_deg"));
        number(RobotNumber::JointAngle, j.maxRad, join(path, "max_deg"));
        if (j.minRad > j.maxRad)
            add(join(path, "min_deg"), formatConverted(radToDeg(j.minRad)),
                QStringLiteral("must be <= max_deg (%1)").arg(radToDeg(j.maxRad)));
    }
    /// A COM coordinate within [lo, hi] (the body's extent along it) plus kComMargin of hi - lo either side;
    /// checked only when its range is (the extent's own fields are checked apart).
    void comWithin(double v, double lo, double hi, const QString& path, const char* extent)
    {
        const FieldInfo& f = robotNumber(RobotNumber::Offset);
        if (f.refusal(v) || !std::isfinite(lo) || !std::isfinite(hi) || !(hi >= lo))
            return;
        const double a = lo - kComMargin * (hi - lo), b = hi + kComMargin * (hi - lo);
        const double slack = 1e-9 * (b - a);  // the documented edges themselves, whatever their rounding
        if (v < a - slack || v > b + slack)
            add(path, f.valueText(v),
                QStringLiteral("must lie within %1 plus half of it beyond either end: [%2, %3] m")
                    .arg(QLatin1String(extent), QString::number(a, 'g', 6), QString::number(b, 'g', 6)));
    }
    void bodyMass(double mass, const QString& path)
    {
        if (!robotNumber(RobotNumber::Mass).refusal(mass) && mass < kMinBodyMass)
            add(path, formatValue(mass),
                QStringLiteral("a biped's body must weigh at least %1 kg (the simulation gives it the rotational "
                               "inertia of its shape)")
                    .arg(kMinBodyMass));
    }
    void segment(const Segment& s, const char* key)
    {
        const QString p = QLatin1String(key);
        number(RobotNumber::Length, s.length, join(p, "length"));
        number(RobotNumber::Mass, s.mass, join(p, "mass"));
        bodyMass(s.mass, join(p, "mass"));
        number(RobotNumber::Offset, s.comOffset, join(p, "com"));
        comWithin(s.comOffset, 0.0, s.length, join(p, "com"), "the segment's length");
    }
};

void checkChain(Checker& c, const ChainDescription& chain)
{
    c.number(RobotNumber::Base, chain.base.x(), QStringLiteral("base[0]"));
    c.number(RobotNumber::Base, chain.base.y(), QStringLiteral("base[1]"));
    if (chain.links.empty())
        c.add(QStringLiteral("links"), QStringLiteral("[array of 0]"),
              QStringLiteral("a chain needs at least one link"));
    if (chain.links.size() > size_t(kMaxChainLinks))
        c.add(QStringLiteral("links"), QStringLiteral("[array of %1]").arg(chain.links.size()),
              QStringLiteral("a chain may have at most %1 links").arg(kMaxChainLinks));
    for (size_t i = 0; i < chain.links.size() && i < size_t(kMaxChainLinks); ++i) {
        const ChainLink& l = chain.links[i];
        const QString p = index("links", i);
        c.number(RobotNumber::Length, l.length, join(p, "length"));
        c.number(RobotNumber::Mass, l.mass, join(p, "mass"));
        c.number(RobotNumber::Offset, l.comOffset, join(p, "com"));
        c.comWithin(l.comOffset, 0.0, l.length, join(p, "com"), "the link's length");
        const QString name = join(p, "joint.name");
        if (l.joint.name.trimmed().isEmpty())
            c.add(name, formatText(l.joint.name), QStringLiteral("must not be empty"));
        else if (std::any_of(chain.links.begin(), chain.links.begin() + std::ptrdiff_t(i),
                             [&](const ChainLink& prev) { return prev.joint.name == l.joint.name; }))
            c.add(name, formatText(l.joint.name), QStringLiteral("joint names must be unique"));
        else if (l.joint.name == QLatin1String("base") || l.joint.name == QLatin1String("tip") ||
                 l.joint.name == QLatin1String("com"))
            c.add(name, formatText(l.joint.name), QStringLiteral("is reserved for a point (base, tip, com)"));
        c.joint(l.joint, join(p, "joint"));
    }
}

void checkBiped(Checker& c, const BipedDescription& b)
{
    c.segment(b.torso, "torso");
    c.segment(b.thigh, "thigh");
    c.segment(b.shank, "shank");
    c.number(RobotNumber::Length, b.foot.ankleHeight, QStringLiteral("foot.ankle_height"));
    c.number(RobotNumber::Sole, b.foot.heel, QStringLiteral("foot.heel"));
    c.number(RobotNumber::Sole, b.foot.toe, QStringLiteral("foot.toe"));
    if (!(b.foot.heel + b.foot.toe >= kMinSole))
        c.add(QStringLiteral("foot.toe"), formatValue(b.foot.toe),
              QStringLiteral("the sole (heel + toe) must be at least %1 m long").arg(kMinSole));
    c.number(RobotNumber::Mass, b.foot.mass, QStringLiteral("foot.mass"));
    c.bodyMass(b.foot.mass, QStringLiteral("foot.mass"));
    c.number(RobotNumber::Offset, b.foot.com.x(), QStringLiteral("foot.com[0]"));
    c.comWithin(b.foot.com.x(), -b.foot.heel, b.foot.toe, QStringLiteral("foot.com[0]"), "the sole (heel to toe)");
    c.number(RobotNumber::Offset, b.foot.com.y(), QStringLiteral("foot.com[1]"));
    c.comWithin(b.foot.com.y(), 0.0, b.foot.ankleHeight, QStringLiteral("foot.com[1]"),
                "the ankle height (sole to ankle)");
    c.joint(b.hip, QStringLiteral("joints.hip"));
    c.joint(b.knee, QStringLiteral("joints.knee"));
    c.joint(b.ankle, QStringLiteral("joints.ankle"));
}

/// The model's joints (names and limits), or none when the robot's structure is too broken to name them.
std::vector<JointInfo> jointsOf(const RobotDescription& robot)
{
    std::vector<JointInfo> joints;
    if (robot.type == RobotType::Chain) {
        for (const ChainLink& l : robot.chain.links)
            joints.push_back({l.joint.name, l.joint.minRad, l.joint.maxRad});
        return joints;
    }
    for (const char* side : {"left", "right"})
        for (const auto& [name, spec] :
             {std::pair{"hip", &robot.biped.hip}, {"knee", &robot.biped.knee}, {"ankle", &robot.biped.ankle}})
            joints.push_back(
                {QStringLiteral("%1_%2").arg(QLatin1String(side), QLatin1String(name)), spec->minRad, spec->maxRad});
    return joints;
}

void checkPointMasses(Checker& c, const RobotDescription& robot)
{
    const std::vector<PointMass>& masses =
        robot.type == RobotType::Chain ? robot.chain.pointMasses : robot.biped.pointMasses;
    if (masses.empty())
        return;
    const QStringList places = pointMassPlaces(robot);
    for (size_t i = 0; i < masses.size(); ++i) {
        const QString p = index("point_masses", i);
        if (!places.contains(masses[i].at))
            c.add(join(p, "at"), formatText(masses[i].at),
                  QStringLiteral("unknown point (expected one of: %1)").arg(places.join(QStringLiteral(", "))));
        c.number(RobotNumber::Mass, masses[i].mass, join(p, "mass"));
    }
}

void checkCalibration(Checker& c, const RobotDescription& robot)
{
    const std::vector<JointInfo> joints = jointsOf(robot);
    const std::vector<ServoCalibration>& cal = robot.calibration;
    for (size_t i = 0; i < cal.size(); ++i) {
        const ServoCalibration& s = cal[i];
        const QString p = index("calibration", i);
        const auto known =
            std::find_if(joints.begin(), joints.end(), [&](const JointInfo& j) { return j.name == s.joint; });
        const auto before = cal.begin() + std::ptrdiff_t(i);
        if (known == joints.end())
            c.add(join(p, "joint"), formatText(s.joint), QStringLiteral("no joint of that name"));
        else if (std::any_of(cal.begin(), before, [&](const ServoCalibration& o) { return o.joint == s.joint; }))
            c.add(join(p, "joint"), formatText(s.joint), QStringLiteral("calibrated twice"));
        c.number(RobotNumber::ServoId, s.servoId, join(p, "servo_id"));
        if (const auto o =
                std::find_if(cal.begin(), before, [&](const ServoCalibration& o) { return o.servoId == s.servoId; });
            o != before)
            c.add(join(p, "servo_id"), QString::number(s.servoId),
                  QStringLiteral("already used by joint %1").arg(o->joint));
        c.number(RobotNumber::ServoOffset, s.offsetRad, join(p, "offset_deg"));
        if (s.direction != 1 && s.direction != -1)
            c.add(join(p, "direction"), QString::number(s.direction), QStringLiteral("must be 1 or -1"));
        c.joint({s.joint, s.minRad, s.maxRad}, p);
        // The solver searches inside the joint limits, so they must lie inside the servo's calibrated range: then
        // no solved angle can command the servo outside it.
        if (known != joints.end()) {
            const bool lowShort = known->minRad < s.minRad - 1e-12;
            const bool highShort = known->maxRad > s.maxRad + 1e-12;
            if (lowShort || highShort)
                c.add(
                    join(p, lowShort ? "min_deg" : "max_deg"),
                    formatConverted(radToDeg(lowShort ? s.minRad : s.maxRad)),
                    QStringLiteral("the calibrated range [%1, %2] deg must contain the joint limits [%3, %4] deg of %5")
                        .arg(radToDeg(s.minRad))
                        .arg(radToDeg(s.maxRad))
                        .arg(radToDeg(known->minRad))
                        .arg(radToDeg(known->maxRad))
                        .arg(s.joint));
        }
        if (s.family == ServoFamily::Pwm) {
            c.number(RobotNumber::PulseWidth, s.pulseAt0Us, join(p, "pulse_0_us"));
            c.number(RobotNumber::PulseWidth, s.pulseAt180Us, join(p, "pulse_180_us"));
            if (s.pulseAt0Us == s.pulseAt180Us)
                c.add(join(p, "pulse_180_us"), formatValue(s.pulseAt180Us),
                      QStringLiteral("must differ from pulse_0_us"));
        }
        // Every calibrated joint angle must map to a position the servo family can be commanded to.
        const auto [lo, hi] = servoRangeDeg(s.family);
        const double a = radToDeg(s.offsetRad + s.direction * s.minRad),
                     b = radToDeg(s.offsetRad + s.direction * s.maxRad);
        if ((s.direction == 1 || s.direction == -1) && (std::min(a, b) < lo - 1e-9 || std::max(a, b) > hi + 1e-9))
            c.add(join(p, "offset_deg"), formatConverted(radToDeg(s.offsetRad)),
                  QStringLiteral("maps the calibrated range to servo [%1, %2] deg, outside what a %3 servo takes "
                                 "([%4, %5] deg)")
                      .arg(std::min(a, b))
                      .arg(std::max(a, b))
                      .arg(QLatin1String(kServoFamilyNames[int(s.family)]))
                      .arg(lo)
                      .arg(hi));
        c.number(RobotNumber::MaxSpeed, s.maxSpeed, join(p, "max_speed_deg_s"));
        c.number(RobotNumber::StallTorque, s.stallTorque, join(p, "stall_torque_nm"));
    }
}
}  // namespace

const FieldInfo& robotNumber(RobotNumber kind) { return kNumbers[int(kind)]; }
std::span<const FieldInfo> robotNumbers() { return kNumbers; }

std::pair<double, double> servoRangeDeg(ServoFamily family)
{
    switch (family) {
    case ServoFamily::Pwm: return {0.0, 180.0};
    case ServoFamily::DxlAx: return {0.0, 300.0};
    case ServoFamily::DxlX: return {0.0, 360.0};  // 360 degrees is 4096 counts, sent as 4095
    }
    return {0.0, 0.0};
}

QStringList pointMassPlaces(const RobotDescription& robot)
{
    QStringList names;
    if (robot.type == RobotType::Chain) {
        ChainDescription bare = robot.chain;
        bare.pointMasses.clear();
        names = ChainModel(bare).pointNames();
    } else {
        BipedDescription bare = robot.biped;
        bare.pointMasses.clear();
        names = BipedModel(bare, Side::Left).pointNames();
    }
    QStringList places;
    for (const QString& n : names)
        if (n != QLatin1String("com") && !n.startsWith(QLatin1String("stance_")) &&
            !n.startsWith(QLatin1String("swing_")))
            places << n;
    return places;
}

FieldErrors validate(const RobotDescription& robot)
{
    Checker c;
    if (robot.type == RobotType::Chain)
        checkChain(c, robot.chain);
    else
        checkBiped(c, robot.biped);
    if (robot.type == RobotType::Biped ||
        (!robot.chain.links.empty() && robot.chain.links.size() <= size_t(kMaxChainLinks)))
        checkPointMasses(c, robot);
    checkCalibration(c, robot);
    return c.errors;
}

}  // namespace gs
