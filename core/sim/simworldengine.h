#pragma once
// The engine behind a SimWorld: core/sim's own header, included only by simworld*.cpp. Every method takes and
// returns SI, as SimWorld's (simworld.h says what each means); no engine type appears here.

#include "sim/simworld.h"

#include <memory>

namespace gs {

struct SimWorld::Engine {
    virtual ~Engine() = default;
    virtual void addGround(double x0, double x1, double friction) = 0;
    virtual int addBody(const BodySpec& spec) = 0;
    virtual int addBox(int body, double x0, double x1, double y0, double y1, double friction) = 0;
    virtual int addRevolute(int bodyA, int bodyB, const Eigen::Vector2d& anchor, double angleNow, double lower,
                            double upper, bool limit) = 0;
    /// `damping` 0: not given (SimWorld::setMotor).
    virtual void setMotor(int joint, double speed, double maxTorque, double damping) = 0;
    virtual double jointAngle(int joint) = 0;
    virtual double jointSpeed(int joint) = 0;
    virtual double motorTorque(int joint) = 0;
    virtual void step() = 0;
    virtual void findContacts() = 0;
    virtual Eigen::Vector2d position(int body) = 0;
    virtual double angle(int body) = 0;
    virtual Eigen::Vector2d centreOfMass(int body) = 0;
    virtual Eigen::Vector2d velocity(int body) = 0;
    virtual double angularVelocity(int body) = 0;
    virtual Eigen::Vector2d worldPoint(int body, const Eigen::Vector2d& local) = 0;
    virtual Eigen::Vector2d localPoint(int body, const Eigen::Vector2d& world) = 0;
    virtual void applyForce(int body, const Eigen::Vector2d& force, const Eigen::Vector2d& point) = 0;
    virtual int groundContacts(std::span<Contact> out) = 0;
    virtual QString warning() const { return QString(); }
    virtual double lateral(int) { return 0.0; }
    virtual double roll(int) { return 0.0; }
};

/// simworldbox2d.cpp: Box2D 2.4 at `lengthScale` engine units per metre.
std::unique_ptr<SimWorld::Engine> makeBox2DEngine(double lengthScale, double gravity, double timeStep,
                                                  int velocityIterations, int positionIterations);
/// simworldmujoco.cpp: MuJoCo 2.2's sagittal world, or with `free` the free one.
std::unique_ptr<SimWorld::Engine> makeMujocoEngine(double gravity, double timeStep, bool free);

}  // namespace gs
