#pragma once
// The robot's joints, in one place: their names and the order every angle vector, servo table, file column, report
// and field uses. Everything else asks here (or a robot, jointNames()), never keeps a list of its own.

#include "kinematics/robotdescription.h"

#include <QStringList>

#include <array>

namespace gs {

/// The biped's joints in robot order: the left leg's hip, knee and ankle, then the right leg's.
inline constexpr std::array<const char*, 6> kBipedJointNames = {"left_hip",  "left_knee",  "left_ankle",
                                                                "right_hip", "right_knee", "right_ankle"};
inline constexpr int kBipedJointCount = int(kBipedJointNames.size());

/// The index of `name` in kBipedJointNames, or -1.
inline int bipedJointIndex(const QString& name)
{
    for (int j = 0; j < kBipedJointCount; ++j)
        if (name == QLatin1String(kBipedJointNames[size_t(j)]))
            return j;
    return -1;
}

/// The joints `robot` commands, in robot order: a chain's link joints, or the biped's six.
inline QStringList jointNames(const RobotDescription& robot)
{
    QStringList out;
    if (robot.type == RobotType::Chain)
        for (const ChainLink& l : robot.chain.links)
            out << l.joint.name;
    else
        for (const char* j : kBipedJointNames)
            out << QLatin1String(j);
    return out;
}

}  // namespace gs
