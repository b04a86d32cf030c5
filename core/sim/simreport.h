#pragma once
// What a simulated walk reports (docs/simulation.md): per frame the simulated pose and what it did against the plan,
// per run whether it walked or fell and how its feet, torso, servos, COM and ZMP fared. SI units and radians.

#include "gait/walkplan.h"
#include "kinematics/kinematicmodel.h"
#include "sim/servomodel.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <vector>

namespace gs {

using Vector6d = Eigen::Matrix<double, 6, 1>;  ///< one value per joint, left_hip .. right_ankle

/// The simulation at one of the gait's frame times (the engine step nearest to it).
struct SimFrame {
    double time = 0.0;                           ///< s, the gait frame's time
    GaitPhase phase = GaitPhase::DoubleSupport;  ///< the plan's
    Side stance = Side::Left;                    ///< the plan's stance foot: `pose` is in its role order
    Vector6d angles = Vector6d::Zero();          ///< rad, simulated joint angles
    Vector6d targets = Vector6d::Zero();         ///< rad, the servos' targets (the gait's, within the limits)
    /// N m the servos applied (on the child body, counter-clockwise positive), mean since the last frame
    Vector6d torques = Vector6d::Zero();
    /// The simulated pose in BipedModel's point and angle order for `stance` (hip, torso_top, stance_*, swing_*,
    /// left_*, right_*, com; torso_pitch, left_sole, right_sole, stance_sole, swing_sole): draw it with
    /// BipedModel(robot.biped, stance) like a planned pose.
    KinematicModel::Pose pose;
    Eigen::Vector2d com = Eigen::Vector2d::Zero();      ///< m, simulated
    Eigen::Vector2d planCom = Eigen::Vector2d::Zero();  ///< m, the planned angles' COM by forward kinematics
    /// m, x of the centre of pressure of the ground's force on the soles, averaged over the steps since the last
    /// frame (the ZMP on flat ground); NaN when no sole bore load.
    double zmp = std::numeric_limits<double>::quiet_NaN();
    double planZmp = 0.0;          ///< m, cart-table ZMP of the planned COM
    double stanceFootX = 0.0;      ///< m, x of the simulated stance foot's sole point under the ankle
    double planStanceFootX = 0.0;  ///< m, the plan's (the gait frame's stance_foot_x)
    Eigen::Vector2d groundForce = Eigen::Vector2d::Zero();  ///< N on the robot, mean since the last frame
    /// left, right sole on the ground: bearing at least 1% of the robot's weight after the frame's step
    std::array<bool, 2> contact{};
    std::array<double, 2> soleLoad{};   ///< N, left and right, the ground's vertical push, mean since the last frame
    std::array<bool, 2> plannedDown{};  ///< left, right: the plan has the foot on the ground
    double comError = 0.0;              ///< m, |com - planCom|
    double trackingError = 0.0;         ///< rad, the largest |target - angle| of the six joints
};

enum class FallReason { None, TorsoLow, PartTouched };
/// Left and Right only in MuJoCo's free world: the torso rolled further than it pitched.
enum class FallDirection { None, Forward, Backward, Left, Right };
QString fallReasonName(FallReason r);        ///< "none", "torso_low", "part_touched"
QString fallDirectionName(FallDirection d);  ///< "none", "forward", "backward", "left", "right"

struct SimJointReport {
    ServoSpec servo;
    /// N m, largest |torque| averaged over a frame's interval (what the servo delivered; an impact's instantaneous
    /// peak depends on the engine's time step, its impulse does not)
    double maxTorque = 0.0;
    double maxTorqueTime = 0.0;  ///< s, the frame's
    double peakTorque = 0.0;     ///< N m, largest |torque| of any single engine step
    /// s spent at the stall torque: the servo was asked for more than it has (the engine's motor hit its bound).
    double saturatedTime = 0.0;
    double firstSaturation = std::numeric_limits<double>::quiet_NaN();  ///< s
    double rmsError = 0.0, maxError = 0.0;                              ///< rad, target - angle, over the steps
    double maxErrorTime = 0.0;                                          ///< s
    double maxSpeed = 0.0;                                              ///< rad/s, largest |joint speed|
    /// J, the servo's mechanical work over the walk (settling excluded, to the fall): the sum over engine steps of
    /// |torque x joint speed| x time step, both at the step's end.
    double work = 0.0;
    bool overStall() const { return saturatedTime > 0.0; }
};

struct SimStepReport {
    int step = 0;  ///< the plan's step number (1..N)
    Side stance = Side::Left;
    /// m, how far the stance sole point (under the ankle) travelled along x during the step's single support
    /// (largest minus smallest x).
    double slip = 0.0;
};

/// A sole is on the ground when it bears at least 1% of the robot's weight.
struct SimFootReport {
    double offWhilePlannedDown = 0.0;  ///< s the sole was not on the ground while the plan had the foot down
    double onWhilePlannedUp = 0.0;     ///< s the sole was on the ground while the plan had it in the air (dragging)
};

/// One question of the verdict (simverdict.h): its value against its limit, both in `unit`.
struct SimCheck {
    QString name;  ///< "upright", "distance", "tracking", "stall_torque", "feet_down", "no_fall"
    double value = 0;
    double limit = 0;
    QString unit;  ///< "deg", "share", "s"
    bool met = false;
    QString detail;  ///< one line: what was measured, which servo or foot
};

/// Statistics run from the start of the settling (negative times: the walk's clock starts at its first frame) to the
/// fall or the end; the COM and ZMP errors and the frame-averaged torques over the frames recorded before the fall.
struct SimReport {
    bool fell = false;
    double fallTime = std::numeric_limits<double>::quiet_NaN();  ///< s, the gait's clock (negative: while settling)
    FallReason fallReason = FallReason::None;
    FallDirection fallDirection = FallDirection::None;  ///< where the COM was against the feet's midpoint
    QString fallPart;            ///< the body that touched (SimRobot::bodyName), or "hip" for TorsoLow
    double fallHipHeight = 0.0;  ///< m, the hip height below which the robot has fallen

    double duration = 0.0;              ///< s, the walk's simulated time (first to last frame)
    long long engineSteps = 0;          ///< settling included
    std::array<SimFootReport, 2> feet;  ///< left, right
    double distance = 0.0;              ///< m, simulated COM x at the end (or the fall) minus at the first frame
    double plannedDistance = 0.0;       ///< m, the same for the planned COM (to the same time)
    double plannedWalkDistance = 0.0;   ///< m, the planned COM's x at the last frame minus at the first
    double endTorsoPitch = 0.0;         ///< rad, signed, at the end (or the fall)
    double maxTorsoPitch = 0.0;         ///< rad, signed, largest |torso pitch| (positive leaning back)
    double maxTorsoPitchTime = 0.0;
    /// rad, signed, largest |torso roll| (positive: its left side up); 0 outside MuJoCo's free world
    double maxTorsoRoll = 0.0;
    double planMaxTorsoPitch = 0.0;  ///< rad, signed, the plan's largest |torso pitch|
    std::vector<SimStepReport> steps;
    double maxSlip = 0.0;                ///< m
    std::vector<SimJointReport> joints;  ///< left_hip .. right_ankle
    /// m, over frames: simulated against planned, both seen from their stance foot (the sole point under its
    /// ankle), so steps that land short or long do not add up
    double maxComError = 0.0, rmsComError = 0.0;
    double maxZmpError = 0.0, rmsZmpError = 0.0;            ///< m, the same over frames with a ZMP
    double maxComErrorWorld = 0.0, rmsComErrorWorld = 0.0;  ///< m, in the world
    double maxZmpErrorWorld = 0.0, rmsZmpErrorWorld = 0.0;  ///< m, in the world
    int zmpFrames = 0;
    double wallMs = 0.0;  ///< wall time of the run (never written to files: they are bit-for-bit repeatable)

    bool overStall() const
    {
        for (const SimJointReport& j : joints)
            if (j.overStall())
                return true;
        return false;
    }
    /// The verdict (simChecks()): set by the simulator from SimSettings::verdict; empty for a cancelled run.
    std::vector<SimCheck> checks;
    bool walked() const { return !fell; }
    /// Every check met (and there are checks: a report without a verdict is not ok).
    bool ok() const
    {
        if (checks.empty())
            return false;
        for (const SimCheck& c : checks)
            if (!c.met)
                return false;
        return true;
    }
};

}  // namespace gs
