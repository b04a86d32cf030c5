#pragma once
// A planar rigid-body world in SI units, over one of two engines (SimEngine, docs/simulation.md#engines); nothing
// outside core/sim sees either engine's types. Everything here takes and returns SI (m, kg, s, N, N m, rad).
//
// Box2D (2.4, simworldbox2d.cpp) works in its own length units: every length goes in multiplied by the length scale
// s, so gravity is s g, inertias s^2 I and torques s^2 tau; mass and time are not scaled.
//
// MuJoCo (2.2, simworldmujoco.cpp) builds the same world as a sagittal ("boom") model: the plane's x, y are the
// model's x and z, angles turn about the model's -y axis, and every body with no joint to a parent gets a planar
// root (slide x, slide z, hinge), so nothing leaves the plane. The model is compiled (MJCF through a virtual file
// system) at the first step, findContacts() or query: every add*() comes before. Its contacts are soft (a resting
// body sinks by under a micrometre) and it ignores the length scale and the iteration counts.
//
// Box2D's bodies carry the mass, centre of mass and rotational inertia they are given (their shapes have no density).
// Shapes are boxes whose outer surface lies exactly where asked: Box2D's polygon skin (b2_polygonRadius) is
// taken off the box. All of the robot's shapes share one collision group, so they touch only the ground. At rest a
// shape sinks into the ground by up to Box2D's linear slop (5 mm / s). Sleeping and continuous collision are off.

#include "sim/simsettings.h"

#include <Eigen/Core>

#include <memory>
#include <span>

namespace gs {

class SimWorld {
public:
    /// `gravity` m/s^2 (downward positive), `timeStep` s. Box2D.
    SimWorld(double lengthScale, double gravity, double timeStep, int velocityIterations, int positionIterations);
    /// The same in the engine chosen.
    SimWorld(SimEngine engine, double lengthScale, double gravity, double timeStep, int velocityIterations,
             int positionIterations);
    /// The same in one of MuJoCo's worlds: free gives every root body a free joint (six degrees of freedom) instead
    /// of the planar root, so it can roll, yaw and drift across the plane.
    SimWorld(SimEngine engine, SimWorldKind world, double lengthScale, double gravity, double timeStep,
             int velocityIterations, int positionIterations);
    ~SimWorld();
    SimWorld(const SimWorld&) = delete;
    SimWorld& operator=(const SimWorld&) = delete;

    /// m: Box2D's polygon skin (b2_polygonRadius) and linear slop (b2_linearSlop) at a length scale. A box must be
    /// thicker than two skins; a resting contact sinks by about the slop.
    static double skin(double lengthScale);
    static double slop(double lengthScale);
    /// The same for an engine: MuJoCo's boxes have no skin and it has no slop (0).
    static double skin(SimEngine engine, double lengthScale);
    static double slop(SimEngine engine, double lengthScale);

    SimEngine engine() const { return m_engine; }
    double lengthScale() const { return m_scale; }
    double timeStep() const { return m_dt; }

    /// The ground: a static box whose top is y = 0 over [x0, x1] (m), with its Coulomb friction coefficient.
    /// Box2D combines two friction coefficients as sqrt(a b): give the robot's shapes the same value.
    void addGround(double x0, double x1, double friction);

    struct BodySpec {
        Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, the body's origin in the world
        double angle = 0.0;                                  ///< rad, its x axis from the world's +x
        double mass = 0.0;                                   ///< kg, > 0
        Eigen::Vector2d com = Eigen::Vector2d::Zero();       ///< m, centre of mass in the body's frame
        double inertia = 0.0;                                ///< kg m^2 about the centre of mass, > 0
        /// m across the plane (MuJoCo's y), where the body's frame sits: MuJoCo only (Box2D's world has no across).
        double lateral = 0.0;
    };
    /// Whether Box2D can take the body's mass data at this length scale: mass and inertia (and their inverses)
    /// finite and positive in float, the pose finite. addBody() throws std::invalid_argument otherwise.
    static bool representable(const BodySpec& spec, double lengthScale);
    /// The same for an engine: MuJoCo's (double) mass and inertia must be finite and above its mjMINVAL (1e-15).
    static bool representable(const BodySpec& spec, SimEngine engine, double lengthScale);
    /// A dynamic body; returns its index (0, 1, ...), which its contacts carry (Contact::body). Inside the engine
    /// the body's origin is its centre of mass (so Box2D is given the inertia about it and never subtracts m |c|^2
    /// in float); every point given or returned here is in the caller's frame, origin `position`.
    int addBody(const BodySpec& spec);
    /// A box in the body's frame, x in [x0, x1], y in [y0, y1] (m), touching only the ground. Returns its index.
    int addBox(int body, double x0, double x1, double y0, double y1, double friction);

    /// A revolute joint at `anchor` (world, m) between body A (-1: the ground) and body B. Its angle is
    /// angle(B) - angle(A) minus a reference, chosen so that it reads `angleNow` (rad) in the present poses.
    /// Limits in the same angle, rad. The motor is off until setMotor().
    int addRevolute(int bodyA, int bodyB, const Eigen::Vector2d& anchor, double angleNow, double lower, double upper,
                    bool limit);
    /// Drives the joint toward `speed` (rad/s, B relative to A) with at most `maxTorque` (N m).
    void setMotor(int joint, double speed, double maxTorque);
    /// The same for a servo of damping D (N m s/rad, servomodel.h): MuJoCo's motor is the damper D (speed - w) at
    /// the step's end, at most maxTorque; without D it takes maxTorque / |speed - w| (the servo's D while it is not
    /// at its stall torque). Box2D's motor needs no D.
    void setMotor(int joint, double speed, double maxTorque, double damping);
    double jointAngle(int joint) const;   ///< rad
    double jointSpeed(int joint) const;   ///< rad/s
    double motorTorque(int joint) const;  ///< N m the motor applied over the last step (on B, about +z)

    void step();
    /// Finds the contacts of shapes just added without moving anything (a step of zero length), so the first real
    /// step already has them.
    void findContacts();

    Eigen::Vector2d position(int body) const;  ///< m, the body's origin
    double angle(int body) const;              ///< rad
    Eigen::Vector2d centreOfMass(int body) const;
    Eigen::Vector2d velocity(int body) const;  ///< m/s of its centre of mass
    double angularVelocity(int body) const;    ///< rad/s
    /// A point given in the body's frame (m), in the world (m).
    Eigen::Vector2d worldPoint(int body, const Eigen::Vector2d& local) const;
    Eigen::Vector2d localPoint(int body, const Eigen::Vector2d& world) const;
    /// The free world's across-the-plane figures (0 in a planar world): where the body's origin is across the plane
    /// (m), and its roll (rad, its frame's across axis from horizontal, positive lifting it).
    double lateral(int body) const;
    double roll(int body) const;
    /// A force (N) applied at a world point (m) during the next step only.
    void applyForce(int body, const Eigen::Vector2d& force, const Eigen::Vector2d& point);

    struct Contact {
        int body = -1, box = -1;
        Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< m, world
        Eigen::Vector2d force = Eigen::Vector2d::Zero();  ///< N the ground applied to the body over the last step
    };
    /// The touching ground contact points after the last step, in the engine's (deterministic) order, into `out`.
    /// Returns how many there are (more than out.size() are counted but not written). Allocates nothing.
    int groundContacts(std::span<Contact> out) const;

    /// What the engine warned of since the world was made (MuJoCo: an unstable simulation, a full contact buffer),
    /// empty when nothing; Box2D never warns.
    QString warning() const;

    /// The engine behind the world (simworldengine.h, core/sim's own).
    struct Engine;

private:
    std::unique_ptr<Engine> m;
    SimEngine m_engine;
    double m_scale, m_dt;
};

}  // namespace gs
