#include "sim/simworldengine.h"

#include <box2d/box2d.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace gs {

namespace {
// The robot's shapes: one negative group, so they never collide with each other (the model is planar: the legs
// are side by side, not in one plane).
constexpr int16 kRobotGroup = -1;
}  // namespace

double SimWorld::skin(double lengthScale) { return double(b2_polygonRadius) / lengthScale; }
double SimWorld::slop(double lengthScale) { return double(b2_linearSlop) / lengthScale; }

namespace {
/// A box of world-unit extents whose outer surface (core plus Box2D's skin) is exactly the given rectangle.
b2PolygonShape skinnedBox(double x0, double x1, double y0, double y1)
{
    const double r = b2_polygonRadius;
    const double hx = 0.5 * (x1 - x0) - r, hy = 0.5 * (y1 - y0) - r;
    if (!(hx > 0.0) || !(hy > 0.0))  // the caller checks sizes against the skin (SimRobot validates the robot)
        throw std::invalid_argument("SimWorld: box thinner than Box2D's polygon skin at this length scale");
    b2PolygonShape shape;
    shape.SetAsBox(float(hx), float(hy), b2Vec2(float(0.5 * (x0 + x1)), float(0.5 * (y0 + y1))), 0.0f);
    return shape;
}
}  // namespace

/// The Box2D world (simworld.h): lengths times the scale going in, divided by it coming out.
class Box2DEngine final : public SimWorld::Engine {
public:
    Box2DEngine(double scale, double gravity, double timeStep, int velocityIterations, int positionIterations)
        : world(b2Vec2(0.0f, float(-scale * gravity)))
        , m_scale(scale)
        , m_dt(timeStep)
        , m_velocityIterations(velocityIterations)
        , m_positionIterations(positionIterations)
    {
        world.SetAllowSleeping(false);
        world.SetContinuousPhysics(false);
        world.SetWarmStarting(true);
        b2BodyDef def;
        def.type = b2_staticBody;
        ground = world.CreateBody(&def);
    }

    void addGround(double x0, double x1, double friction) override;
    int addBody(const SimWorld::BodySpec& spec) override;
    int addBox(int body, double x0, double x1, double y0, double y1, double friction) override;
    int addRevolute(int bodyA, int bodyB, const Eigen::Vector2d& anchor, double angleNow, double lower, double upper,
                    bool limit) override;
    void setMotor(int joint, double speed, double maxTorque, double damping) override;
    double jointAngle(int joint) override { return joints[size_t(joint)]->GetJointAngle(); }
    double jointSpeed(int joint) override { return joints[size_t(joint)]->GetJointSpeed(); }
    double motorTorque(int joint) override;
    void step() override { world.Step(float(m_dt), m_velocityIterations, m_positionIterations); }
    void findContacts() override { world.Step(0.0f, m_velocityIterations, m_positionIterations); }
    Eigen::Vector2d position(int body) override;
    double angle(int body) override { return bodies[size_t(body)]->GetAngle(); }
    Eigen::Vector2d centreOfMass(int body) override;
    Eigen::Vector2d velocity(int body) override;
    double angularVelocity(int body) override { return bodies[size_t(body)]->GetAngularVelocity(); }
    Eigen::Vector2d worldPoint(int body, const Eigen::Vector2d& local) override;
    Eigen::Vector2d localPoint(int body, const Eigen::Vector2d& world) override;
    void applyForce(int body, const Eigen::Vector2d& force, const Eigen::Vector2d& point) override;
    int groundContacts(std::span<SimWorld::Contact> out) override;

private:
    b2World world;
    b2Body* ground = nullptr;
    std::vector<b2Body*> bodies;
    /// Per body, engine units: where its frame's origin (the one the caller knows) lies in the engine body's frame.
    /// The engine body's origin is the centre of mass (see addBody), so this is minus the centre of mass.
    std::vector<b2Vec2> origin;
    std::vector<b2Fixture*> boxes;
    std::vector<b2RevoluteJoint*> joints;
    double m_scale, m_dt;
    int m_velocityIterations, m_positionIterations;
};

void Box2DEngine::addGround(double x0, double x1, double friction)
{
    const double s = m_scale;
    const b2PolygonShape shape = skinnedBox(x0 * s, x1 * s, -1.0 * s, 0.0);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = float(friction);
    fd.restitution = 0.0f;
    fd.density = 0.0f;
    fd.userData.pointer = 0;
    ground->CreateFixture(&fd);
}

bool SimWorld::representable(const BodySpec& spec, double lengthScale)
{
    // What Box2D computes from the mass data in float (b2Body::SetMassData): the mass, its inverse, the inertia
    // about the centre of mass and its inverse must all be finite and positive.
    const float mass = float(spec.mass), inertia = float(spec.inertia * lengthScale * lengthScale);
    const auto finitePositive = [](float v) { return std::isfinite(v) && v >= std::numeric_limits<float>::min(); };
    return finitePositive(mass) && finitePositive(1.0f / mass) && finitePositive(inertia) &&
           finitePositive(1.0f / inertia) && spec.com.allFinite() && spec.position.allFinite() &&
           std::isfinite(spec.angle);
}

int Box2DEngine::addBody(const SimWorld::BodySpec& spec)
{
    if (!SimWorld::representable(spec, m_scale))  // SimRobot::check() refuses such a robot with a message first
        throw std::invalid_argument("SimWorld::addBody: mass and inertia must be finite and > 0 in float");
    const double s = m_scale;
    // The engine body's origin is put at the centre of mass, so the mass data's centre is 0 and its inertia the one
    // about the centre of mass: Box2D subtracts m |c|^2 from the inertia it is given (b2MassData.I is about the body
    // origin), which in float loses the inertia entirely when |c| is large against the body's radius of gyration.
    const Eigen::Vector2d com = spec.position + Eigen::Rotation2Dd(spec.angle) * spec.com;
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(float(com.x() * s), float(com.y() * s));
    def.angle = float(spec.angle);
    def.allowSleep = false;
    def.linearDamping = 0.0f;
    def.angularDamping = 0.0f;
    def.userData.pointer = uintptr_t(bodies.size() + 1);
    b2Body* b = world.CreateBody(&def);
    b2MassData md;
    md.mass = float(spec.mass);
    md.center.SetZero();
    md.I = float(spec.inertia * s * s);  // about the centre, which is the origin: Box2D's m_I is exactly this
    b->SetMassData(&md);
    if (!(b->GetInertia() > 0.0f) || b->GetMass() != md.mass)  // our own check, whatever NDEBUG Box2D was built with
        throw std::logic_error("SimWorld::addBody: Box2D did not take the mass data");
    bodies.push_back(b);
    origin.push_back(b2Vec2(float(-spec.com.x() * s), float(-spec.com.y() * s)));
    return int(bodies.size()) - 1;
}

int Box2DEngine::addBox(int body, double x0, double x1, double y0, double y1, double friction)
{
    const double s = m_scale;
    const b2Vec2 o = origin.at(size_t(body));
    const b2PolygonShape shape = skinnedBox(x0 * s + o.x, x1 * s + o.x, y0 * s + o.y, y1 * s + o.y);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = float(friction);
    fd.restitution = 0.0f;
    fd.density = 0.0f;  // the body's mass is set explicitly
    fd.filter.groupIndex = kRobotGroup;
    fd.userData.pointer = uintptr_t(boxes.size() + 1);
    boxes.push_back(bodies.at(size_t(body))->CreateFixture(&fd));
    return int(boxes.size()) - 1;
}

int Box2DEngine::addRevolute(int bodyA, int bodyB, const Eigen::Vector2d& anchor, double angleNow, double lower,
                             double upper, bool limit)
{
    b2Body* a = bodyA < 0 ? ground : bodies.at(size_t(bodyA));
    b2Body* b = bodies.at(size_t(bodyB));
    b2RevoluteJointDef def;
    def.Initialize(a, b, b2Vec2(float(anchor.x() * m_scale), float(anchor.y() * m_scale)));
    // Initialize() sets the reference to angle(B) - angle(A): the joint reads 0 now. Shift it to read angleNow.
    def.referenceAngle = float(double(b->GetAngle()) - double(a->GetAngle()) - angleNow);
    def.enableLimit = limit;
    def.lowerAngle = float(lower);
    def.upperAngle = float(upper);
    def.enableMotor = false;
    def.collideConnected = false;
    joints.push_back(static_cast<b2RevoluteJoint*>(world.CreateJoint(&def)));
    return int(joints.size()) - 1;
}

void Box2DEngine::setMotor(int joint, double speed, double maxTorque, double /*damping*/)
{
    b2RevoluteJoint* j = joints[size_t(joint)];
    j->EnableMotor(true);
    j->SetMotorSpeed(float(speed));
    j->SetMaxMotorTorque(float(maxTorque * m_scale * m_scale));
}

double Box2DEngine::motorTorque(int joint)
{
    return double(joints[size_t(joint)]->GetMotorTorque(float(1.0 / m_dt))) / (m_scale * m_scale);
}

Eigen::Vector2d Box2DEngine::position(int body)
{
    const b2Vec2 p = bodies[size_t(body)]->GetWorldPoint(origin[size_t(body)]);
    return Eigen::Vector2d(p.x, p.y) / m_scale;
}
Eigen::Vector2d Box2DEngine::centreOfMass(int body)
{
    const b2Vec2 p = bodies[size_t(body)]->GetWorldCenter();
    return Eigen::Vector2d(p.x, p.y) / m_scale;
}
Eigen::Vector2d Box2DEngine::velocity(int body)
{
    const b2Vec2 v = bodies[size_t(body)]->GetLinearVelocity();
    return Eigen::Vector2d(v.x, v.y) / m_scale;
}

Eigen::Vector2d Box2DEngine::worldPoint(int body, const Eigen::Vector2d& local)
{
    const b2Vec2 o = origin[size_t(body)];
    const b2Vec2 p =
        bodies[size_t(body)]->GetWorldPoint(b2Vec2(float(local.x() * m_scale) + o.x, float(local.y() * m_scale) + o.y));
    return Eigen::Vector2d(p.x, p.y) / m_scale;
}

Eigen::Vector2d Box2DEngine::localPoint(int body, const Eigen::Vector2d& world)
{
    const b2Vec2 p =
        bodies[size_t(body)]->GetLocalPoint(b2Vec2(float(world.x() * m_scale), float(world.y() * m_scale))) -
        origin[size_t(body)];
    return Eigen::Vector2d(p.x, p.y) / m_scale;
}

void Box2DEngine::applyForce(int body, const Eigen::Vector2d& force, const Eigen::Vector2d& point)
{
    bodies[size_t(body)]->ApplyForce(b2Vec2(float(force.x() * m_scale), float(force.y() * m_scale)),
                                     b2Vec2(float(point.x() * m_scale), float(point.y() * m_scale)), true);
}

int Box2DEngine::groundContacts(std::span<SimWorld::Contact> out)
{
    int n = 0;
    const double toNewtons = 1.0 / (m_dt * m_scale);  // impulse (kg unit/s) over the step, back to metres
    for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) {
        if (!c->IsTouching())
            continue;
        b2Fixture* fa = c->GetFixtureA();
        b2Fixture* fb = c->GetFixtureB();
        const bool groundIsA = fa->GetBody() == ground;
        const bool groundIsB = fb->GetBody() == ground;
        if (groundIsA == groundIsB)
            continue;
        b2Fixture* robot = groundIsA ? fb : fa;
        const b2Manifold* mf = c->GetManifold();
        b2WorldManifold wm;
        c->GetWorldManifold(&wm);
        // The impulses act on B along the normal (A to B) and its tangent cross(normal, 1).
        const double sign = groundIsA ? 1.0 : -1.0;
        const b2Vec2 normal = wm.normal;
        const b2Vec2 tangent(normal.y, -normal.x);
        for (int i = 0; i < mf->pointCount; ++i) {
            if (n < int(out.size())) {
                SimWorld::Contact& k = out[size_t(n)];
                k.body = int(robot->GetBody()->GetUserData().pointer) - 1;
                k.box = int(robot->GetUserData().pointer) - 1;
                k.point = Eigen::Vector2d(wm.points[i].x, wm.points[i].y) / m_scale;
                const double pn = mf->points[i].normalImpulse, pt = mf->points[i].tangentImpulse;
                k.force =
                    sign * toNewtons * Eigen::Vector2d(pn * normal.x + pt * tangent.x, pn * normal.y + pt * tangent.y);
            }
            ++n;
        }
    }
    return n;
}

std::unique_ptr<SimWorld::Engine> makeBox2DEngine(double lengthScale, double gravity, double timeStep,
                                                  int velocityIterations, int positionIterations)
{
    return std::make_unique<Box2DEngine>(lengthScale, gravity, timeStep, velocityIterations, positionIterations);
}

}  // namespace gs
