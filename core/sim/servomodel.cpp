#include "sim/servomodel.h"
#include "kinematics/jointtable.h"

namespace gs {

QString servoSourceName(ServoSource s)
{
    switch (s) {
    case ServoSource::Calibration: return QStringLiteral("calibration");
    case ServoSource::Default: return QStringLiteral("default");
    case ServoSource::Override: return QStringLiteral("override");
    }
    return QString();
}

std::vector<ServoSpec> servoSpecs(const RobotDescription& robot, const ServoSettings& settings)
{
    std::vector<ServoSpec> out;
    for (size_t j = 0; j < kBipedJointNames.size(); ++j) {
        ServoSpec s;
        s.joint = QLatin1String(kBipedJointNames[j]);
        s.maxSpeed = settings.maxSpeed;
        s.stallTorque = settings.stallTorque;
        for (const ServoCalibration& c : robot.calibration)
            if (c.joint == s.joint) {
                s.maxSpeed = c.maxSpeed;
                s.stallTorque = c.stallTorque;
                s.speedFrom = s.torqueFrom = ServoSource::Calibration;
            }
        if (settings.maxSpeedOverride[j]) {
            s.maxSpeed = *settings.maxSpeedOverride[j];
            s.speedFrom = ServoSource::Override;
        }
        if (settings.stallTorqueOverride[j]) {
            s.stallTorque = *settings.stallTorqueOverride[j];
            s.torqueFrom = ServoSource::Override;
        }
        out.push_back(s);
    }
    return out;
}

}  // namespace gs
