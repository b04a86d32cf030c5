#include "urdf/legdetection.h"

#include "urdf/urdftree.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

constexpr double kMm = 1e-3;

struct Context {
    const UrdfDescription& d;
    const MeshBoxes& boxes;
    std::vector<Eigen::Isometry3d> frames;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
};

QString quoted(const QString& s) { return QLatin1Char('"') + s + QLatin1Char('"'); }

double linkSupport(const Context& c, int link, const Eigen::Vector3d& dir)
{
    return linkSupport(c.d, c.frames, c.boxes, link, dir);
}

/// The links rigidly attached to `link` by fixed joints below it, itself first.
std::vector<int> rigidBody(const UrdfDescription& d, int link)
{
    std::vector<int> out = {link};
    for (size_t i = 0; i < out.size(); ++i)
        for (const int j : d.links[size_t(out[i])].childJoints)
            if (!d.joints[size_t(j)].moves())
                out.push_back(d.joints[size_t(j)].child);
    return out;
}

double bodySupport(const Context& c, int link, const Eigen::Vector3d& dir)
{
    double best = -HUGE_VAL;
    for (const int l : rigidBody(c.d, link))
        best = std::max(best, linkSupport(c, l, dir));
    return best;
}

/// The bodies at the ends of the tree: a link hung by a moving joint (or the root) with no moving joint below.
std::vector<int> endBodies(const UrdfDescription& d)
{
    std::vector<int> out;
    for (size_t i = 0; i < d.links.size(); ++i) {
        const int pj = d.links[i].parentJoint;
        if (pj >= 0 && !d.joints[size_t(pj)].moves())
            continue;
        bool movingBelow = false;
        for (const int l : rigidBody(d, int(i)))
            for (const int j : d.links[size_t(l)].childJoints)
                movingBelow = movingBelow || d.joints[size_t(j)].moves();
        if (!movingBelow && pj >= 0)
            out.push_back(int(i));
    }
    return out;
}

/// The two end bodies lowest along the direction from the robot's COM to their midpoint, and the farthest such
/// pair below the COM. Empty when no pair is lower than every other end body.
std::optional<std::pair<int, int>> findFeet(const Context& c, const std::vector<int>& ends)
{
    std::optional<std::pair<int, int>> best;
    double bestDepth = -HUGE_VAL;
    for (size_t a = 0; a < ends.size(); ++a)
        for (size_t b = a + 1; b < ends.size(); ++b) {
            const Eigen::Vector3d mid =
                0.5 * (c.frames[size_t(ends[a])].translation() + c.frames[size_t(ends[b])].translation());
            if ((mid - c.com).norm() < kMm)
                continue;
            const Eigen::Vector3d down = (mid - c.com).normalized();
            const double lowA = bodySupport(c, ends[a], down), lowB = bodySupport(c, ends[b], down);
            bool lowest = true;
            for (size_t k = 0; k < ends.size() && lowest; ++k)
                if (k != a && k != b)
                    lowest = bodySupport(c, ends[k], down) < std::min(lowA, lowB) - 1e-9;
            const double depth = std::min(lowA, lowB) - c.com.dot(down);
            if (lowest && depth > bestDepth) {
                bestDepth = depth;
                best = std::make_pair(ends[a], ends[b]);
            }
        }
    return best;
}

Eigen::Vector3d perpendicular(const Eigen::Vector3d& v, const Eigen::Vector3d& unit) { return v - v.dot(unit) * unit; }

QString legLabel(const UrdfDescription& d, int trunk, const UrdfLeg& leg, const QString& side)
{
    return QStringLiteral("%1leg from %2 to %3")
        .arg(side.isEmpty() ? QString() : side + QLatin1Char(' '), quoted(d.links[size_t(trunk)].name),
             quoted(d.links[size_t(leg.foot)].name));
}

QString jointList(const UrdfDescription& d, const std::vector<int>& joints)
{
    QStringList names;
    for (const int j : joints)
        names << quoted(d.joints[size_t(j)].name);
    return names.isEmpty() ? QStringLiteral("none") : names.join(QStringLiteral(", "));
}

struct Work {
    Work(Context context, const JointMap& jointMap)
        : c(std::move(context))
        , map(jointMap)
    {
    }
    Context c;
    const JointMap& map;
    std::array<int, 6> mapped{-1, -1, -1, -1, -1, -1};
    int trunk = -1;
    UrdfLeg legs[2];                // before the sides are told: in the order found; after: left, right
    Eigen::Vector3d up0, lateral0;  // the first estimate: lateral0 points toward legs[0]
    QString sidesFrom;
};

QString checkMap(Work& w)
{
    for (auto it = w.map.begin(); it != w.map.end(); ++it) {
        const auto role = std::find_if(kBipedJointNames.begin(), kBipedJointNames.end(),
                                       [&](const char* n) { return it.key() == QLatin1String(n); });
        if (role == kBipedJointNames.end())
            return QStringLiteral("--map: \"%1\" is not a GaitSwarm joint (expected one of: left_hip, left_knee, "
                                  "left_ankle, right_hip, right_knee, right_ankle)")
                .arg(it.key());
        const int j = w.c.d.jointIndex(it.value());
        if (j < 0)
            return QStringLiteral("--map %1=%2: the URDF has no joint \"%2\"").arg(it.key(), it.value());
        const UrdfJointType type = w.c.d.joints[size_t(j)].type;
        if (type != UrdfJointType::Revolute)
            return QStringLiteral("--map %1=%2: joint \"%2\" is %3: a pitch joint must be revolute (with limits)")
                .arg(it.key(), it.value(), QLatin1String(urdfJointTypeName(type)));
        w.mapped[size_t(role - kBipedJointNames.begin())] = j;
    }
    return QString();
}

QString findChains(Work& w)
{
    const UrdfDescription& d = w.c.d;
    int feet[2];
    if (w.mapped[2] >= 0 && w.mapped[5] >= 0) {
        feet[0] = d.joints[size_t(w.mapped[2])].child;
        feet[1] = d.joints[size_t(w.mapped[5])].child;
    } else {
        const std::vector<int> ends = endBodies(d);
        const auto pair = ends.size() >= 2 ? findFeet(w.c, ends) : std::nullopt;
        if (!pair)
            return QStringLiteral("cannot find two feet: no two end links lie lower than every other at the zero "
                                  "pose (%1 end link(s)); name the joints with --map")
                .arg(ends.size());
        feet[0] = pair->first;
        feet[1] = pair->second;
    }
    w.trunk = commonAncestor(d, feet[0], feet[1]);
    for (int k = 0; k < 2; ++k) {
        w.legs[k].foot = feet[k];
        w.legs[k].chain = jointPath(d, w.trunk, feet[k]).value_or(std::vector<int>());
        if (w.legs[k].chain.empty())
            return QStringLiteral("link \"%1\" hangs below link \"%2\": the two feet must be on two legs")
                .arg(d.links[size_t(feet[k])].name, d.links[size_t(feet[1 - k])].name);
    }
    const Eigen::Vector3d a = jointFrame(d, w.c.frames, w.legs[0].chain.front()).translation();
    const Eigen::Vector3d b = jointFrame(d, w.c.frames, w.legs[1].chain.front()).translation();
    const Eigen::Vector3d feetMid =
        0.5 * (w.c.frames[size_t(feet[0])].translation() + w.c.frames[size_t(feet[1])].translation());
    w.up0 = (0.5 * (a + b) - feetMid).normalized();
    w.lateral0 = perpendicular(a - b, w.up0);
    if (w.lateral0.norm() < kMm)
        return QStringLiteral("the legs' first joints \"%1\" and \"%2\" are not side by side: no lateral axis")
            .arg(d.joints[size_t(w.legs[0].chain.front())].name, d.joints[size_t(w.legs[1].chain.front())].name);
    w.lateral0.normalize();
    return QString();
}

/// +1 when legs[0] is the left leg, -1 when it is the right one, 0 when nothing tells.
int sideFromMap(const Work& w)
{
    int side = 0;
    for (int r = 0; r < 6; ++r)
        if (w.mapped[size_t(r)] >= 0)
            for (int k = 0; k < 2; ++k) {
                const auto& chain = w.legs[k].chain;
                if (std::find(chain.begin(), chain.end(), w.mapped[size_t(r)]) != chain.end())
                    side += ((r < 3) == (k == 0)) ? 1 : -1;
            }
    return side > 0 ? 1 : (side < 0 ? -1 : 0);
}

/// Sums, over both feet, how much farther forward than back (along the first guess of forward) a foot reaches
/// from its frame: its geometry, else its COM.
int sideFromFeet(Work& w)
{
    const Eigen::Vector3d f0 = w.lateral0.cross(w.up0);  // forward if legs[0] is the left leg (left x up)
    double reach = 0.0, moment = 0.0, mass = 0.0;
    for (const UrdfLeg& leg : w.legs) {
        const double o = w.c.frames[size_t(leg.foot)].translation().dot(f0);
        double toe = -HUGE_VAL, heel = -HUGE_VAL;
        for (const int l : subtreeLinks(w.c.d, leg.foot)) {
            toe = std::max(toe, linkSupport(w.c, l, f0) - o);
            heel = std::max(heel, linkSupport(w.c, l, -f0) + o);
            const UrdfLink& link = w.c.d.links[size_t(l)];
            moment += link.mass * ((w.c.frames[size_t(l)] * link.com).dot(f0) - o);
            mass += link.mass;
        }
        reach += toe - heel;
    }
    if (std::abs(reach) > kMm) {
        w.sidesFrom = QStringLiteral("the feet reach farther forward than back, and up x forward points left");
        return reach > 0 ? 1 : -1;
    }
    if (mass > 0.0 && std::abs(moment / mass) > kMm) {
        w.sidesFrom = QStringLiteral("the feet's mass lies forward of the ankles, and up x forward points left");
        return moment > 0 ? 1 : -1;
    }
    return 0;
}

int sideFromNames(Work& w)
{
    int score = 0;
    for (int k = 0; k < 2; ++k)
        for (const int j : w.legs[k].chain)
            score += (k == 0 ? 1 : -1) * (sideOfName(w.c.d.joints[size_t(j)].name) +
                                          sideOfName(w.c.d.links[size_t(w.c.d.joints[size_t(j)].child)].name));
    if (score != 0)
        w.sidesFrom = QStringLiteral("the names (the feet are symmetric front to back)");
    return score > 0 ? 1 : (score < 0 ? -1 : 0);
}

QString tellSides(Work& w)
{
    // The feet first: a --map naming a joint of the other side must not turn the robot round (heel and toe
    // exchanged, every sign flipped); assignPitch refuses it. The map decides only what the feet cannot.
    int side = sideFromFeet(w);
    if (side == 0 && (side = sideFromMap(w)) != 0)
        w.sidesFrom = QStringLiteral("--map");
    if (side == 0)
        side = sideFromNames(w);
    if (side == 0)
        return QStringLiteral("cannot tell the left leg from the right: the feet (\"%1\", \"%2\") are symmetric front "
                              "to back and no name says left or right; give the joints with --map")
            .arg(w.c.d.links[size_t(w.legs[0].foot)].name, w.c.d.links[size_t(w.legs[1].foot)].name);
    if (side < 0) {
        std::swap(w.legs[0], w.legs[1]);
        w.lateral0 = -w.lateral0;
    }
    return QString();
}

QString vectorText(const Eigen::Vector3d& v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x(), 0, 'f', 3).arg(v.y(), 0, 'f', 3).arg(v.z(), 0, 'f', 3);
}

/// The leg's pitch candidates (axis within 10 degrees of lateral); refuses joints a planar leg cannot have.
QString pitchCandidates(const Work& w, int side, std::vector<int>& found, std::vector<QString>& why)
{
    const UrdfDescription& d = w.c.d;
    const QString label =
        legLabel(d, w.trunk, w.legs[side], side == 0 ? QStringLiteral("left") : QStringLiteral("right"));
    for (const int j : w.legs[side].chain) {
        const UrdfJoint& joint = d.joints[size_t(j)];
        if (!joint.moves())
            continue;
        if (joint.type != UrdfJointType::Revolute && joint.type != UrdfJointType::Continuous)
            return QStringLiteral("joint \"%1\" of the %2 is %3: a planar leg has revolute joints only")
                .arg(joint.name, label, QLatin1String(urdfJointTypeName(joint.type)));
        const Eigen::Vector3d axis = worldAxis(d, w.c.frames, j);
        const double angle = std::acos(std::min(1.0, std::abs(axis.dot(w.lateral0))));
        if (angle > kPitchAxisToleranceRad)
            continue;
        if (joint.type == UrdfJointType::Continuous)
            return QStringLiteral("joint \"%1\" of the %2 is a continuous pitch joint (axis %3 in the world): a "
                                  "GaitSwarm joint needs limits, make it revolute")
                .arg(joint.name, label, vectorText(axis));
        found.push_back(j);
        why.push_back(QStringLiteral("axis %1 in the world, %2 degrees from the lateral axis")
                          .arg(vectorText(axis))
                          .arg(angle * 180.0 / 3.14159265358979323846, 0, 'f', 1));
    }
    return QString();
}

/// A mapped joint not on its leg: on the other leg (a swapped side), or on neither.
QString offTheLeg(const Work& w, int side, int role, int joint)
{
    const UrdfDescription& d = w.c.d;
    const QString label =
        legLabel(d, w.trunk, w.legs[side], side == 0 ? QStringLiteral("left") : QStringLiteral("right"));
    const QString other = side == 0 ? QStringLiteral("right") : QStringLiteral("left");
    const QString head =
        QStringLiteral("--map %1=%2: joint \"%2\" is not on the %3")
            .arg(QLatin1String(kBipedJointNames[size_t(3 * side + role)]), d.joints[size_t(joint)].name, label);
    const auto& chain = w.legs[1 - side].chain;
    if (std::find(chain.begin(), chain.end(), joint) == chain.end())
        return head;
    return head + QStringLiteral(" but on the %1 leg (left and right from %2): a joint of the other side would import "
                                 "the robot facing backwards; map it to %1_%3")
                      .arg(other, w.sidesFrom, QLatin1String(kBipedJointNames[size_t(role)]).mid(5));
}

/// More joints than hip, knee and ankle: the pitch joints found and a mapped joint that is not one of them.
QString tooManyWithMap(const Work& w, int side, const std::vector<int>& found)
{
    const UrdfDescription& d = w.c.d;
    const QString label =
        legLabel(d, w.trunk, w.legs[side], side == 0 ? QStringLiteral("left") : QStringLiteral("right"));
    QStringList extra;
    for (int r = 0; r < 3; ++r) {
        const int m = w.mapped[size_t(3 * side + r)];
        if (m < 0 || std::find(found.begin(), found.end(), m) != found.end())
            continue;
        const Eigen::Vector3d axis = worldAxis(d, w.c.frames, m);
        extra << QStringLiteral(
                     "--map %1=%2 (axis %3 in the world, %4 degrees from the lateral axis: not a pitch joint)")
                     .arg(QLatin1String(kBipedJointNames[size_t(3 * side + r)]), d.joints[size_t(m)].name,
                          vectorText(axis))
                     .arg(std::acos(std::min(1.0, std::abs(axis.dot(w.lateral0)))) * 180.0 / 3.14159265358979323846, 0,
                          'f', 1);
    }
    return QStringLiteral("the %1: %2 pitch joint(s) found (%3) and %4 make more than the three GaitSwarm takes (hip, "
                          "knee, ankle): map all three of the leg's joints, or map a pitch joint")
        .arg(label)
        .arg(found.size())
        .arg(jointList(d, found), extra.join(QStringLiteral(", ")));
}

QString assignPitch(Work& w, int side)
{
    const UrdfDescription& d = w.c.d;
    UrdfLeg& leg = w.legs[side];
    std::vector<int> found;
    std::vector<QString> why;
    if (const QString e = pitchCandidates(w, side, found, why); !e.isEmpty())
        return e;
    const QString label = legLabel(d, w.trunk, leg, side == 0 ? QStringLiteral("left") : QStringLiteral("right"));
    // The detected pitch joints and the mapped ones of this leg, in chain order: three of them are the leg's.
    std::vector<int> joined = found;
    for (int r = 0; r < 3; ++r) {
        const int m = w.mapped[size_t(3 * side + r)];
        if (m < 0)
            continue;
        if (std::find(leg.chain.begin(), leg.chain.end(), m) == leg.chain.end())
            return offTheLeg(w, side, r, m);
        if (std::find(joined.begin(), joined.end(), m) == joined.end())
            joined.push_back(m);
    }
    const auto chainIndex = [&](int j) { return std::find(leg.chain.begin(), leg.chain.end(), j) - leg.chain.begin(); };
    std::sort(joined.begin(), joined.end(), [&](int a, int b) { return chainIndex(a) < chainIndex(b); });
    for (int r = 0; r < 3; ++r) {
        const int m = w.mapped[size_t(3 * side + r)];
        leg.pitch[size_t(r)] = m >= 0 ? m : (joined.size() == 3 ? joined[size_t(r)] : -1);
        const auto at = std::find(found.begin(), found.end(), leg.pitch[size_t(r)]);
        if (m >= 0)
            leg.why[size_t(r)] =
                QStringLiteral("--map (axis %1 in the world)").arg(vectorText(worldAxis(d, w.c.frames, m)));
        else if (at != found.end())
            leg.why[size_t(r)] = why[size_t(at - found.begin())];
    }
    if (std::find(leg.pitch.begin(), leg.pitch.end(), -1) != leg.pitch.end() && joined.size() > found.size())
        return tooManyWithMap(w, side, found);
    if (std::find(leg.pitch.begin(), leg.pitch.end(), -1) != leg.pitch.end())
        return QStringLiteral("the %1 has %2 pitch joint(s) (%3), joints whose axis lies within 10 degrees of the "
                              "lateral axis: GaitSwarm needs exactly three (hip, knee, ankle); name them with --map")
            .arg(label)
            .arg(found.size())
            .arg(jointList(d, found));
    const auto at = [&](int r) { return std::find(leg.chain.begin(), leg.chain.end(), leg.pitch[size_t(r)]); };
    if (!(at(0) < at(1) && at(1) < at(2)))
        return QStringLiteral(
                   "the %1: hip %2, knee %3 and ankle %4 must follow each other in that order from the trunk")
            .arg(label, d.joints[size_t(leg.pitch[0])].name, d.joints[size_t(leg.pitch[1])].name,
                 d.joints[size_t(leg.pitch[2])].name);
    std::vector<int> moving = leg.chain;
    for (const int l : subtreeLinks(d, d.joints[size_t(leg.pitch[2])].child))
        if (d.links[size_t(l)].parentJoint >= 0 &&
            std::find(moving.begin(), moving.end(), d.links[size_t(l)].parentJoint) == moving.end())
            moving.push_back(d.links[size_t(l)].parentJoint);
    for (const int j : moving)
        if (d.joints[size_t(j)].moves() && std::find(leg.pitch.begin(), leg.pitch.end(), j) == leg.pitch.end())
            leg.frozen.push_back(j);
    return QString();
}

/// The final axes: up from the ankles to the hips, lateral between the hips (the hip axis when the hips coincide).
void finalFrame(const Work& w, LegStructure& out)
{
    const UrdfDescription& d = w.c.d;
    const auto at = [&](int side, int r) -> Eigen::Vector3d {
        return jointFrame(d, w.c.frames, w.legs[side].pitch[size_t(r)]).translation();
    };
    out.up = (0.5 * (at(0, 0) + at(1, 0)) - 0.5 * (at(0, 2) + at(1, 2))).normalized();
    Eigen::Vector3d lateral = perpendicular(at(0, 0) - at(1, 0), out.up);
    if (lateral.norm() < kMm) {
        const Eigen::Vector3d axis = worldAxis(d, w.c.frames, w.legs[0].pitch[0]);
        lateral = perpendicular(axis.dot(w.lateral0) >= 0 ? axis : Eigen::Vector3d(-axis), out.up);
    }
    out.left = lateral.normalized();
    out.forward = out.left.cross(out.up).normalized();
    out.left = out.up.cross(out.forward);
}

/// Another end link as low as the feet (within a tenth of the hip height) is a third leg.
QString checkTwoLegs(const Work& w, const LegStructure& out)
{
    const UrdfDescription& d = w.c.d;
    double sole = HUGE_VAL;
    std::vector<int> feet;
    for (const UrdfLeg& leg : w.legs)
        for (const int l : subtreeLinks(d, leg.foot)) {
            sole = std::min(sole, -linkSupport(w.c, l, -out.up));
            feet.push_back(l);
        }
    const double hips = jointFrame(d, w.c.frames, w.legs[0].pitch[0]).translation().dot(out.up) - sole;
    for (const int e : endBodies(d)) {
        if (std::find(feet.begin(), feet.end(), e) != feet.end())
            continue;
        const double low = -bodySupport(w.c, e, -out.up);
        if (low - sole < 0.1 * hips)
            return QStringLiteral("more than two legs: link \"%1\" reaches as low as the feet \"%2\" and \"%3\" (%4 mm "
                                  "above their soles at the zero pose); GaitSwarm imports bipeds")
                .arg(d.links[size_t(e)].name, d.links[size_t(w.legs[0].foot)].name,
                     d.links[size_t(w.legs[1].foot)].name)
                .arg((low - sole) * 1e3, 0, 'f', 1);
    }
    return QString();
}

}  // namespace

int sideOfName(const QString& name)
{
    static const QRegularExpression left(QStringLiteral("(^|[_\\-. ])(l|left)([_\\-. ]|$)|left"),
                                         QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression right(QStringLiteral("(^|[_\\-. ])(r|right)([_\\-. ]|$)|right"),
                                          QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression leftCamel(QStringLiteral("^L[A-Z]")), rightCamel(QStringLiteral("^R[A-Z]"));
    const bool l = left.match(name).hasMatch() || leftCamel.match(name).hasMatch();
    const bool r = right.match(name).hasMatch() || rightCamel.match(name).hasMatch();
    return l == r ? 0 : (l ? 1 : -1);
}

LegDetection detectLegs(const UrdfDescription& d, const MeshBoxes& boxes, const JointMap& map)
{
    Work w(Context{d, boxes, zeroPoseFrames(d)}, map);
    double mass = 0.0;
    for (size_t i = 0; i < d.links.size(); ++i) {
        w.c.com += d.links[i].mass * (w.c.frames[i] * d.links[i].com);
        mass += d.links[i].mass;
    }
    if (mass > 0.0)
        w.c.com /= mass;
    QString e = checkMap(w);
    if (e.isEmpty())
        e = findChains(w);
    if (e.isEmpty())
        e = tellSides(w);
    for (int side = 0; side < 2 && e.isEmpty(); ++side)
        e = assignPitch(w, side);
    if (!e.isEmpty())
        return {std::nullopt, e};
    LegStructure out;
    out.trunk = w.trunk;
    out.legs[0] = w.legs[0];
    out.legs[1] = w.legs[1];
    out.sidesFrom = w.sidesFrom;
    finalFrame(w, out);
    if (const QString third = checkTwoLegs(w, out); !third.isEmpty())
        return {std::nullopt, third};
    return {out, QString()};
}

}  // namespace gs
