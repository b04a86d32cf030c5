#pragma once
// How a walk is simulated (docs/simulation.md): the engine's step and iterations, the world's length scale, the
// ground, the servo model and what counts as a fall. SI units and radians.

#include "base/fieldtable.h"
#include "kinematics/jointtable.h"

#include <QString>

#include <array>
#include <numbers>
#include <optional>

namespace gs {

/// The physics engine behind the world (docs/simulation.md#engines): Box2D's planar world, or MuJoCo's sagittal
/// world (the torso on a planar root, slide x, slide z and a hinge about the lateral axis, as on a boom).
enum class SimEngine { Box2D, MuJoCo };
/// Names in enum order, as files and the command line spell them.
inline constexpr const char* kSimEngineNames[] = {"box2d", "mujoco"};
/// MuJoCo's worlds: sagittal (the planar root) or free (a free joint at the torso, the legs `hip_width` apart, so
/// the robot can fall sideways). Box2D's world is planar.
enum class SimWorldKind { Sagittal, Free };
inline constexpr const char* kSimWorldNames[] = {"sagittal", "free"};

/// The servo model every joint follows (position control with a speed and a torque limit), and the numbers used
/// for a joint the robot file does not calibrate. A per-joint override wins over the calibration and the defaults.
struct ServoSettings {
    double maxSpeed = 300.0 * std::numbers::pi / 180.0;  ///< rad/s, joints without a calibration entry
    double stallTorque = 1.5;                            ///< N m, joints without a calibration entry (AX-12A, 12 V)
    /// 1/s: the unloaded speed per radian of error (servomodel.h). 40 1/s is a Dynamixel AX at its default
    /// compliance slope (full drive at ~7.5 degrees of error at 300 deg/s): an unloaded joint closes its error with a
    /// 25 ms time constant, and the servo holds with stallTorque * 40 / maxSpeed (11.5 N m/rad for the defaults).
    double positionGain = 40.0;
    /// Add the target's speed (from the interpolated frames) to the drive. Off: a position servo fed only
    /// positions, as the robot link drives a real one, which lags a moving target by about speed / gain.
    bool velocityFeedforward = false;
    /// Joint order left_hip .. right_ankle. Set values win over the robot file's calibration and the defaults above.
    std::array<std::optional<double>, kBipedJointCount> maxSpeedOverride;     ///< rad/s, in kBipedJointNames order
    std::array<std::optional<double>, kBipedJointCount> stallTorqueOverride;  ///< N m
};

/// The limits of the verdict's checks (SimReport::checks, docs/simulation.md), each the `sim.verdict` field of the
/// same name (simVerdictFields(), simverdict.h). SI units and radians.
struct SimVerdictSettings {
    /// rad, "upright": |torso pitch| at the end of the walk (or the fall) at most this
    double maxEndTorsoPitch = 20.0 * std::numbers::pi / 180.0;
    /// "distance": the COM's travel in the plan's direction at least this share of the plan's (whole walk)
    double minDistanceShare = 0.8;
    /// rad, "tracking": every servo's largest |target - angle| over the run (settling included) at most this
    double maxTrackingError = 15.0 * std::numbers::pi / 180.0;
    /// "stall_torque": every servo's largest frame-averaged torque below this share of its stall torque; a servo
    /// at its stall torque for any engine step counts as 1 (it was asked for more than it has)
    double maxTorqueShare = 1.0;
    /// s, "feet_down": each sole off the ground while the plan has it down for at most this long in all
    double maxFootOffTime = 0.1;
};

struct SimSettings {
    /// The engine (`sim.engine`, simFields()). MuJoCo ignores the iterations and the length scale (it works in SI,
    /// in double precision, with its own solver's defaults).
    SimEngine engine = SimEngine::Box2D;
    /// MuJoCo's world (`sim.world`); free needs sim.engine = mujoco.
    SimWorldKind world = SimWorldKind::Sagittal;
    /// m, the free world's distance across the plane between the two hip joints (the planar robot has none of its
    /// own); each leg hangs straight below its hip.
    double hipWidth = 0.06;
    /// s, fixed. With Box2D's own default iterations (8 and 3) a 0.5 ms step matches a 0.25 ms step with 200 and 50
    /// iterations to a fraction of a millimetre (docs/simulation.md); at 1 ms the stance foot slides and the walk
    /// falls short.
    double timeStep = 0.0005;
    int velocityIterations = 8;  ///< Box2D's sequential-impulse velocity iterations per step
    int positionIterations = 3;  ///< Box2D's position (non-linear Gauss-Seidel) iterations per step
    /// Engine length units per metre. Box2D is tuned for 0.1-10 units with a 5 mm slop and a 1 cm polygon skin built
    /// in; at 10 the 0.3 m robot is 3 units tall and the slop 0.5 mm. Every quantity is converted with it (lengths and
    /// gravity times s, torques and inertias times s^2); nothing that is reported depends on it (tests/tst_sim.cpp).
    double lengthScale = 10.0;
    double friction = 0.8;       ///< Coulomb coefficient between the soles (and any part) and the ground
    double settleTime = 0.5;     ///< s holding the first frame's pose before the walk's clock starts
    double contactWidth = 0.02;  ///< m, width of the torso, thigh and shank as contact shapes (no effect on mass)
    /// A fall: the hip below this fraction of the leg's length (thigh + shank + ankle height) above the ground, or
    /// any part but a sole touching the ground.
    double fallHipFraction = 0.5;
    ServoSettings servo;
    SimVerdictSettings verdict;

    /// Empty when valid; otherwise "sim.field = value: reason".
    QString validate() const;
};

/// The `sim` fields that have a field table (engine, world, hip_width_m): the command line's options and the
/// validation.
FieldTable<SimSettings> simFields();
QString simEngineName(SimEngine e);    ///< "box2d", "mujoco"
QString simWorldName(SimWorldKind w);  ///< "sagittal", "free"

}  // namespace gs
