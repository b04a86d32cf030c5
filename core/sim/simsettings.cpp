#include "sim/simsettings.h"

#include "kinematics/jointtable.h"
#include "sim/simverdict.h"

#include <QLocale>

#include <cmath>

namespace gs {

namespace {
QString num(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }
QString range(const QString& field, double v, double lo, double hi, const char* unit)
{
    if (std::isfinite(v) && v >= lo && v <= hi)
        return QString();
    return QStringLiteral("sim.%1 = %2: must lie in [%3, %4]%5")
        .arg(field, num(v), num(lo), num(hi), *unit ? QStringLiteral(" ") + QLatin1String(unit) : QString());
}
constexpr double kDeg = 3.14159265358979323846 / 180.0;
const Field<SimSettings> kFields[] = {
    {{.key = "engine",
      .type = FieldType::Choice,
      .description = "Physics engine: box2d (the planar world) or mujoco (the sagittal world: the torso on a planar "
                     "root, slide x, slide z and a pitch hinge, so the robot cannot fall sideways).",
      .cli = "engine",
      .names = kSimEngineNames,
      .nameCount = 2},
     [](const SimSettings& s) { return double(s.engine); },
     [](SimSettings& s, double v) { s.engine = SimEngine(int(v)); }},
    {{.key = "world",
      .type = FieldType::Choice,
      .description = "MuJoCo's world: sagittal (held to the plane) or free (a free joint at the torso, the legs "
                     "hip_width_m apart: the robot can fall sideways). free needs engine mujoco.",
      .cli = "world",
      .names = kSimWorldNames,
      .nameCount = 2},
     [](const SimSettings& s) { return double(s.world); },
     [](SimSettings& s, double v) { s.world = SimWorldKind(int(v)); }},
    {{.key = "hip_width_m",
      .min = 0,
      .max = 1,
      .unit = "m",
      .description = "The free world's distance between the hip joints across the plane.",
      .cli = "hip-width"},
     [](const SimSettings& s) { return s.hipWidth; },
     [](SimSettings& s, double v) { s.hipWidth = v; }},
};
}  // namespace

FieldTable<SimSettings> simFields() { return kFields; }

QString simEngineName(SimEngine e) { return QLatin1String(kSimEngineNames[e == SimEngine::MuJoCo ? 1 : 0]); }
QString simWorldName(SimWorldKind w) { return QLatin1String(kSimWorldNames[w == SimWorldKind::Free ? 1 : 0]); }

QString SimSettings::validate() const
{
    const QString checks[] = {
        range(QStringLiteral("time_step"), timeStep, 1e-5, 0.01, "s"),
        range(QStringLiteral("velocity_iterations"), velocityIterations, 1, 1000, ""),
        range(QStringLiteral("position_iterations"), positionIterations, 1, 1000, ""),
        range(QStringLiteral("length_scale"), lengthScale, 0.1, 1000.0, ""),
        range(QStringLiteral("friction"), friction, 0.0, 10.0, ""),
        range(QStringLiteral("settle_time"), settleTime, 0.0, 10.0, "s"),
        range(QStringLiteral("contact_width"), contactWidth, 0.0, 1.0, "m"),
        range(QStringLiteral("fall_hip_fraction"), fallHipFraction, 0.0, 1.0, ""),
        range(QStringLiteral("servo.max_speed_deg_s"), servo.maxSpeed / kDeg, 1.0, 100000.0, "deg/s"),
        range(QStringLiteral("servo.stall_torque_nm"), servo.stallTorque, 1e-6, 10000.0, "N m"),
        range(QStringLiteral("servo.position_gain"), servo.positionGain, 0.1, 10000.0, "1/s"),
    };
    for (const QString& c : checks)
        if (!c.isEmpty())
            return c;
    if (const FieldErrors e = validateFields(simFields(), *this, QStringLiteral("sim")); !e.empty())
        return QStringLiteral("%1 = %2: %3").arg(e.front().path, e.front().value, e.front().reason);
    if (world == SimWorldKind::Free && engine != SimEngine::MuJoCo)
        return QStringLiteral("sim.world = \"free\": needs sim.engine = \"mujoco\" (Box2D's world is planar)");
    if (const FieldErrors e = validateFields(simVerdictFields(), verdict, QStringLiteral("sim.verdict")); !e.empty())
        return QStringLiteral("%1 = %2: %3").arg(e.front().path, e.front().value, e.front().reason);
    for (size_t j = 0; j < kBipedJointNames.size(); ++j) {
        const QString joint = QLatin1String(kBipedJointNames[j]);
        if (const auto& v = servo.maxSpeedOverride[j])
            if (QString e =
                    range(QStringLiteral("servo.%1.max_speed_deg_s").arg(joint), *v / kDeg, 1.0, 100000.0, "deg/s");
                !e.isEmpty())
                return e;
        if (const auto& v = servo.stallTorqueOverride[j])
            if (QString e = range(QStringLiteral("servo.%1.stall_torque_nm").arg(joint), *v, 1e-6, 10000.0, "N m");
                !e.isEmpty())
                return e;
    }
    return QString();
}

}  // namespace gs
