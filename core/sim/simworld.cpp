#include "sim/simworld.h"

#include "sim/simworldengine.h"

#include <cmath>

namespace gs {

SimWorld::SimWorld(double lengthScale, double gravity, double timeStep, int velocityIterations, int positionIterations)
    : SimWorld(SimEngine::Box2D, lengthScale, gravity, timeStep, velocityIterations, positionIterations)
{
}

SimWorld::SimWorld(SimEngine engine, double lengthScale, double gravity, double timeStep, int velocityIterations,
                   int positionIterations)
    : SimWorld(engine, SimWorldKind::Sagittal, lengthScale, gravity, timeStep, velocityIterations, positionIterations)
{
}

SimWorld::SimWorld(SimEngine engine, SimWorldKind world, double lengthScale, double gravity, double timeStep,
                   int velocityIterations, int positionIterations)
    : m(engine == SimEngine::MuJoCo
            ? makeMujocoEngine(gravity, timeStep, world == SimWorldKind::Free)
            : makeBox2DEngine(lengthScale, gravity, timeStep, velocityIterations, positionIterations))
    , m_engine(engine)
    , m_scale(lengthScale)
    , m_dt(timeStep)
{
}

SimWorld::~SimWorld() = default;

double SimWorld::skin(SimEngine engine, double lengthScale)
{
    return engine == SimEngine::MuJoCo ? 0.0 : skin(lengthScale);
}
double SimWorld::slop(SimEngine engine, double lengthScale)
{
    return engine == SimEngine::MuJoCo ? 0.0 : slop(lengthScale);
}

bool SimWorld::representable(const BodySpec& spec, SimEngine engine, double lengthScale)
{
    if (engine == SimEngine::Box2D)
        return representable(spec, lengthScale);
    constexpr double kMinVal = 1e-15;  // MuJoCo's mjMINVAL: its compiler refuses a moving body's mass or inertia below
    const auto ok = [](double v) { return std::isfinite(v) && v > kMinVal && v < 1e15; };
    return ok(spec.mass) && ok(spec.inertia) && spec.com.allFinite() && spec.position.allFinite() &&
           std::isfinite(spec.angle);
}

void SimWorld::addGround(double x0, double x1, double friction) { m->addGround(x0, x1, friction); }
int SimWorld::addBody(const BodySpec& spec) { return m->addBody(spec); }
int SimWorld::addBox(int body, double x0, double x1, double y0, double y1, double friction)
{
    return m->addBox(body, x0, x1, y0, y1, friction);
}
int SimWorld::addRevolute(int bodyA, int bodyB, const Eigen::Vector2d& anchor, double angleNow, double lower,
                          double upper, bool limit)
{
    return m->addRevolute(bodyA, bodyB, anchor, angleNow, lower, upper, limit);
}
void SimWorld::setMotor(int joint, double speed, double maxTorque) { m->setMotor(joint, speed, maxTorque, 0.0); }
void SimWorld::setMotor(int joint, double speed, double maxTorque, double damping)
{
    m->setMotor(joint, speed, maxTorque, damping);
}
double SimWorld::jointAngle(int joint) const { return m->jointAngle(joint); }
double SimWorld::jointSpeed(int joint) const { return m->jointSpeed(joint); }
double SimWorld::motorTorque(int joint) const { return m->motorTorque(joint); }
void SimWorld::step() { m->step(); }
void SimWorld::findContacts() { m->findContacts(); }
Eigen::Vector2d SimWorld::position(int body) const { return m->position(body); }
double SimWorld::angle(int body) const { return m->angle(body); }
Eigen::Vector2d SimWorld::centreOfMass(int body) const { return m->centreOfMass(body); }
Eigen::Vector2d SimWorld::velocity(int body) const { return m->velocity(body); }
double SimWorld::angularVelocity(int body) const { return m->angularVelocity(body); }
Eigen::Vector2d SimWorld::worldPoint(int body, const Eigen::Vector2d& local) const
{
    return m->worldPoint(body, local);
}
Eigen::Vector2d SimWorld::localPoint(int body, const Eigen::Vector2d& world) const
{
    return m->localPoint(body, world);
}
void SimWorld::applyForce(int body, const Eigen::Vector2d& force, const Eigen::Vector2d& point)
{
    m->applyForce(body, force, point);
}
int SimWorld::groundContacts(std::span<Contact> out) const { return m->groundContacts(out); }
QString SimWorld::warning() const { return m->warning(); }
double SimWorld::lateral(int body) const { return m->lateral(body); }
double SimWorld::roll(int body) const { return m->roll(body); }

}  // namespace gs
