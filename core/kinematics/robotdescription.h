#pragma once
// What a robot is, as read from a robot file: plain values, SI units, radians.

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace gs {

struct JointSpec {
    QString name;
    double minRad = 0.0;
    double maxRad = 0.0;
    bool operator==(const JointSpec&) const = default;
};

/// A mass fixed at a named point of the model (a servo body, a battery).
struct PointMass {
    QString name;
    QString at;         ///< name of the model point it sits on
    double mass = 0.0;  ///< kg
    bool operator==(const PointMass&) const = default;
};

/// One link of a plain serial chain: the joint at its start, then the link.
struct ChainLink {
    double length = 0.0;     ///< m, > 0
    double mass = 0.0;       ///< kg, >= 0
    double comOffset = 0.0;  ///< m from the joint along the link
    JointSpec joint;
    bool operator==(const ChainLink&) const = default;
};

struct ChainDescription {
    Eigen::Vector2d base = Eigen::Vector2d::Zero();  ///< m, world frame
    std::vector<ChainLink> links;
    std::vector<PointMass> pointMasses;
    bool operator==(const ChainDescription&) const = default;
};

/// A straight segment: length along its axis, mass, COM offset along the axis from its proximal joint.
struct Segment {
    double length = 0.0;     ///< m
    double mass = 0.0;       ///< kg
    double comOffset = 0.0;  ///< m from the proximal joint
    bool operator==(const Segment&) const = default;
};

/// The foot: a flat sole under the ankle.
struct FootSpec {
    double ankleHeight = 0.0;                       ///< m, ankle axis above the sole
    double heel = 0.0;                              ///< m, sole behind the ankle
    double toe = 0.0;                               ///< m, sole in front of the ankle
    double mass = 0.0;                              ///< kg
    Eigen::Vector2d com = Eigen::Vector2d::Zero();  ///< m, (forward, up) from the sole point under the ankle
    bool operator==(const FootSpec&) const = default;
};

/// A planar biped in the sagittal plane: torso on the hip, two identical legs of hip, knee and ankle.
/// Joint order everywhere: kinematics/jointtable.h (kBipedJointNames).
struct BipedDescription {
    Segment torso;  ///< from the hip up
    Segment thigh;  ///< hip to knee
    Segment shank;  ///< knee to ankle
    FootSpec foot;
    JointSpec hip, knee, ankle;  ///< limits shared by both legs (names are per leg in the model)
    std::vector<PointMass> pointMasses;
    bool operator==(const BipedDescription&) const = default;
};

/// The servo family a calibrated joint drives: what its numbers mean on the wire (core/link/servounits.h).
/// File names of the servo families, in enum order.
inline constexpr const char* kServoFamilyNames[] = {"pwm", "dxl_ax", "dxl_x"};
enum class ServoFamily {
    Pwm,    ///< hobby servo: a pulse width, pulseAt0Us at servo 0 degrees, pulseAt180Us at 180 (SSC-32, Maestro)
    DxlAx,  ///< Dynamixel protocol 1.0 (AX/MX in 1.0 mode): 0-1023 over 0-300 degrees
    DxlX,   ///< Dynamixel protocol 2.0 (X series): 0-4095 over 0-360 degrees
};

/// How a joint maps to a servo: servo_deg = offset_deg + direction * joint_deg,
/// and the servo is never commanded outside [min, max] (joint angles, radians).
struct ServoCalibration {
    QString joint;
    int servoId = 0;
    double offsetRad = 0.0;
    int direction = 1;
    double minRad = 0.0;
    double maxRad = 0.0;
    ServoFamily family = ServoFamily::Pwm;
    double pulseAt0Us = 500.0;            ///< Pwm: pulse width at servo 0 degrees, microseconds
    double pulseAt180Us = 2500.0;         ///< Pwm: pulse width at servo 180 degrees, microseconds
    double maxSpeed = 5.235987755982988;  ///< rad/s the servo may turn (300 deg/s); faster steps are slowed
    double stallTorque = 1.5;             ///< N m the servo can hold (AX-12A class at 12 V)
    bool operator==(const ServoCalibration&) const = default;
};

enum class RobotType { Chain, Biped };

struct RobotDescription {
    QString name;
    QString source;  ///< free text: where the numbers come from
    RobotType type = RobotType::Chain;
    ChainDescription chain;  ///< when type == Chain
    BipedDescription biped;  ///< when type == Biped
    std::vector<ServoCalibration> calibration;
    bool operator==(const RobotDescription&) const = default;
};

}  // namespace gs
