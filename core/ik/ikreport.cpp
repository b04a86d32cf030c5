#include "ik/ikreport.h"

#include "base/units.h"

#include <QJsonArray>
#include <QTextStream>

namespace gs {

namespace {
QJsonArray pair(const Eigen::Vector2d& v) { return QJsonArray{v.x(), v.y()}; }
QString degrees(double rad) { return QString::number(radToDeg(rad), 'f', 3); }
}  // namespace

QJsonObject ikResultToJson(const IkResult& r, const IkGoal& goal, const KinematicModel& model,
                           const IkReportContext& context)
{
    QJsonArray angles, names;
    for (int i = 0; i < model.dof(); ++i) {
        angles.append(radToDeg(r.angles[i]));
        names.append(model.joints()[size_t(i)].name);
    }
    QJsonArray goals;
    for (size_t k = 0; k < goal.points.size(); ++k)
        goals.append(QJsonObject{{QStringLiteral("point"), goal.points[k].point},
                                 {QStringLiteral("target"), pair(goal.points[k].target)},
                                 {QStringLiteral("achieved"), pair(r.achieved[k])},
                                 {QStringLiteral("residual_m"), (r.achieved[k] - goal.points[k].target).norm()}});
    // The first point goal is the one the flat keys describe; an angle-only goal has none (JSON null).
    const bool hasPoint = !goal.points.empty();
    QJsonObject o{
        {QStringLiteral("status"), nameOf(r.status)},
        {QStringLiteral("robot"), context.robotName},
        {QStringLiteral("point_name"), hasPoint ? QJsonValue(goal.points.front().point) : QJsonValue()},
        {QStringLiteral("point"), hasPoint ? QJsonValue(pair(r.achieved.front())) : QJsonValue()},
        {QStringLiteral("target"), hasPoint ? QJsonValue(pair(goal.points.front().target)) : QJsonValue()},
        {QStringLiteral("residual_m"), r.residual},
        {QStringLiteral("goals"), goals},
        {QStringLiteral("joints"), names},
        {QStringLiteral("angles_deg"), angles},
        {QStringLiteral("com"), pair(r.com)},
        {QStringLiteral("angle_residual_deg"), radToDeg(r.angleResidual)},
        {QStringLiteral("fitness"), r.fitness},
        {QStringLiteral("iterations"), r.iterations},
        {QStringLiteral("evaluations"), double(r.evaluations)},
        {QStringLiteral("refinements"), r.refinements},
        {QStringLiteral("time_ms"), r.timeMs},
    };
    if (r.status == StopReason::Unreachable) {  // what the geometry proves: the distance no pose closes, and why
        o.insert(QStringLiteral("unreachable_by_m"), r.unreachableBy);
        o.insert(QStringLiteral("message"), r.message);
    }
    if (context.settings) {
        o.insert(QStringLiteral("tolerance_m"), context.settings->tolerance);
        o.insert(QStringLiteral("seed"), double(context.settings->pso.seed));  // exact: seeds are at most 2^53
    }
    return o;
}

QString ikResultText(const IkResult& r, const IkGoal& goal, const KinematicModel& model, const IkReportContext& context)
{
    QString s;
    QTextStream out(&s);
    out << "status      " << nameOf(r.status) << '\n';
    if (r.status == StopReason::Unreachable)
        out << "unreachable " << r.message << '\n';
    out << "robot       " << context.robotName << (context.robotNote.isEmpty() ? QString() : u' ' + context.robotNote)
        << '\n';
    for (size_t k = 0; k < goal.points.size(); ++k)
        out << QStringLiteral("%1  target (%2, %3) m, achieved (%4, %5) m, residual %6 m\n")
                   .arg(goal.points[k].point, -10)
                   .arg(goal.points[k].target.x(), 0, 'f', 6)
                   .arg(goal.points[k].target.y(), 0, 'f', 6)
                   .arg(r.achieved[k].x(), 0, 'f', 6)
                   .arg(r.achieved[k].y(), 0, 'f', 6)
                   .arg((r.achieved[k] - goal.points[k].target).norm(), 0, 'g', 3);
    for (size_t k = 0; k < goal.angles.size(); ++k)
        out << QStringLiteral("%1  target %2 deg, achieved %3 deg\n")
                   .arg(goal.angles[k].angle, -10)
                   .arg(degrees(goal.angles[k].targetRad))
                   .arg(degrees(r.achievedAngles[k]));
    out << "angles_deg ";
    for (int i = 0; i < model.dof(); ++i)
        out << ' ' << model.joints()[size_t(i)].name << '=' << degrees(r.angles[i]);
    out << '\n';
    out << QStringLiteral("solver      %1 iterations, %2 evaluations, %3 refinements, %4 ms\n")
               .arg(r.iterations)
               .arg(r.evaluations)
               .arg(r.refinements)
               .arg(r.timeMs, 0, 'f', 2);
    out.flush();
    return s;
}

}  // namespace gs
