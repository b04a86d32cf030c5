#include "link/servotable.h"

#include "base/units.h"
#include "kinematics/modelfactory.h"
#include "kinematics/robotvalidation.h"
#include "link/ssc32.h"

#include <cmath>
#include <limits>
#include <set>

namespace gs {

ServoTableBuild ServoTable::build(const RobotDescription& robot, LinkProtocol protocol, int maxId)
{
    if (maxId < 0)
        maxId = protocolMaxId(protocol);
    if (const FieldErrors e = validate(robot); !e.empty())  // every rule, the calibrations' families included
        return {std::nullopt, formatErrors(e)};
    ServoTable t;
    t.m_protocol = protocol;
    const auto model = makeModel(robot);
    const auto& joints = model->joints();
    const int n = int(joints.size());
    t.m_lower = model->lowerLimits();
    t.m_upper = model->upperLimits();
    t.m_maxSpeed = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    for (const JointInfo& j : joints)
        t.m_jointNames << j.name;

    const std::optional<ServoFamily> family = protocolFamily(protocol);
    std::set<int> ids;
    for (size_t k = 0; k < robot.calibration.size(); ++k) {
        const ServoCalibration& c = robot.calibration[k];
        const QString path = QStringLiteral("calibration[%1]").arg(k);
        const int j = int(t.m_jointNames.indexOf(c.joint));
        if (j < 0)
            return {std::nullopt, QStringLiteral("%1.joint = \"%2\": the robot has no such joint").arg(path, c.joint)};
        if (c.direction != 1 && c.direction != -1)
            return {std::nullopt, QStringLiteral("%1.direction = %2: must be 1 or -1").arg(path).arg(c.direction)};
        if (family && c.family != *family)
            return {std::nullopt,
                    QStringLiteral("%1.servo = %2: %3 drives %4 servos (%5)")
                        .arg(path, familyName(c.family), protocolName(protocol), familyName(*family), c.joint)};
        if (family && (c.servoId < 0 || c.servoId > maxId))
            return {std::nullopt, QStringLiteral("%1.servo_id = %2: %3 addresses 0-%4")
                                      .arg(path)
                                      .arg(c.servoId)
                                      .arg(protocolName(protocol))
                                      .arg(maxId)};
        if (family && !ids.insert(c.servoId).second)
            return {std::nullopt,
                    QStringLiteral("%1.servo_id = %2: another joint drives the same servo").arg(path).arg(c.servoId)};
        t.m_channels.push_back({j, c.joint, c});
        t.m_lower[j] = c.minRad;
        t.m_upper[j] = c.maxRad;
        t.m_maxSpeed[j] = c.maxSpeed;
        // The protocol's own limits at both ends of the range (linear in between).
        for (double q : {c.minRad, c.maxRad}) {
            const WireValue w = t.wire(int(t.m_channels.size()) - 1, q);
            if (!w.ok())
                return {std::nullopt,
                        QStringLiteral("%1 (%2 at %3 deg): %4").arg(path, c.joint).arg(q / kRadPerDeg).arg(w.error)};
        }
    }
    if (family && t.m_channels.empty())
        return {std::nullopt,
                QStringLiteral("robot \"%1\" has no calibration: nothing can be sent to its servos").arg(robot.name)};
    return {std::move(t), {}};
}

int ServoTable::outOfRange(const Eigen::Ref<const Eigen::VectorXd>& q) const
{
    if (q.size() != dof())
        return 0;
    for (int j = 0; j < dof(); ++j)
        if (!std::isfinite(q[j]) || q[j] < m_lower[j] - 1e-12 || q[j] > m_upper[j] + 1e-12)
            return j;
    return -1;
}

QString ServoTable::rangeMessage(const Eigen::Ref<const Eigen::VectorXd>& q, int j) const
{
    if (q.size() != dof())
        return QStringLiteral("pose has %1 angles, the robot has %2 joints").arg(q.size()).arg(dof());
    return QStringLiteral("%1 at %2 deg is outside its calibrated range [%3, %4] deg")
        .arg(m_jointNames[j])
        .arg(q[j] / kRadPerDeg, 0, 'f', 3)
        .arg(m_lower[j] / kRadPerDeg)
        .arg(m_upper[j] / kRadPerDeg);
}

WireValue ServoTable::wire(int i, double qRad) const
{
    const ServoCalibration& c = m_channels[size_t(i)].calibration;
    const double servoDeg = (c.offsetRad + c.direction * qRad) / kRadPerDeg;
    switch (m_protocol) {
    case LinkProtocol::Maestro: return maestroTarget(servoDeg, c.pulseAt0Us, c.pulseAt180Us);
    case LinkProtocol::Ssc32: {
        WireValue w = pwmPulseUs(servoDeg, c.pulseAt0Us, c.pulseAt180Us);
        if (w.ok() && (w.value < ssc32::kMinPulseUs || w.value > ssc32::kMaxPulseUs))
            return {0, QStringLiteral("pulse %1 us is outside the SSC-32's 500-2500 us").arg(w.value)};
        return w;
    }
    case LinkProtocol::Dxl1: return dxlAxCounts(servoDeg);
    case LinkProtocol::Dxl2: return dxlXCounts(servoDeg);
    case LinkProtocol::Text: return servoWireValue(c, servoDeg);
    }
    return {0, QStringLiteral("unknown protocol")};
}

double ServoTable::jointFromWire(int i, long long value) const
{
    const ServoCalibration& c = m_channels[size_t(i)].calibration;
    double servoDeg = 0.0;
    switch (m_protocol) {
    case LinkProtocol::Maestro: servoDeg = servoDegFromMaestroTarget(int(value), c.pulseAt0Us, c.pulseAt180Us); break;
    case LinkProtocol::Dxl1: servoDeg = servoDegFromDxlAxCounts(int(value)); break;
    case LinkProtocol::Dxl2: servoDeg = servoDegFromDxlXCounts(int(value)); break;
    case LinkProtocol::Ssc32:
        servoDeg = (double(value) - c.pulseAt0Us) * 180.0 / (c.pulseAt180Us - c.pulseAt0Us);
        break;
    case LinkProtocol::Text: servoDeg = double(value); break;
    }
    return (servoDeg * kRadPerDeg - c.offsetRad) / c.direction;
}

double ServoTable::wirePerRad(int i) const
{
    const ServoCalibration& c = m_channels[size_t(i)].calibration;
    double perServoDeg = 0.0;
    switch (m_protocol) {
    case LinkProtocol::Maestro: perServoDeg = 4.0 * (c.pulseAt180Us - c.pulseAt0Us) / 180.0; break;
    case LinkProtocol::Ssc32: perServoDeg = (c.pulseAt180Us - c.pulseAt0Us) / 180.0; break;
    case LinkProtocol::Dxl1: perServoDeg = 1023.0 / 300.0; break;
    case LinkProtocol::Dxl2: perServoDeg = 4096.0 / 360.0; break;
    case LinkProtocol::Text: return 0.0;
    }
    return std::abs(perServoDeg) / kRadPerDeg;  // |direction| = 1
}

int ServoTable::channelOfJoint(int joint) const
{
    for (int i = 0; i < size(); ++i)
        if (m_channels[size_t(i)].joint == joint)
            return i;
    return -1;
}

}  // namespace gs
