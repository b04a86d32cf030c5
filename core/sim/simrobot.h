#pragma once
// The biped as rigid bodies in a SimWorld (docs/simulation.md): torso, thighs, shanks and feet with the robot
// file's masses and centres of mass, point masses added to the body they sit on, revolute joints at the hip, knees
// and ankles with the file's limits.
//
// Body frames: the origin at the proximal joint (torso and thighs: the hip; shank: the knee; foot: the ankle) and
// the x axis along the segment (torso hip -> top, thigh hip -> knee, shank knee -> ankle, foot heel -> toe), so a
// body's angle is its segment's absolute direction (docs/conventions.md) and every joint angle is angle(child) -
// angle(parent) less a constant: exactly the model's q.
//
// Rotational inertia about each segment's centre of mass: torso, thigh and shank a uniform thin rod of the
// segment's length, m L^2 / 12; the foot a uniform box of the sole's length by the ankle height,
// m ((heel + toe)^2 + ankle_height^2) / 12; a point mass adds m d^2 about the body's combined centre of mass.
// A point mass at a joint belongs to the body above it (hip: torso, knee: thigh, ankle: shank; foot, toe, heel:
// foot).
//
// Contact shapes: the foot is the box from heel to toe and from the sole up to the ankle axis (its bottom face is
// the sole); the torso, thighs and shanks are boxes of their length and SimSettings::contactWidth, there only to
// tell that something else touched the ground.

#include "kinematics/bipedmodel.h"
#include "sim/simsettings.h"
#include "sim/simworld.h"

#include <array>

namespace gs {

class SimRobot {
public:
    enum Body { Torso, LeftThigh, LeftShank, LeftFoot, RightThigh, RightShank, RightFoot, BodyCount };
    enum Point { Knee, Ankle, Foot, Toe, Heel };  ///< per leg; Foot is the sole point under the ankle

    /// Empty when the robot can be simulated with these settings, else a message naming the field: every body
    /// needs mass and rotational inertia, and every shape must be thicker than the engine's polygon skin.
    static QString check(const RobotDescription& robot, const SimSettings& settings);
    static QString bodyName(Body b);  ///< "torso", "left_thigh", ..., "right_foot"

    /// A body's mass, centre of mass (its frame) and rotational inertia about that centre, point masses included.
    struct BodyMass {
        double mass = 0.0;                              ///< kg
        Eigen::Vector2d com = Eigen::Vector2d::Zero();  ///< m, body frame
        double inertia = 0.0;                           ///< kg m^2 about com
    };
    static BodyMass bodyMass(const BipedDescription& robot, Body b);

    /// Builds the robot in `world` posed at `q` (rad, joint order of the model) by the model's forward kinematics,
    /// rooted at `stance` with its sole flat at (stanceX, 0), sunk by half the engine's linear slop (0.25 mm at
    /// length scale 10), where a resting contact settles. check() must have passed.
    SimRobot(SimWorld& world, const RobotDescription& robot, const SimSettings& settings, const Eigen::VectorXd& q,
             Side stance, double stanceX);

    const BipedDescription& description() const { return m_desc; }
    double totalMass() const { return m_mass; }  ///< kg, point masses included
    int joint(int j) const { return m_joints[size_t(j)]; }
    /// The body of a world body index, or -1 when it is not the robot's.
    int bodyOf(int worldBody) const;

    double jointAngle(int j) const { return m_world.jointAngle(m_joints[size_t(j)]); }  ///< rad
    double jointSpeed(int j) const { return m_world.jointSpeed(m_joints[size_t(j)]); }  ///< rad/s
    Eigen::Vector2d com() const;                                                        ///< m
    Eigen::Vector2d hip() const { return m_world.position(m_bodies[Torso]); }
    Eigen::Vector2d torsoTop() const;
    /// Torso axis from vertical, rad in (-pi, pi]: 0 upright, positive leaning back (as the model's torso_pitch).
    double torsoPitch() const;
    /// The torso's roll, rad (positive: its left side up); 0 outside MuJoCo's free world. In the free world the legs
    /// hang SimSettings::hipWidth apart, left at +y.
    double torsoRoll() const { return m_world.roll(m_bodies[Torso]); }
    Eigen::Vector2d point(Side leg, Point p) const;  ///< m, world
    double soleAngle(Side leg) const;                ///< rad in (-pi, pi], sole from horizontal, toes up positive
    /// The pose in the model's point and angle order (BipedModel rooted at `stance`), so it draws like a planned
    /// pose. `out` is resized only when its sizes are wrong.
    void pose(Side stance, KinematicModel::Pose& out) const;

private:
    SimWorld& m_world;
    BipedDescription m_desc;
    double m_mass = 0.0;
    std::array<int, BodyCount> m_bodies{};
    std::array<double, BodyCount> m_bodyMass{};  ///< kg, point masses included
    std::array<int, 6> m_joints{};
};

}  // namespace gs
