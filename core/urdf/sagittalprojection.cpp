#include "urdf/sagittalprojection.h"

#include "urdf/urdftree.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gs {

namespace {

constexpr double kMm = 1e-3;
constexpr double kPi = std::numbers::pi;
/// How far the left and right masses of a segment may differ, as a share of the larger, before the mean is said.
constexpr double kSideMassTolerance = 0.03;

double wrap(double a) { return std::remainder(a, 2 * kPi); }

struct Frame {
    const UrdfDescription& d;
    const MeshBoxes& boxes;
    const LegStructure& legs;
    std::vector<Eigen::Isometry3d> frames;
    Eigen::Vector3d origin;  // O: midway between the hip pitch axes

    Eigen::Vector2d sagittal(const Eigen::Vector3d& p) const
    {
        return {(p - origin).dot(legs.forward), (p - origin).dot(legs.up)};
    }
    Eigen::Vector3d jointAt(int joint) const { return jointFrame(d, frames, joint).translation(); }
    double support(int link, const Eigen::Vector3d& dir) const { return linkSupport(d, frames, boxes, link, dir); }
};

/// Which segment a link rides on: 0 torso, then per side 1 thigh, 2 shank, 3 foot (side 0 left, 1 right).
std::pair<int, int> segmentOf(const Frame& f, int link)
{
    for (int side = 0; side < 2; ++side)
        for (int r = 2; r >= 0; --r) {
            const std::vector<int> below =
                subtreeLinks(f.d, f.d.joints[size_t(f.legs.legs[side].pitch[size_t(r)])].child);
            if (std::find(below.begin(), below.end(), link) != below.end())
                return {side, r + 1};
        }
    return {0, 0};
}

/// Sole level, heel and toe from the foot's collision shapes; from its links' frames when none can be bounded.
void placeSole(const Frame& f, int side, const Eigen::Vector2d& ankle, LegGeometry& g, SagittalProjection& out)
{
    const UrdfLeg& leg = f.legs.legs[side];
    const std::vector<int> foot = subtreeLinks(f.d, f.d.joints[size_t(leg.pitch[2])].child);
    double low = HUGE_VAL, back = HUGE_VAL, front = -HUGE_VAL;
    QStringList unbounded;
    for (const int l : foot)
        for (size_t s = 0; s < f.d.links[size_t(l)].collisions.size(); ++s) {
            const UrdfShape& shape = f.d.links[size_t(l)].collisions[s];
            if (shape.kind == UrdfShape::Kind::Mesh && !f.boxes[size_t(l)][s]) {
                unbounded << shape.meshFile;
                continue;
            }
            const Eigen::Isometry3d& lf = f.frames[size_t(l)];
            const std::optional<Eigen::AlignedBox3d>& box = f.boxes[size_t(l)][s];
            low = std::min(low, -shapeSupport(shape, lf, -f.legs.up, box) - f.origin.dot(f.legs.up));
            back = std::min(back, -shapeSupport(shape, lf, -f.legs.forward, box) - f.origin.dot(f.legs.forward));
            front = std::max(front, shapeSupport(shape, lf, f.legs.forward, box) - f.origin.dot(f.legs.forward));
        }
    g.soleFromGeometry = low < HUGE_VAL;
    if (!g.soleFromGeometry) {
        for (const int l : foot) {
            const Eigen::Vector2d p = f.sagittal(f.frames[size_t(l)].translation());
            low = std::min(low, p.y());
            back = std::min(back, p.x());
            front = std::max(front, p.x());
        }
        out.warnings << QStringLiteral("foot \"%1\": no collision shape the import can bound%2: the sole is placed at "
                                       "the foot's link frames")
                            .arg(f.d.links[size_t(leg.foot)].name,
                                 unbounded.isEmpty() ? QString()
                                                     : QStringLiteral(" (mesh %1 not read)").arg(unbounded.join(u',')));
    }
    g.ankleHeight = ankle.y() - low;
    g.heel = std::max(0.0, ankle.x() - back);
    g.toe = std::max(0.0, front - ankle.x());
}

LegGeometry measureLeg(const Frame& f, int side, SagittalProjection& out)
{
    const UrdfLeg& leg = f.legs.legs[side];
    const Eigen::Vector3d h = f.jointAt(leg.pitch[0]), k = f.jointAt(leg.pitch[1]), a = f.jointAt(leg.pitch[2]);
    LegGeometry g;
    g.hip = f.sagittal(h);
    const Eigen::Vector2d thigh = f.sagittal(k) - f.sagittal(h), shank = f.sagittal(a) - f.sagittal(k);
    g.thigh = thigh.norm();
    g.shank = shank.norm();
    g.thighLateral = std::abs((k - h).dot(f.legs.left));
    g.shankLateral = std::abs((a - k).dot(f.legs.left));
    placeSole(f, side, f.sagittal(a), g, out);
    // GaitSwarm's angles at the URDF's zero (docs/conventions.md: thigh down at q = 0, sole along forward).
    const double tThigh = std::atan2(thigh.y(), thigh.x()), tShank = std::atan2(shank.y(), shank.x());
    const double zero[3] = {wrap(tThigh + kPi / 2), wrap(tShank - tThigh), wrap(-tShank - kPi / 2)};
    for (int r = 0; r < 3; ++r) {
        ImportedJoint& j = out.joints[size_t(3 * side + r)];
        const UrdfJoint& u = f.d.joints[size_t(leg.pitch[size_t(r)])];
        j.urdfJoint = u.name;
        j.sign = worldAxis(f.d, f.frames, leg.pitch[size_t(r)]).dot(f.legs.left) <= 0 ? 1 : -1;
        j.zeroOffset = std::abs(zero[r]) < 1e-12 ? 0.0 : zero[r];
        j.minRad = std::min(j.sign * u.lower, j.sign * u.upper) + j.zeroOffset;
        j.maxRad = std::max(j.sign * u.lower, j.sign * u.upper) + j.zeroOffset;
        j.effort = u.effort;
        j.velocity = u.velocity;
        j.why = leg.why[size_t(r)];
    }
    return g;
}

/// Mass and first moment (world) of the links riding on one segment.
struct Lump {
    double mass = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    QStringList links;     ///< the links with mass, quoted
    QStringList massless;  ///< the links of mass 0 (or no <inertial>), quoted
    Eigen::Vector3d com() const { return mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero(); }
};

/// Both legs' segment as one: the mean mass (so the total is kept) and the mass-weighted COM offset.
Segment mergedSegment(double length, const Lump& l, const Lump& r, double offsetL, double offsetR)
{
    Segment s;
    s.length = length;
    s.mass = 0.5 * (l.mass + r.mass);
    s.comOffset = l.mass + r.mass > 0.0 ? (l.mass * offsetL + r.mass * offsetR) / (l.mass + r.mass) : 0.5 * length;
    return s;
}

/// Both legs' segments take the mean mass: said when the sides differ by more than kSideMassTolerance, naming the
/// links of both (and those without mass), so a foot without <inertial> on one side is not averaged silently.
void compareSides(const Lump (&lumps)[2][4], SagittalProjection& out)
{
    static const char* segments[] = {"thigh", "shank", "foot"};
    const auto links = [](const Lump& l) {
        QString text = l.links.isEmpty() ? QStringLiteral("no link with mass") : l.links.join(QStringLiteral(", "));
        if (!l.massless.isEmpty())
            text += QStringLiteral("; mass 0 or no <inertial>: ") + l.massless.join(QStringLiteral(", "));
        return text;
    };
    for (int seg = 1; seg < 4; ++seg) {
        const Lump &l = lumps[0][seg], &r = lumps[1][seg];
        if (std::abs(l.mass - r.mass) <= kSideMassTolerance * std::max(l.mass, r.mass))
            continue;
        out.warnings << QStringLiteral("the left and right %1 masses differ: left %2 kg (%3), right %4 kg (%5): both "
                                       "legs take their mean %6 kg; give every link its <inertial> if one is missing")
                            .arg(QLatin1String(segments[seg - 1]))
                            .arg(l.mass, 0, 'g', 6)
                            .arg(links(l))
                            .arg(r.mass, 0, 'g', 6)
                            .arg(links(r))
                            .arg(0.5 * (l.mass + r.mass), 0, 'g', 6);
    }
}

void lumpMasses(const Frame& f, SagittalProjection& out)
{
    Lump lumps[2][4];  // [side][torso, thigh, shank, foot]; the torso is lumps[0][0]
    static const char* segments[] = {"thigh", "shank", "foot"};
    for (size_t i = 0; i < f.d.links.size(); ++i) {
        const UrdfLink& link = f.d.links[i];
        out.urdfMass += link.mass;
        const auto [side, seg] = segmentOf(f, int(i));
        if (link.mass <= 0.0) {
            lumps[side][seg].massless << QLatin1Char('"') + link.name + QLatin1Char('"');
            continue;
        }
        lumps[side][seg].links << QLatin1Char('"') + link.name + QLatin1Char('"');
        lumps[side][seg].mass += link.mass;
        lumps[side][seg].moment += link.mass * (f.frames[i] * link.com);
        out.lumped.push_back({link.name,
                              seg == 0 ? QStringLiteral("torso")
                                       : QStringLiteral("%1 %2").arg(side == 0 ? "left" : "right", segments[seg - 1]),
                              link.mass});
    }
    const Eigen::Vector2d torso = f.sagittal(lumps[0][0].com());
    out.biped.torso.mass = lumps[0][0].mass;
    out.biped.torso.comOffset = lumps[0][0].mass > 0.0 ? torso.y() : 0.0;
    out.droppedComOffset = lumps[0][0].mass > 0.0 ? std::abs(torso.x()) : 0.0;
    out.torsoComForward = lumps[0][0].mass > 0.0 ? torso.x() : 0.0;
    double droppedMoment = lumps[0][0].mass * out.torsoComForward;  // kg m, forward: what the robot file cannot keep
    double offsets[2][2];
    Eigen::Vector2d footCom[2];
    for (int side = 0; side < 2; ++side) {
        const UrdfLeg& leg = f.legs.legs[side];
        for (int seg = 0; seg < 2; ++seg) {
            const Eigen::Vector2d from = f.sagittal(f.jointAt(leg.pitch[size_t(seg)]));
            const Eigen::Vector2d axis = (f.sagittal(f.jointAt(leg.pitch[size_t(seg + 1)])) - from).normalized();
            const Eigen::Vector2d c = f.sagittal(lumps[side][seg + 1].com()) - from;
            offsets[side][seg] = c.dot(axis);
            if (lumps[side][seg + 1].mass > 0.0)
                out.droppedComOffset = std::max(out.droppedComOffset, std::abs(c.x() * axis.y() - c.y() * axis.x()));
            droppedMoment += lumps[side][seg + 1].mass * (c - c.dot(axis) * axis).x();
        }
        const Eigen::Vector2d ankle = f.sagittal(f.jointAt(leg.pitch[2]));
        const Eigen::Vector2d sole(ankle.x(), ankle.y() - out.legs[side].ankleHeight);
        footCom[side] = lumps[side][3].mass > 0.0 ? Eigen::Vector2d(f.sagittal(lumps[side][3].com()) - sole)
                                                  : Eigen::Vector2d::Zero();
    }
    out.biped.thigh = mergedSegment(out.biped.thigh.length, lumps[0][1], lumps[1][1], offsets[0][0], offsets[1][0]);
    out.biped.shank = mergedSegment(out.biped.shank.length, lumps[0][2], lumps[1][2], offsets[0][1], offsets[1][1]);
    const double mL = lumps[0][3].mass, mR = lumps[1][3].mass;
    out.biped.foot.mass = 0.5 * (mL + mR);
    out.biped.foot.com =
        mL + mR > 0.0 ? Eigen::Vector2d((mL * footCom[0] + mR * footCom[1]) / (mL + mR)) : Eigen::Vector2d::Zero();
    out.comShift = out.urdfMass > 0.0 ? -droppedMoment / out.urdfMass : 0.0;
    compareSides(lumps, out);
}

/// The dropped COM offsets' effect on the whole-body COM, a warning when it moves by more than a tenth of the sole:
/// enough to change where the robot balances over its feet.
void sayComShift(SagittalProjection& out)
{
    const double sole = out.biped.foot.heel + out.biped.foot.toe;
    if (std::abs(out.comShift) <= 0.1 * sole)
        return;
    const auto mm = [](double m) { return QString::number(std::abs(m) * 1e3, 'f', 1); };
    out.warnings << QStringLiteral("COM offsets a robot file cannot represent are dropped (the torso's COM lies %1 mm "
                                   "%2 the hips, a robot file keeps its height only; leg segments' COMs are put on "
                                   "their axes): the whole-body COM at the zero pose moves %3 mm %4, %5% of the "
                                   "sole's %6 mm; the walk balances the imported robot, not the URDF's")
                        .arg(mm(out.torsoComForward),
                             out.torsoComForward >= 0 ? QStringLiteral("ahead of") : QStringLiteral("behind"),
                             mm(out.comShift), out.comShift >= 0 ? QStringLiteral("forward") : QStringLiteral("back"))
                        .arg(100.0 * std::abs(out.comShift) / sole, 0, 'f', 0)
                        .arg(mm(sole));
}

/// Both legs' geometry as one (the mean, or the chosen leg), with a warning when they differ by more than 1 mm.
void mergeGeometry(SagittalProjection& out, LegChoice choice)
{
    const LegGeometry &l = out.legs[0], &r = out.legs[1];
    const double diff =
        std::max({std::abs(l.thigh - r.thigh), std::abs(l.shank - r.shank), std::abs(l.ankleHeight - r.ankleHeight),
                  std::abs(l.heel - r.heel), std::abs(l.toe - r.toe), (l.hip - r.hip).norm()});
    const double w = choice == LegChoice::Mean ? 0.5 : (choice == LegChoice::Left ? 1.0 : 0.0);
    const auto mix = [&](double a, double b) { return w * a + (1 - w) * b; };
    if (diff > kMm && choice == LegChoice::Mean)
        out.warnings << QStringLiteral("the left and right legs differ by up to %1 mm (lengths, foot, hip "
                                       "position): both take their mean; choose one with --leg left|right")
                            .arg(diff * 1e3, 0, 'f', 2);
    out.biped.thigh.length = mix(l.thigh, r.thigh);
    out.biped.shank.length = mix(l.shank, r.shank);
    out.biped.foot.ankleHeight = mix(l.ankleHeight, r.ankleHeight);
    out.biped.foot.heel = mix(l.heel, r.heel);
    out.biped.foot.toe = mix(l.toe, r.toe);
}

/// Each pitch joint's range: both legs' intersection (a warning when they differ).
void mergeLimits(SagittalProjection& out)
{
    static const char* roles[] = {"hip", "knee", "ankle"};
    JointSpec* specs[] = {&out.biped.hip, &out.biped.knee, &out.biped.ankle};
    for (int r = 0; r < 3; ++r) {
        const ImportedJoint &l = out.joints[size_t(r)], &rt = out.joints[size_t(r + 3)];
        specs[r]->name = QLatin1String(roles[r]);
        specs[r]->minRad = std::max(l.minRad, rt.minRad);
        specs[r]->maxRad = std::min(l.maxRad, rt.maxRad);
        const auto deg = [](double a) { return QString::number(a * 180.0 / kPi, 'g', 6); };
        if (specs[r]->minRad > specs[r]->maxRad) {
            out.refusal = QStringLiteral("joints \"%1\" [%2, %3] deg and \"%4\" [%5, %6] deg: the left and right %7 "
                                         "ranges do not overlap")
                              .arg(l.urdfJoint, deg(l.minRad), deg(l.maxRad), rt.urdfJoint, deg(rt.minRad),
                                   deg(rt.maxRad), QLatin1String(roles[r]));
            return;
        }
        if (std::abs(l.minRad - rt.minRad) > 1e-9 || std::abs(l.maxRad - rt.maxRad) > 1e-9)
            out.warnings << QStringLiteral("the %1 ranges differ (\"%2\" [%3, %4] deg, \"%5\" [%6, %7] deg): both "
                                           "take their intersection [%8, %9] deg")
                                .arg(QLatin1String(roles[r]), l.urdfJoint, deg(l.minRad), deg(l.maxRad), rt.urdfJoint,
                                     deg(rt.minRad), deg(rt.maxRad))
                                .arg(deg(specs[r]->minRad), deg(specs[r]->maxRad));
    }
}

/// The torso reaches from the hip to the highest point of what rides on it.
double torsoLength(const Frame& f)
{
    double top = 0.0;
    for (size_t i = 0; i < f.d.links.size(); ++i)
        if (segmentOf(f, int(i)).second == 0)
            top = std::max(top, f.support(int(i), f.legs.up) - f.origin.dot(f.legs.up));
    return top;
}

}  // namespace

}  // namespace gs

namespace gs {

SagittalProjection projectSagittal(const UrdfDescription& d, const MeshBoxes& boxes, const LegStructure& legs,
                                   LegChoice choice)
{
    Frame f{d, boxes, legs, zeroPoseFrames(d), Eigen::Vector3d::Zero()};
    f.origin = 0.5 * (f.jointAt(legs.legs[0].pitch[0]) + f.jointAt(legs.legs[1].pitch[0]));
    SagittalProjection out;
    for (int side = 0; side < 2; ++side)
        out.legs[side] = measureLeg(f, side, out);
    mergeGeometry(out, choice);
    for (int side = 0; side < 2; ++side)
        if (out.legs[side].ankleHeight < kMm || out.legs[side].heel + out.legs[side].toe < kMm) {
            out.refusal =
                QStringLiteral("foot \"%1\": the sole cannot be placed below the ankle \"%2\" (ankle height "
                               "%3 mm, sole %4 mm long): give the foot a collision box, or the mesh with "
                               "--package-path")
                    .arg(d.links[size_t(legs.legs[side].foot)].name, out.joints[size_t(3 * side + 2)].urdfJoint)
                    .arg(out.legs[side].ankleHeight * 1e3, 0, 'f', 1)
                    .arg((out.legs[side].heel + out.legs[side].toe) * 1e3, 0, 'f', 1);
            return out;
        }
    lumpMasses(f, out);
    sayComShift(out);
    out.biped.torso.length = torsoLength(f);
    if (out.biped.torso.length < kMm) {
        out.biped.torso.length = out.biped.thigh.length;
        out.warnings << QStringLiteral("nothing rides above the hips: the torso is given the thigh's length");
    }
    mergeLimits(out);
    return out;
}

}  // namespace gs
