#include "sim/simrobot.h"

#include <QLocale>

#include <cmath>
#include <numbers>

namespace gs {

namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

struct Mass {
    double mass = 0.0;
    Eigen::Vector2d com = Eigen::Vector2d::Zero();  ///< body frame
    double inertia = 0.0;                           ///< about com
};

/// The body's segment (mass at `com` with inertia `inertia` about it) plus the point masses that sit on it.
Mass combine(double mass, const Eigen::Vector2d& com, double inertia,
             const std::vector<std::pair<double, Eigen::Vector2d>>& points)
{
    Mass m;
    m.mass = mass;
    Eigen::Vector2d moment = mass * com;
    for (const auto& [pm, p] : points) {
        m.mass += pm;
        moment += pm * p;
    }
    if (!(m.mass > 0.0))
        return m;
    m.com = moment / m.mass;
    m.inertia = inertia + mass * (com - m.com).squaredNorm();
    for (const auto& [pm, p] : points)
        m.inertia += pm * (p - m.com).squaredNorm();
    return m;
}

/// Where a point mass named `at` sits: the body and the point in its frame. Body -1: not a body point.
std::pair<int, Eigen::Vector2d> pointMassPlace(const BipedDescription& d, const QString& at)
{
    if (at == QLatin1String("hip"))
        return {SimRobot::Torso, {0.0, 0.0}};
    if (at == QLatin1String("torso_top"))
        return {SimRobot::Torso, {d.torso.length, 0.0}};
    for (int side = 0; side < 2; ++side) {
        const QString prefix = side == 0 ? QStringLiteral("left_") : QStringLiteral("right_");
        if (!at.startsWith(prefix))
            continue;
        const QString part = at.mid(prefix.size());
        const int thigh = side == 0 ? SimRobot::LeftThigh : SimRobot::RightThigh;
        if (part == QLatin1String("knee"))
            return {thigh, {d.thigh.length, 0.0}};
        if (part == QLatin1String("ankle"))
            return {thigh + 1, {d.shank.length, 0.0}};
        if (part == QLatin1String("foot"))
            return {thigh + 2, {0.0, -d.foot.ankleHeight}};
        if (part == QLatin1String("toe"))
            return {thigh + 2, {d.foot.toe, -d.foot.ankleHeight}};
        if (part == QLatin1String("heel"))
            return {thigh + 2, {-d.foot.heel, -d.foot.ankleHeight}};
    }
    return {-1, {0.0, 0.0}};
}

std::array<Mass, SimRobot::BodyCount> bodyMasses(const BipedDescription& d)
{
    std::array<std::vector<std::pair<double, Eigen::Vector2d>>, SimRobot::BodyCount> points;
    for (const PointMass& pm : d.pointMasses) {
        const auto [body, p] = pointMassPlace(d, pm.at);
        if (body >= 0)
            points[size_t(body)].emplace_back(pm.mass, p);
    }
    const auto rod = [](const Segment& s) { return s.mass * s.length * s.length / 12.0; };
    const FootSpec& f = d.foot;
    const double sole = f.heel + f.toe;
    std::array<Mass, SimRobot::BodyCount> m;
    m[SimRobot::Torso] = combine(d.torso.mass, {d.torso.comOffset, 0.0}, rod(d.torso), points[SimRobot::Torso]);
    for (int first : {int(SimRobot::LeftThigh), int(SimRobot::RightThigh)}) {
        m[size_t(first)] = combine(d.thigh.mass, {d.thigh.comOffset, 0.0}, rod(d.thigh), points[size_t(first)]);
        m[size_t(first + 1)] = combine(d.shank.mass, {d.shank.comOffset, 0.0}, rod(d.shank), points[size_t(first + 1)]);
        m[size_t(first + 2)] =
            combine(f.mass, {f.com.x(), f.com.y() - f.ankleHeight},
                    f.mass * (sole * sole + f.ankleHeight * f.ankleHeight) / 12.0, points[size_t(first + 2)]);
    }
    return m;
}

QString num(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }

}  // namespace

SimRobot::BodyMass SimRobot::bodyMass(const BipedDescription& robot, Body b)
{
    const Mass m = bodyMasses(robot)[size_t(b)];
    return {m.mass, m.com, m.inertia};
}

QString SimRobot::bodyName(Body b)
{
    switch (b) {
    case Torso: return QStringLiteral("torso");
    case LeftThigh: return QStringLiteral("left_thigh");
    case LeftShank: return QStringLiteral("left_shank");
    case LeftFoot: return QStringLiteral("left_foot");
    case RightThigh: return QStringLiteral("right_thigh");
    case RightShank: return QStringLiteral("right_shank");
    case RightFoot: return QStringLiteral("right_foot");
    case BodyCount: break;
    }
    return QString();
}

QString SimRobot::check(const RobotDescription& robot, const SimSettings& settings)
{
    if (robot.type != RobotType::Biped)
        return QStringLiteral("robot.type = \"chain\": the simulation needs a biped (robot \"%1\")").arg(robot.name);
    const BipedDescription& d = robot.biped;
    const auto masses = bodyMasses(d);
    const char* const fields[] = {"torso", "thigh", "shank", "foot"};
    const int firstOf[] = {Torso, LeftThigh, LeftShank, LeftFoot};
    for (int k = 0; k < 4; ++k) {
        const Mass& m = masses[size_t(firstOf[k])];
        const Mass& other = masses[size_t(k == 0 ? Torso : firstOf[k] + 3)];  // the right leg's twin
        if (!(m.mass > 0.0) || !(m.inertia > 0.0) || !(other.mass > 0.0) || !(other.inertia > 0.0))
            return QStringLiteral("robot.%1.mass = %2: the simulation needs mass and rotational inertia in every "
                                  "body (a massless %1 would need a point mass away from its centre)")
                .arg(QLatin1String(fields[k]), num(k == 0   ? d.torso.mass
                                                   : k == 1 ? d.thigh.mass
                                                   : k == 2 ? d.shank.mass
                                                            : d.foot.mass));
    }
    if (QString e = settings.validate(); !e.isEmpty())
        return e;
    for (int b = 0; b < BodyCount; ++b) {
        SimWorld::BodySpec spec;
        spec.mass = masses[size_t(b)].mass;
        spec.com = masses[size_t(b)].com;
        spec.inertia = masses[size_t(b)].inertia;
        if (!SimWorld::representable(spec, settings.engine, settings.lengthScale))
            return QStringLiteral("robot: the %1's mass %2 kg and rotational inertia %3 kg m^2 are out of the "
                                  "engine's (float) range at length scale %4")
                .arg(bodyName(Body(b)), num(spec.mass), num(spec.inertia), num(settings.lengthScale));
    }
    const double skin = 2.0 * SimWorld::skin(settings.engine, settings.lengthScale);  // m, twice the skin at this scale
    const std::pair<const char*, double> sizes[] = {{"robot.torso.length", d.torso.length},
                                                    {"robot.thigh.length", d.thigh.length},
                                                    {"robot.shank.length", d.shank.length},
                                                    {"robot.foot.ankle_height", d.foot.ankleHeight},
                                                    {"robot.foot.heel + toe", d.foot.heel + d.foot.toe},
                                                    {"sim.contact_width", settings.contactWidth}};
    for (const auto& [field, v] : sizes)
        if (!(v > skin))
            return QStringLiteral("%1 = %2: must exceed twice the engine's polygon skin, %3 m at length scale %4 "
                                  "(a larger sim.length_scale makes the skin thinner)")
                .arg(QLatin1String(field), num(v), num(skin), num(settings.lengthScale));
    return QString();
}

SimRobot::SimRobot(SimWorld& world, const RobotDescription& robot, const SimSettings& settings,
                   const Eigen::VectorXd& q, Side stance, double stanceX)
    : m_world(world)
    , m_desc(robot.biped)
{
    const BipedDescription& d = m_desc;
    // The stance sole half the engine's linear slop into the ground, where a resting contact settles: the first
    // step already stands on it.
    const BipedModel model(d, stance, {stanceX, -0.5 * SimWorld::slop(settings.engine, settings.lengthScale)});
    const auto pose = model.pose(q);
    const auto at = [&](const QString& name) { return pose.point(model, name); };
    const auto dir = [](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
        return std::atan2(to.y() - from.y(), to.x() - from.x());
    };
    const auto masses = bodyMasses(d);
    const double mu = settings.friction, w = 0.5 * settings.contactWidth;

    const Eigen::Vector2d hip = at(QStringLiteral("hip"));
    const auto add = [&](Body b, const Eigen::Vector2d& origin, double angle) {
        const Mass& m = masses[size_t(b)];
        SimWorld::BodySpec spec;
        spec.position = origin;
        spec.angle = angle;
        spec.mass = m.mass;
        spec.com = m.com;
        spec.inertia = m.inertia;
        if (settings.world == SimWorldKind::Free && b != Torso)  // the left leg at +y, across the plane
            spec.lateral = (b <= LeftFoot ? 0.5 : -0.5) * settings.hipWidth;
        m_bodies[size_t(b)] = world.addBody(spec);
        m_bodyMass[size_t(b)] = m.mass;
        m_mass += m.mass;
    };
    // Where each body goes and how it is turned.
    std::array<Eigen::Vector2d, BodyCount> origin;
    std::array<double, BodyCount> angle{};
    origin[Torso] = hip;
    angle[Torso] = dir(hip, at(QStringLiteral("torso_top")));
    std::array<Eigen::Vector2d, 6> anchor;
    for (int side = 0; side < 2; ++side) {
        const QString s = side == 0 ? QStringLiteral("left_") : QStringLiteral("right_");
        const size_t thigh = side == 0 ? LeftThigh : RightThigh;
        const Eigen::Vector2d knee = at(s + QStringLiteral("knee")), ankle = at(s + QStringLiteral("ankle"));
        origin[thigh] = hip;
        angle[thigh] = dir(hip, knee);
        origin[thigh + 1] = knee;
        angle[thigh + 1] = dir(knee, ankle);
        origin[thigh + 2] = ankle;
        angle[thigh + 2] = dir(at(s + QStringLiteral("heel")), at(s + QStringLiteral("toe")));
        anchor[size_t(side * 3)] = hip;
        anchor[size_t(side * 3 + 1)] = knee;
        anchor[size_t(side * 3 + 2)] = ankle;
    }
    // Creation order is the engine's solving order; measured, it makes no difference here.
    const Body bodyOrder[] = {Torso, LeftThigh, LeftShank, LeftFoot, RightThigh, RightShank, RightFoot};
    const int jointOrder[] = {0, 1, 2, 3, 4, 5};
    for (const Body b : bodyOrder) {
        add(b, origin[b], angle[b]);
        if (b == Torso)
            world.addBox(m_bodies[b], 0.0, d.torso.length, -w, w, mu);
        else if (b == LeftFoot || b == RightFoot)
            world.addBox(m_bodies[b], -d.foot.heel, d.foot.toe, -d.foot.ankleHeight, 0.0, mu);
        else
            world.addBox(m_bodies[b], 0.0, (b == LeftThigh || b == RightThigh) ? d.thigh.length : d.shank.length, -w, w,
                         mu);
    }
    for (const int j : jointOrder) {
        const size_t thigh = j < 3 ? LeftThigh : RightThigh;
        const int kind = j % 3;  // hip, knee, ankle
        const int parent = kind == 0 ? m_bodies[Torso] : m_bodies[thigh + size_t(kind - 1)];
        const int child = m_bodies[thigh + size_t(kind)];
        const JointSpec& spec = kind == 0 ? d.hip : kind == 1 ? d.knee : d.ankle;
        m_joints[size_t(j)] = world.addRevolute(parent, child, anchor[size_t(j)], q[j], spec.minRad, spec.maxRad, true);
    }
}

int SimRobot::bodyOf(int worldBody) const
{
    for (int b = 0; b < BodyCount; ++b)
        if (m_bodies[size_t(b)] == worldBody)
            return b;
    return -1;
}

Eigen::Vector2d SimRobot::com() const
{
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int b = 0; b < BodyCount; ++b)
        c += m_bodyMass[size_t(b)] * m_world.centreOfMass(m_bodies[size_t(b)]);
    return c / m_mass;
}

Eigen::Vector2d SimRobot::torsoTop() const { return m_world.worldPoint(m_bodies[Torso], {m_desc.torso.length, 0.0}); }

double SimRobot::torsoPitch() const { return wrap(m_world.angle(m_bodies[Torso]) - 0.5 * kPi); }

Eigen::Vector2d SimRobot::point(Side leg, Point p) const
{
    const size_t first = leg == Side::Left ? LeftThigh : RightThigh;
    const FootSpec& f = m_desc.foot;
    switch (p) {
    case Knee: return m_world.position(m_bodies[first + 1]);
    case Ankle: return m_world.position(m_bodies[first + 2]);
    case Foot: return m_world.worldPoint(m_bodies[first + 2], {0.0, -f.ankleHeight});
    case Toe: return m_world.worldPoint(m_bodies[first + 2], {f.toe, -f.ankleHeight});
    case Heel: return m_world.worldPoint(m_bodies[first + 2], {-f.heel, -f.ankleHeight});
    }
    return Eigen::Vector2d::Zero();
}

double SimRobot::soleAngle(Side leg) const
{
    return wrap(m_world.angle(m_bodies[leg == Side::Left ? LeftFoot : RightFoot]));
}

void SimRobot::pose(Side stance, KinematicModel::Pose& out) const
{
    // BipedModel's order: hip, torso_top, stance_*, swing_*, left_*, right_* (knee, ankle, foot, toe, heel), com;
    // torso_pitch, left_sole, right_sole, stance_sole, swing_sole.
    out.points.resize(23);
    out.angles.resize(5);
    out.points[0] = hip();
    out.points[1] = torsoTop();
    const Side legs[] = {stance, other(stance), Side::Left, Side::Right};
    for (int group = 0; group < 4; ++group)
        for (int p = Knee; p <= Heel; ++p)
            out.points[size_t(2 + 5 * group + p)] = point(legs[group], Point(p));
    out.points[22] = com();
    out.angles[0] = torsoPitch();
    out.angles[1] = soleAngle(Side::Left);
    out.angles[2] = soleAngle(Side::Right);
    out.angles[3] = soleAngle(stance);
    out.angles[4] = soleAngle(other(stance));
}

}  // namespace gs
