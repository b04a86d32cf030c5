#include "urdf/urdfimportreport.h"

#include "base/units.h"

#include <QJsonArray>

#include <algorithm>

namespace gs {

namespace {

QString vec(const Eigen::Vector3d& v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x(), 0, 'f', 3).arg(v.y(), 0, 'f', 3).arg(v.z(), 0, 'f', 3);
}

QJsonArray vecJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

double maxLateral(const SagittalProjection& p)
{
    return std::max({p.legs[0].thighLateral, p.legs[0].shankLateral, p.legs[1].thighLateral, p.legs[1].shankLateral});
}

double totalMass(const BipedDescription& b) { return b.torso.mass + 2 * (b.thigh.mass + b.shank.mass + b.foot.mass); }

QString jointLines(const UrdfImport& r)
{
    QString out = QStringLiteral("Joints (GaitSwarm angle = sign x URDF angle + zero):\n");
    const JointSpec* specs[] = {&r.robot->biped.hip, &r.robot->biped.knee, &r.robot->biped.ankle};
    for (int i = 0; i < 6; ++i) {
        const ImportedJoint& j = r.projection.joints[size_t(i)];
        out += QStringLiteral("  %1 = %2 sign %3, zero %4 deg, range [%5, %6] deg: %7\n")
                   .arg(QLatin1String(kBipedJointNames[size_t(i)]), -11)
                   .arg(j.urdfJoint, -16)
                   .arg(j.sign > 0 ? QStringLiteral("+1") : QStringLiteral("-1"))
                   .arg(radToDeg(j.zeroOffset), 0, 'f', 3)
                   .arg(radToDeg(specs[i % 3]->minRad), 0, 'f', 3)
                   .arg(radToDeg(specs[i % 3]->maxRad), 0, 'f', 3)
                   .arg(j.why);
    }
    return out;
}

}  // namespace

QString importReportText(const UrdfImport& r)
{
    if (!r.robot)
        return r.refusal + QLatin1Char('\n');
    const UrdfDescription& u = *r.urdf;
    const LegStructure& l = *r.legs;
    const BipedDescription& b = r.robot->biped;
    const SagittalProjection& p = r.projection;
    QString out = QStringLiteral("URDF robot \"%1\" (%2): %3 links, %4 joints, %5 kg\n")
                      .arg(u.name, u.file)
                      .arg(u.links.size())
                      .arg(u.joints.size())
                      .arg(p.urdfMass, 0, 'g', 6);
    out += QStringLiteral("Legs from the trunk \"%1\": left to \"%2\", right to \"%3\"; left and right from %4\n")
               .arg(u.links[size_t(l.trunk)].name, u.links[size_t(l.legs[0].foot)].name,
                    u.links[size_t(l.legs[1].foot)].name, l.sidesFrom);
    out += QStringLiteral("Axes in the URDF's world: forward %1, up %2, left %3\n")
               .arg(vec(l.forward), vec(l.up), vec(l.left));
    out += jointLines(r);
    out +=
        QStringLiteral("Lengths: torso %1 m, thigh %2 m, shank %3 m; foot: ankle height %4 m, heel %5 m, toe %6 m "
                       "(%7)\n")
            .arg(b.torso.length, 0, 'f', 4)
            .arg(b.thigh.length, 0, 'f', 4)
            .arg(b.shank.length, 0, 'f', 4)
            .arg(b.foot.ankleHeight, 0, 'f', 4)
            .arg(b.foot.heel, 0, 'f', 4)
            .arg(b.foot.toe, 0, 'f', 4)
            .arg(p.legs[0].soleFromGeometry && p.legs[1].soleFromGeometry ? QStringLiteral("collision geometry")
                                                                          : QStringLiteral("the foot's link frames"));
    out += QStringLiteral("Masses: torso %1 kg, thigh %2 kg, shank %3 kg, foot %4 kg (each leg); total %5 kg\n")
               .arg(b.torso.mass, 0, 'f', 4)
               .arg(b.thigh.mass, 0, 'f', 4)
               .arg(b.shank.mass, 0, 'f', 4)
               .arg(b.foot.mass, 0, 'f', 4)
               .arg(totalMass(b), 0, 'f', 4);
    QStringList lumped;
    for (const LumpedLink& k : p.lumped)
        lumped << QStringLiteral("%1 %2 kg -> %3").arg(k.link).arg(k.mass, 0, 'g', 6).arg(k.segment);
    out += QStringLiteral("Lumped: %1\n").arg(lumped.join(QStringLiteral(", ")));
    out += QStringLiteral("Frozen at 0: %1\n")
               .arg(r.frozen.isEmpty() ? QStringLiteral("none") : r.frozen.join(QStringLiteral(", ")));
    out += QStringLiteral("Dropped: lateral offsets up to %1 mm; COM offsets across a segment up to %2 mm (the "
                          "whole-body COM moves %3 mm forward at the zero pose)\n")
               .arg(1e3 * maxLateral(p), 0, 'f', 1)
               .arg(1e3 * p.droppedComOffset, 0, 'f', 1)
               .arg(1e3 * p.comShift, 0, 'f', 1);
    for (const QString& w : r.warnings)
        out += QStringLiteral("Warning: %1\n").arg(w);
    return out;
}

QJsonObject importReportJson(const UrdfImport& r)
{
    QJsonObject o{{QStringLiteral("status"), r.robot ? QStringLiteral("imported") : QStringLiteral("refused")}};
    if (!r.robot) {
        o.insert(QStringLiteral("refusal"), r.refusal);
        return o;
    }
    const BipedDescription& b = r.robot->biped;
    const SagittalProjection& p = r.projection;
    const JointSpec* specs[] = {&b.hip, &b.knee, &b.ankle};
    QJsonArray joints;
    for (int i = 0; i < 6; ++i) {
        const ImportedJoint& j = p.joints[size_t(i)];
        joints.append(QJsonObject{{QStringLiteral("joint"), QLatin1String(kBipedJointNames[size_t(i)])},
                                  {QStringLiteral("urdf_joint"), j.urdfJoint},
                                  {QStringLiteral("sign"), j.sign},
                                  {QStringLiteral("zero_deg"), radToDeg(j.zeroOffset)},
                                  {QStringLiteral("min_deg"), radToDeg(specs[i % 3]->minRad)},
                                  {QStringLiteral("max_deg"), radToDeg(specs[i % 3]->maxRad)},
                                  {QStringLiteral("why"), j.why}});
    }
    QJsonArray lumped;
    for (const LumpedLink& k : p.lumped)
        lumped.append(QJsonObject{{QStringLiteral("link"), k.link},
                                  {QStringLiteral("segment"), k.segment},
                                  {QStringLiteral("mass_kg"), k.mass}});
    o.insert(QStringLiteral("robot"), r.robot->name);
    o.insert(QStringLiteral("urdf"), r.urdf->file);
    o.insert(QStringLiteral("joints"), joints);
    o.insert(QStringLiteral("lengths_m"), QJsonObject{{QStringLiteral("torso"), b.torso.length},
                                                      {QStringLiteral("thigh"), b.thigh.length},
                                                      {QStringLiteral("shank"), b.shank.length},
                                                      {QStringLiteral("ankle_height"), b.foot.ankleHeight},
                                                      {QStringLiteral("heel"), b.foot.heel},
                                                      {QStringLiteral("toe"), b.foot.toe}});
    o.insert(QStringLiteral("masses_kg"), QJsonObject{{QStringLiteral("torso"), b.torso.mass},
                                                      {QStringLiteral("thigh"), b.thigh.mass},
                                                      {QStringLiteral("shank"), b.shank.mass},
                                                      {QStringLiteral("foot"), b.foot.mass},
                                                      {QStringLiteral("total"), totalMass(b)},
                                                      {QStringLiteral("urdf_total"), p.urdfMass}});
    o.insert(QStringLiteral("lumped"), lumped);
    o.insert(QStringLiteral("frozen"), QJsonArray::fromStringList(r.frozen));
    o.insert(QStringLiteral("dropped"), QJsonObject{{QStringLiteral("lateral_offset_m"), maxLateral(p)},
                                                    {QStringLiteral("com_offset_m"), p.droppedComOffset},
                                                    {QStringLiteral("com_shift_m"), p.comShift}});
    o.insert(QStringLiteral("axes"), QJsonObject{{QStringLiteral("forward"), vecJson(r.legs->forward)},
                                                 {QStringLiteral("up"), vecJson(r.legs->up)},
                                                 {QStringLiteral("left"), vecJson(r.legs->left)}});
    o.insert(QStringLiteral("sides_from"), r.legs->sidesFrom);
    o.insert(QStringLiteral("warnings"), QJsonArray::fromStringList(r.warnings));
    return o;
}

}  // namespace gs
