#pragma once
// From solved joint angles to servo commands, through the robot file's calibration:
//   servo_deg = offset_deg + direction * joint_deg
// A command is refused, whole, when any joint lies outside its calibrated range: a robot is never commanded
// outside its calibrated limits. Pure function: the serial link only moves the bytes it returns.

#include "kinematics/kinematicmodel.h"
#include "kinematics/robotdescription.h"

#include <Eigen/Core>
#include <QString>

#include <optional>
#include <vector>

namespace gs {

struct ServoCommand {
    int servoId = 0;
    double servoDeg = 0.0;
};

struct ServoCommands {
    std::vector<ServoCommand> commands;  ///< one per calibrated joint, in joint order
    QString error;                       ///< why nothing may be sent (then commands is empty)
};

/// `q`: the model's joint vector, radians. Joints without calibration are not commanded; a robot without any
/// calibration cannot be commanded at all.
ServoCommands servoCommands(const RobotDescription& robot, const KinematicModel& model, const Eigen::VectorXd& q);

}  // namespace gs
