#include "sim/simfile.h"

#include "io/fileio.h"
#include "io/robotfile.h"
#include "kinematics/jointtable.h"
#include "sim/simverdict.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>

#include <cmath>
#include <numbers>

namespace gs {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
const char* const kLegPoints[] = {"knee", "ankle", "foot", "toe", "heel"};
// Rows of SimFrame::pose.points (BipedModel's order): left_* from 12, right_* from 17.
constexpr int kHipRow = 0, kTopRow = 1, kLeftRow = 12, kRightRow = 17;

/// Degrees from radians, to 1e-9 degree: 300 deg/s reads back as 300, not 299.99999999999994.
double deg(double rad) { return std::round(rad / kDeg * 1e9) / 1e9; }
QString num(double v) { return std::isfinite(v) ? QString::number(v, 'g', QLocale::FloatingPointShortest) : QString(); }
QJsonValue jnum(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }
QJsonArray pair(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
QJsonArray six(const Vector6d& v, double scale)
{
    QJsonArray a;
    for (int j = 0; j < 6; ++j)
        a.append(v[j] * scale);
    return a;
}
}  // namespace

QStringList simCsvColumns()
{
    QStringList c{QStringLiteral("time_s"),
                  QStringLiteral("phase"),
                  QStringLiteral("stance"),
                  QStringLiteral("left_contact"),
                  QStringLiteral("right_contact"),
                  QStringLiteral("left_planned_down"),
                  QStringLiteral("right_planned_down")};
    for (const char* suffix : {"_deg", "_target_deg", "_torque_nm"})
        for (const char* j : kBipedJointNames)
            c << QLatin1String(j) + QLatin1String(suffix);
    c << QStringLiteral("com_x_m") << QStringLiteral("com_y_m") << QStringLiteral("plan_com_x_m")
      << QStringLiteral("plan_com_y_m") << QStringLiteral("zmp_x_m") << QStringLiteral("plan_zmp_x_m")
      << QStringLiteral("stance_foot_x_m") << QStringLiteral("plan_stance_foot_x_m") << QStringLiteral("ground_fx_n")
      << QStringLiteral("ground_fy_n") << QStringLiteral("left_load_n") << QStringLiteral("right_load_n")
      << QStringLiteral("torso_pitch_deg") << QStringLiteral("hip_x_m") << QStringLiteral("hip_y_m")
      << QStringLiteral("torso_top_x_m") << QStringLiteral("torso_top_y_m");
    for (const char* side : {"left", "right"})
        for (const char* p : kLegPoints)
            c << QStringLiteral("%1_%2_x_m").arg(QLatin1String(side), QLatin1String(p))
              << QStringLiteral("%1_%2_y_m").arg(QLatin1String(side), QLatin1String(p));
    c << QStringLiteral("left_sole_deg") << QStringLiteral("right_sole_deg") << QStringLiteral("com_error_m")
      << QStringLiteral("tracking_error_deg");
    return c;
}

QByteArray simToCsv(const SimResult& result)
{
    QString out = simCsvColumns().join(u',') + u'\n';
    for (const SimFrame& f : result.frames) {
        QStringList row{num(f.time),
                        phaseName(f.phase),
                        sideName(f.stance),
                        QString::number(int(f.contact[0])),
                        QString::number(int(f.contact[1])),
                        QString::number(int(f.plannedDown[0])),
                        QString::number(int(f.plannedDown[1]))};
        for (const Vector6d* v : {&f.angles, &f.targets})
            for (int j = 0; j < 6; ++j)
                row << num((*v)[j] / kDeg);
        for (int j = 0; j < 6; ++j)
            row << num(f.torques[j]);
        const auto& P = f.pose.points;
        row << num(f.com.x()) << num(f.com.y()) << num(f.planCom.x()) << num(f.planCom.y()) << num(f.zmp)
            << num(f.planZmp) << num(f.stanceFootX) << num(f.planStanceFootX) << num(f.groundForce.x())
            << num(f.groundForce.y()) << num(f.soleLoad[0]) << num(f.soleLoad[1]) << num(f.pose.angles[0] / kDeg)
            << num(P[kHipRow].x()) << num(P[kHipRow].y()) << num(P[kTopRow].x()) << num(P[kTopRow].y());
        for (int first : {kLeftRow, kRightRow})
            for (int p = 0; p < 5; ++p)
                row << num(P[size_t(first + p)].x()) << num(P[size_t(first + p)].y());
        row << num(f.pose.angles[1] / kDeg) << num(f.pose.angles[2] / kDeg) << num(f.comError)
            << num(f.trackingError / kDeg);
        out += row.join(u',') + u'\n';
    }
    return out.toUtf8();
}

QJsonObject simSettingsToJson(const SimSettings& s)
{
    QJsonArray overrides;
    for (size_t j = 0; j < kBipedJointNames.size(); ++j)
        if (s.servo.maxSpeedOverride[j] || s.servo.stallTorqueOverride[j]) {
            QJsonObject o{{QStringLiteral("joint"), QLatin1String(kBipedJointNames[j])}};
            if (const auto& v = s.servo.maxSpeedOverride[j])
                o.insert(QStringLiteral("max_speed_deg_s"), deg(*v));
            if (const auto& v = s.servo.stallTorqueOverride[j])
                o.insert(QStringLiteral("stall_torque_nm"), *v);
            overrides.append(o);
        }
    QJsonObject verdict;
    for (const Field<SimVerdictSettings>& f : simVerdictFields())
        verdict.insert(QLatin1String(f.info.key), std::round(f.fileValue(s.verdict) * 1e9) / 1e9);
    return {{QStringLiteral("engine"), simEngineName(s.engine)},
            {QStringLiteral("world"), simWorldName(s.world)},
            {QStringLiteral("hip_width_m"), s.hipWidth},
            {QStringLiteral("time_step_s"), s.timeStep},
            {QStringLiteral("velocity_iterations"), s.velocityIterations},
            {QStringLiteral("position_iterations"), s.positionIterations},
            {QStringLiteral("length_scale"), s.lengthScale},
            {QStringLiteral("friction"), s.friction},
            {QStringLiteral("settle_time_s"), s.settleTime},
            {QStringLiteral("contact_width_m"), s.contactWidth},
            {QStringLiteral("fall_hip_fraction"), s.fallHipFraction},
            {QStringLiteral("servo"), QJsonObject{{QStringLiteral("default_max_speed_deg_s"), deg(s.servo.maxSpeed)},
                                                  {QStringLiteral("default_stall_torque_nm"), s.servo.stallTorque},
                                                  {QStringLiteral("position_gain"), s.servo.positionGain},
                                                  {QStringLiteral("velocity_feedforward"), s.servo.velocityFeedforward},
                                                  {QStringLiteral("overrides"), overrides}}},
            {QStringLiteral("verdict"), verdict}};
}

namespace {

/// Each servo's figures; `over` gets the joints over their stall torque.
QJsonArray jointsToJson(const SimReport& r, QJsonArray& over)
{
    QJsonArray joints;
    for (const SimJointReport& j : r.joints) {
        joints.append(QJsonObject{
            {QStringLiteral("joint"), j.servo.joint},
            {QStringLiteral("stall_torque_nm"), j.servo.stallTorque},
            {QStringLiteral("stall_torque_from"), servoSourceName(j.servo.torqueFrom)},
            {QStringLiteral("max_speed_deg_s"), deg(j.servo.maxSpeed)},
            {QStringLiteral("max_speed_from"), servoSourceName(j.servo.speedFrom)},
            {QStringLiteral("max_torque_nm"), j.maxTorque},
            {QStringLiteral("max_torque_time_s"), j.maxTorque > 0.0 ? QJsonValue(j.maxTorqueTime) : QJsonValue()},
            {QStringLiteral("peak_torque_nm"), j.peakTorque},
            {QStringLiteral("torque_ratio"), j.maxTorque / j.servo.stallTorque},
            {QStringLiteral("saturated_s"), j.saturatedTime},
            {QStringLiteral("first_saturation_s"), jnum(j.firstSaturation)},
            {QStringLiteral("over_stall"), j.overStall()},
            {QStringLiteral("rms_error_deg"), j.rmsError / kDeg},
            {QStringLiteral("max_error_deg"), j.maxError / kDeg},
            {QStringLiteral("max_error_time_s"), j.maxError > 0.0 ? QJsonValue(j.maxErrorTime) : QJsonValue()},
            {QStringLiteral("max_joint_speed_deg_s"), j.maxSpeed / kDeg},
            {QStringLiteral("work_j"), j.work},
        });
        if (j.overStall())
            over.append(j.servo.joint);
    }
    return joints;
}

/// Each check; `failed` gets the names of those not met.
QJsonArray checksToJson(const SimReport& r, QJsonArray& failed)
{
    QJsonArray checks;
    for (const SimCheck& c : r.checks) {
        checks.append(QJsonObject{{QStringLiteral("name"), c.name},
                                  {QStringLiteral("value"), jnum(c.value)},
                                  {QStringLiteral("limit"), jnum(c.limit)},
                                  {QStringLiteral("unit"), c.unit},
                                  {QStringLiteral("met"), c.met},
                                  {QStringLiteral("detail"), c.detail}});
        if (!c.met)
            failed.append(c.name);
    }
    return checks;
}

}  // namespace

QJsonObject simReportToJson(const SimReport& r)
{
    QJsonArray over, failed;
    const QJsonArray joints = jointsToJson(r, over);
    QJsonArray steps;
    for (const SimStepReport& s : r.steps)
        steps.append(QJsonObject{{QStringLiteral("step"), s.step},
                                 {QStringLiteral("stance"), sideName(s.stance)},
                                 {QStringLiteral("slip_m"), s.slip}});
    const auto foot = [](const SimFootReport& f) {
        return QJsonObject{{QStringLiteral("off_while_planned_down_s"), f.offWhilePlannedDown},
                           {QStringLiteral("on_while_planned_up_s"), f.onWhilePlannedUp}};
    };
    const QJsonArray checks = checksToJson(r, failed);
    return {
        {QStringLiteral("ok"), r.ok()},
        {QStringLiteral("checks"), checks},
        {QStringLiteral("failed_checks"), failed},
        {QStringLiteral("walked"), r.walked()},
        {QStringLiteral("fell"), r.fell},
        {QStringLiteral("fall_time_s"), jnum(r.fallTime)},
        {QStringLiteral("fall_reason"), fallReasonName(r.fallReason)},
        {QStringLiteral("fall_direction"), fallDirectionName(r.fallDirection)},
        {QStringLiteral("fall_part"), r.fallPart},
        {QStringLiteral("fall_hip_height_m"), r.fallHipHeight},
        {QStringLiteral("over_stall"), r.overStall()},
        {QStringLiteral("over_stall_joints"), over},
        {QStringLiteral("duration_s"), r.duration},
        {QStringLiteral("engine_steps"), double(r.engineSteps)},
        {QStringLiteral("feet"),
         QJsonObject{{QStringLiteral("left"), foot(r.feet[0])}, {QStringLiteral("right"), foot(r.feet[1])}}},
        {QStringLiteral("distance_m"), r.distance},
        {QStringLiteral("planned_distance_m"), r.plannedDistance},
        {QStringLiteral("planned_walk_distance_m"), r.plannedWalkDistance},
        {QStringLiteral("end_torso_pitch_deg"), r.endTorsoPitch / kDeg},
        {QStringLiteral("max_torso_pitch_deg"), r.maxTorsoPitch / kDeg},
        {QStringLiteral("max_torso_pitch_time_s"), r.maxTorsoPitchTime},
        {QStringLiteral("plan_max_torso_pitch_deg"), r.planMaxTorsoPitch / kDeg},
        {QStringLiteral("steps"), steps},
        {QStringLiteral("max_slip_m"), r.maxSlip},
        {QStringLiteral("joints"), joints},
        {QStringLiteral("max_com_error_m"), r.maxComError},
        {QStringLiteral("rms_com_error_m"), r.rmsComError},
        {QStringLiteral("max_zmp_error_m"), r.maxZmpError},
        {QStringLiteral("rms_zmp_error_m"), r.rmsZmpError},
        {QStringLiteral("max_com_error_world_m"), r.maxComErrorWorld},
        {QStringLiteral("rms_com_error_world_m"), r.rmsComErrorWorld},
        {QStringLiteral("max_zmp_error_world_m"), r.maxZmpErrorWorld},
        {QStringLiteral("rms_zmp_error_world_m"), r.rmsZmpErrorWorld},
        {QStringLiteral("zmp_frames"), r.zmpFrames},
    };
}

QJsonObject simToJson(const SimResult& result)
{
    QJsonArray frames;
    for (const SimFrame& f : result.frames) {
        QJsonObject points{{QStringLiteral("hip"), pair(f.pose.points[kHipRow])},
                           {QStringLiteral("torso_top"), pair(f.pose.points[kTopRow])}};
        for (int side = 0; side < 2; ++side)
            for (int p = 0; p < 5; ++p)
                points.insert(QStringLiteral("%1_%2").arg(side == 0 ? QLatin1String("left") : QLatin1String("right"),
                                                          QLatin1String(kLegPoints[p])),
                              pair(f.pose.points[size_t((side == 0 ? kLeftRow : kRightRow) + p)]));
        frames.append(QJsonObject{
            {QStringLiteral("time_s"), f.time},
            {QStringLiteral("phase"), phaseName(f.phase)},
            {QStringLiteral("stance"), sideName(f.stance)},
            {QStringLiteral("contact"), QJsonArray{f.contact[0], f.contact[1]}},
            {QStringLiteral("planned_down"), QJsonArray{f.plannedDown[0], f.plannedDown[1]}},
            {QStringLiteral("angles_deg"), six(f.angles, 1.0 / kDeg)},
            {QStringLiteral("targets_deg"), six(f.targets, 1.0 / kDeg)},
            {QStringLiteral("torques_nm"), six(f.torques, 1.0)},
            {QStringLiteral("com"), pair(f.com)},
            {QStringLiteral("plan_com"), pair(f.planCom)},
            {QStringLiteral("zmp_x"), jnum(f.zmp)},
            {QStringLiteral("plan_zmp_x"), f.planZmp},
            {QStringLiteral("stance_foot_x"), f.stanceFootX},
            {QStringLiteral("plan_stance_foot_x"), f.planStanceFootX},
            {QStringLiteral("ground_force"), pair(f.groundForce)},
            {QStringLiteral("sole_load_n"), QJsonArray{f.soleLoad[0], f.soleLoad[1]}},
            {QStringLiteral("torso_pitch_deg"), f.pose.angles[0] / kDeg},
            {QStringLiteral("left_sole_deg"), f.pose.angles[1] / kDeg},
            {QStringLiteral("right_sole_deg"), f.pose.angles[2] / kDeg},
            {QStringLiteral("points"), points},
            {QStringLiteral("com_error_m"), f.comError},
            {QStringLiteral("tracking_error_deg"), f.trackingError / kDeg},
        });
    }
    QJsonArray joints;
    for (const char* j : kBipedJointNames)
        joints.append(QLatin1String(j));
    return {{QStringLiteral("format"), QStringLiteral("gaitswarm-sim")},
            {QStringLiteral("version"), kSimFormatVersion},
            {QStringLiteral("robot"), robotToJson(result.robot)},
            {QStringLiteral("gravity"), result.gravity},
            {QStringLiteral("settings"), simSettingsToJson(result.settings)},
            {QStringLiteral("cancelled"), result.cancelled},
            {QStringLiteral("report"), simReportToJson(result.report)},
            {QStringLiteral("joints"), joints},
            {QStringLiteral("frames"), frames}};
}

QString saveSim(const SimResult& result, const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("json"))
        return writeFileAtomically(path, QJsonDocument(simToJson(result)).toJson(QJsonDocument::Indented));
    if (suffix == QLatin1String("csv"))
        return writeFileAtomically(path, simToCsv(result));
    return QStringLiteral("%1: unknown simulation file type \"%2\" (expected .csv or .json)").arg(path, suffix);
}

}  // namespace gs
