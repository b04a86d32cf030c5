#pragma once
// The robot's calibration prepared for one wire protocol: per calibrated joint its servo ID or channel, the mapping
// servo_deg = offset + direction * joint, its range and its speed limit; checked once when built, then used per
// frame without allocating (the range check and the unit conversions of servounits.h).

#include "kinematics/robotdescription.h"
#include "link/linkprotocol.h"
#include "link/servounits.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace gs {

struct ServoChannel {
    int joint = 0;  ///< index in the model's joint vector
    QString jointName;
    ServoCalibration calibration;
};

struct ServoTableBuild;

class ServoTable {
public:
    /// Checks the robot's calibration against the protocol: families match, IDs in range and unique, every joint
    /// range maps inside the family's range (and the SSC-32's 500-2500 us), speeds positive. `maxId`: the highest
    /// servo id, -1 for the protocol's own (protocolMaxId); the export's pwm servos are a board's pins, not SSC-32
    /// channels, and the board's own limit is checked there.
    static ServoTableBuild build(const RobotDescription& robot, LinkProtocol protocol, int maxId = -1);

    LinkProtocol protocol() const { return m_protocol; }
    int dof() const { return int(m_jointNames.size()); }
    const QStringList& jointNames() const { return m_jointNames; }
    int size() const { return int(m_channels.size()); }
    const ServoChannel& channel(int i) const { return m_channels[size_t(i)]; }
    /// Per joint, radians: the calibrated range (the model's joint limits for joints without calibration).
    const Eigen::VectorXd& lower() const { return m_lower; }
    const Eigen::VectorXd& upper() const { return m_upper; }
    /// Per joint, rad/s: the calibrated servo speed (infinity for joints without calibration).
    const Eigen::VectorXd& maxSpeed() const { return m_maxSpeed; }

    /// -1 when every joint of `q` (dof() angles, radians) is finite and within its range, else the first joint that
    /// is not. No allocation.
    int outOfRange(const Eigen::Ref<const Eigen::VectorXd>& q) const;
    /// The sentence for the log: "left_knee at 12.000 deg is outside its calibrated range [-130, 0] deg".
    QString rangeMessage(const Eigen::Ref<const Eigen::VectorXd>& q, int joint) const;
    /// The protocol's number for channel i at joint angle `qRad`: pulse us (SSC-32), quarter-us (Maestro) or counts.
    WireValue wire(int i, double qRad) const;
    /// Back from a read: the joint angle (radians) channel i's servo reports.
    double jointFromWire(int i, long long value) const;
    /// Wire units per joint radian on channel i (the slope of wire()); 0 for text, which is not quantised.
    double wirePerRad(int i) const;
    /// The channel that drives joint j, or -1 (a joint without calibration).
    int channelOfJoint(int joint) const;

private:
    LinkProtocol m_protocol = LinkProtocol::Text;
    QStringList m_jointNames;
    std::vector<ServoChannel> m_channels;
    Eigen::VectorXd m_lower, m_upper, m_maxSpeed;
};

struct ServoTableBuild {
    std::optional<ServoTable> table;
    QString error;  ///< why this robot cannot be driven over this protocol
};

}  // namespace gs
