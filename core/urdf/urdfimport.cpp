#include "urdf/urdfimport.h"

#include "base/units.h"
#include "kinematics/robotvalidation.h"
#include "urdf/meshbounds.h"
#include "urdf/urdfreader.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

QString deg(double rad) { return QString::number(radToDeg(rad), 'g', 6); }

/// Every collision mesh bounded where it can be: what could not be in `problems`, a file found by another case in
/// `notes` (both by the URDF's filename).
MeshBoxes boundMeshes(const UrdfDescription& d, const QString& dir, const QStringList& packagePaths,
                      QMap<QString, QString>& problems, QMap<QString, QString>& notes)
{
    MeshBoxes boxes(d.links.size());
    for (size_t l = 0; l < d.links.size(); ++l)
        for (const UrdfShape& s : d.links[l].collisions) {
            if (s.kind != UrdfShape::Kind::Mesh) {
                boxes[l].push_back(std::nullopt);
                continue;
            }
            const MeshBounds b = boundMesh(s.meshFile, dir, packagePaths);
            boxes[l].push_back(b.box);
            if (!b.box)
                problems.insert(s.meshFile, b.problem);
            if (!b.note.isEmpty())
                notes.insert(s.meshFile, b.note);
        }
    return boxes;
}

/// What a value moved into the robot file's range does to the imported robot.
QString movedEffect(RobotNumber kind, bool raised)
{
    if (kind == RobotNumber::StallTorque)
        return raised ? QStringLiteral("the simulation and the torque check take the servo as stronger than the URDF "
                                       "says")
                      : QStringLiteral("the simulation saturates the servo there and the torque check flags the "
                                       "frames above it: the servo is weaker than the URDF says");
    return raised ? QStringLiteral("the stream may command steps faster than the URDF's joint can turn")
                  : QStringLiteral("the stream slows every step faster than that: the servo is slower than the URDF "
                                   "says");
}

/// `value` (internal units) moved into the robot file's range for `kind`, with a warning naming the URDF joint when
/// it had to be and what that does: a placeholder such as velocity="100" (rad/s) must not make the whole import fail.
double inFileRange(RobotNumber kind, double value, const QString& joint, const char* attribute, QStringList& warnings)
{
    const FieldInfo& f = robotNumber(kind);
    const double v = std::clamp(value, f.min * f.scale, f.max * f.scale);
    if (v != value)
        warnings << QStringLiteral("joint \"%1\": <limit %2=\"%3\"> is %4 %5, outside what a robot file takes [%6, %7] "
                                   "%5: %8 %5 used; %9")
                        .arg(joint, QLatin1String(attribute))
                        .arg(value, 0, 'g', 6)
                        .arg(value / f.scale, 0, 'g', 6)
                        .arg(QLatin1String(f.unit))
                        .arg(f.min)
                        .arg(f.max)
                        .arg(v / f.scale, 0, 'g', 6)
                        .arg(movedEffect(kind, v > value));
    return v;
}

/// The defaults a pitch joint takes when its <limit effort velocity> is 0 (urdfdom reads a missing attribute as 0).
void sayDefaults(const ImportedJoint& j, const ServoCalibration& c, QStringList& warnings)
{
    QStringList taken;
    if (!(j.effort > 0.0))
        taken << QStringLiteral("stall_torque_nm %1 for effort=\"%2\"").arg(c.stallTorque).arg(j.effort);
    if (!(j.velocity > 0.0))
        taken << QStringLiteral("max_speed_deg_s %1 for velocity=\"%2\"").arg(radToDeg(c.maxSpeed)).arg(j.velocity);
    if (!taken.isEmpty())
        warnings << QStringLiteral("joint \"%1\": <limit> gives no effort or velocity (0, or not written): the robot "
                                   "file's defaults taken: %2; set the servo's own in the robot file, the simulation "
                                   "and the stream use them")
                        .arg(j.urdfJoint, taken.join(QStringLiteral(", ")));
}

std::vector<ServoCalibration> calibrationFor(const SagittalProjection& p, QStringList& warnings)
{
    std::vector<ServoCalibration> out;
    const JointSpec* specs[] = {&p.biped.hip, &p.biped.knee, &p.biped.ankle};
    const auto [lo, hi] = servoRangeDeg(kImportedServoFamily);
    for (int i = 0; i < 6; ++i) {
        const ImportedJoint& j = p.joints[size_t(i)];
        ServoCalibration c;
        c.joint = QLatin1String(kBipedJointNames[size_t(i)]);
        c.servoId = i + 1;
        c.family = kImportedServoFamily;
        c.direction = j.sign;
        c.minRad = specs[i % 3]->minRad;
        c.maxRad = specs[i % 3]->maxRad;
        c.offsetRad = degToRad(0.5 * (lo + hi)) - j.sign * j.zeroOffset;
        const double a = c.offsetRad + c.direction * c.minRad, b = c.offsetRad + c.direction * c.maxRad;
        if (std::min(a, b) < degToRad(lo) || std::max(a, b) > degToRad(hi)) {
            c.offsetRad = degToRad(0.5 * (lo + hi)) - c.direction * 0.5 * (c.minRad + c.maxRad);
            warnings << QStringLiteral("%1: the range does not fit the servo with its centre at the URDF's zero: "
                                       "offset_deg %2 puts the range's middle at the servo's centre")
                            .arg(c.joint, deg(c.offsetRad));
        }
        if (j.velocity > 0.0)
            c.maxSpeed = inFileRange(RobotNumber::MaxSpeed, j.velocity, j.urdfJoint, "velocity", warnings);
        if (j.effort > 0.0)
            c.stallTorque = inFileRange(RobotNumber::StallTorque, j.effort, j.urdfJoint, "effort", warnings);
        sayDefaults(j, c, warnings);
        out.push_back(c);
    }
    return out;
}

/// A pitch range more than a turn wide, or with an end past a turn (exporters write +-2 pi and more for joints
/// that are free in practice), narrowed to [-180, 180] deg: the most a leg joint can use, and what a 360-degree
/// servo can take. Said in `warnings`; a range that does not meet [-180, 180] is left for the validation to name.
void narrowToOneTurn(BipedDescription& b, QStringList& warnings)
{
    const std::pair<const char*, JointSpec*> joints[] = {{"hip", &b.hip}, {"knee", &b.knee}, {"ankle", &b.ankle}};
    for (const auto& [name, j] : joints) {
        const bool tooWide =
            j->maxRad - j->minRad > 2.0 * kPi || std::abs(j->minRad) > 2.0 * kPi || std::abs(j->maxRad) > 2.0 * kPi;
        const double lo = std::max(j->minRad, -kPi), hi = std::min(j->maxRad, kPi);
        if (!tooWide || lo > hi)
            continue;
        warnings << QStringLiteral("the %1 range [%2, %3] deg is more than a turn: narrowed to [%4, %5] deg")
                        .arg(QLatin1String(name), deg(j->minRad), deg(j->maxRad), deg(lo), deg(hi));
        j->minRad = lo;
        j->maxRad = hi;
    }
}

QString sourceText(const UrdfImport& r, const UrdfImportOptions& o)
{
    const SagittalProjection& p = r.projection;
    QStringList parts;
    parts << QStringLiteral("Imported from the URDF %1 (robot \"%2\") by GaitSwarm's URDF import (docs/urdf-import.md)")
                 .arg(QFileInfo(r.urdf->file).fileName(), r.urdf->name);
    QStringList mapping;
    for (int i = 0; i < 6; ++i)
        mapping << QStringLiteral("%1=%2 (%3%4)")
                       .arg(QLatin1String(kBipedJointNames[size_t(i)]), p.joints[size_t(i)].urdfJoint,
                            p.joints[size_t(i)].sign > 0 ? QStringLiteral("axis right") : QStringLiteral("axis left"),
                            p.joints[size_t(i)].zeroOffset == 0.0
                                ? QString()
                                : QStringLiteral(", URDF zero at %1 deg").arg(deg(p.joints[size_t(i)].zeroOffset)));
    parts << QStringLiteral("joints: ") + mapping.join(QStringLiteral(", "));
    parts << QStringLiteral("left and right from %1").arg(r.legs->sidesFrom);
    parts << QStringLiteral("frozen at 0: %1")
                 .arg(r.frozen.isEmpty() ? QStringLiteral("none") : r.frozen.join(QStringLiteral(", ")));
    parts << QStringLiteral("geometry: %1")
                 .arg(o.leg == LegChoice::Mean   ? QStringLiteral("both legs' mean")
                      : o.leg == LegChoice::Left ? QStringLiteral("the left leg")
                                                 : QStringLiteral("the right leg"));
    parts << QStringLiteral("masses: %1 kg in %2 links, every one on the segment it rides on, both legs' mean")
                 .arg(p.urdfMass)
                 .arg(p.lumped.size());
    parts << QStringLiteral("dropped: lateral offsets up to %1 mm, COM offsets across a segment up to %2 mm (the "
                            "whole-body COM moves %3 mm forward at the zero pose)")
                 .arg(1e3 * std::max({p.legs[0].thighLateral, p.legs[0].shankLateral, p.legs[1].thighLateral,
                                      p.legs[1].shankLateral}),
                      0, 'f', 1)
                 .arg(1e3 * p.droppedComOffset, 0, 'f', 1)
                 .arg(1e3 * p.comShift, 0, 'f', 1);
    parts << QStringLiteral("calibration: servo ids 1-6 in joint order, dxl_x, centre at the URDF's zero (set your "
                            "own ids and offsets); max_speed_deg_s and stall_torque_nm from <limit velocity effort>");
    for (const QString& w : r.warnings)
        parts << QStringLiteral("warning: ") + w;
    return parts.join(QStringLiteral("; ")) + QLatin1Char('.');
}

void listFrozen(UrdfImport& r)
{
    for (int side = 0; side < 2; ++side)
        for (const int j : r.legs->legs[side].frozen)
            r.frozen << QStringLiteral("%1 (%2, %3 leg)")
                            .arg(r.urdf->joints[size_t(j)].name,
                                 QLatin1String(urdfJointTypeName(r.urdf->joints[size_t(j)].type)),
                                 side == 0 ? QStringLiteral("left") : QStringLiteral("right"));
}

/// Empty unless a pitch joint's <limit> has lower above upper (urdfdom takes it as written) or equal to it (the
/// joint cannot move: a walk on it converges on no frame).
QString reversedLimit(const UrdfDescription& d, const LegStructure& legs)
{
    for (const UrdfLeg& leg : legs.legs)
        for (const int j : leg.pitch) {
            const UrdfJoint& u = d.joints[size_t(j)];
            if (u.lower >= u.upper)
                return QStringLiteral("joint \"%1\": <limit lower=\"%2\" upper=\"%3\">: %4 (rad)")
                    .arg(u.name)
                    .arg(u.lower)
                    .arg(u.upper)
                    .arg(u.lower > u.upper ? QStringLiteral("lower is above upper")
                                           : QStringLiteral("lower equals upper, the joint cannot move: give its "
                                                            "range, or make it a fixed joint if it is one"));
        }
    return QString();
}

/// Empty unless a moving joint of a leg follows another (<mimic>): GaitSwarm drives its pitch joints on their own
/// and holds the others at 0, which would break the coupling silently.
QString mimicInLeg(const UrdfDescription& d, const LegStructure& legs)
{
    for (int side = 0; side < 2; ++side) {
        std::vector<int> joints = legs.legs[side].frozen;
        joints.insert(joints.end(), legs.legs[side].pitch.begin(), legs.legs[side].pitch.end());
        for (const int j : joints)
            if (const UrdfJoint& u = d.joints[size_t(j)]; !u.mimics.isEmpty())
                return QStringLiteral("joint \"%1\" of the %2 leg: <mimic joint=\"%3\">: it follows \"%3\", and "
                                      "GaitSwarm moves each leg joint on its own (or holds it at 0); remove the "
                                      "<mimic>, or make the joint fixed")
                    .arg(u.name, side == 0 ? QStringLiteral("left") : QStringLiteral("right"), u.mimics);
    }
    return QString();
}

}  // namespace

UrdfImport importUrdf(const UrdfDescription& urdf, const QString& urdfDir, const UrdfImportOptions& options)
{
    UrdfImport r;
    r.urdf = urdf;
    const auto refuse = [&](const QString& why) {
        r.refusal = QStringLiteral("%1: %2").arg(urdf.file, why);
        return r;
    };
    double mass = 0.0;
    for (const UrdfLink& l : urdf.links) {
        if (!std::isfinite(l.mass) || l.mass < 0.0)
            return refuse(QStringLiteral("link \"%1\": <inertial><mass value> = %2: a mass must be a finite number "
                                         "of kg, 0 or more")
                              .arg(l.name)
                              .arg(l.mass));
        mass += l.mass;
    }
    if (!(mass > 0.0))
        return refuse(QStringLiteral("no link has a mass (no <inertial><mass> anywhere): GaitSwarm needs the masses"));
    QMap<QString, QString> meshProblems, meshNotes;
    const MeshBoxes boxes = boundMeshes(urdf, urdfDir, options.packagePaths, meshProblems, meshNotes);
    const LegDetection found = detectLegs(urdf, boxes, options.map);
    if (!found.legs)
        return refuse(found.refusal);
    r.legs = found.legs;
    if (const QString e = reversedLimit(urdf, *r.legs); !e.isEmpty())
        return refuse(e);
    if (const QString e = mimicInLeg(urdf, *r.legs); !e.isEmpty())
        return refuse(e);
    listFrozen(r);
    r.projection = projectSagittal(urdf, boxes, *r.legs, options.leg);
    if (!r.projection.refusal.isEmpty())  // with the meshes not found or not read: which file, where it was looked for
        return refuse(meshProblems.isEmpty() ? r.projection.refusal
                                             : r.projection.refusal + QStringLiteral("; ") +
                                                   QStringList(meshProblems.values()).join(QStringLiteral("; ")));
    r.warnings << meshNotes.values() << meshProblems.values();
    r.warnings << r.projection.warnings;
    narrowToOneTurn(r.projection.biped, r.warnings);
    RobotDescription robot;
    robot.name = urdf.name;
    robot.type = RobotType::Biped;
    robot.biped = r.projection.biped;
    robot.calibration = calibrationFor(r.projection, r.warnings);
    robot.source = sourceText(r, options);
    if (const FieldErrors errors = validate(robot); !errors.empty())
        return refuse(QStringLiteral("the imported robot is not valid: ") + formatErrors(errors));
    r.robot = robot;
    return r;
}

UrdfImport importUrdf(const QString& path, const UrdfImportOptions& options)
{
    const UrdfRead read = readUrdfFile(path);
    if (!read.robot) {
        UrdfImport r;
        r.refusal = read.error;
        return r;
    }
    return importUrdf(*read.robot, QFileInfo(path).absolutePath(), options);
}

}  // namespace gs
