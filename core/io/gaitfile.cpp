#include "io/gaitfile.h"

#include "base/units.h"
#include "io/fileio.h"
#include "io/gaitcheck.h"
#include "io/jsonreader.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/jointtable.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>

#include <algorithm>
#include <iterator>

namespace gs {

namespace {

QString num(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }
QJsonArray pair(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

std::optional<GaitPhase> phaseFromName(const QString& s)
{
    for (GaitPhase p : {GaitPhase::DoubleSupport, GaitPhase::SingleLeft, GaitPhase::SingleRight})
        if (phaseName(p) == s)
            return p;
    return std::nullopt;
}
}  // namespace

QStringList gaitCsvColumns()
{
    QStringList c{QStringLiteral("time_s"), QStringLiteral("phase"), QStringLiteral("step"), QStringLiteral("stance"),
                  QStringLiteral("stance_foot_x_m")};
    for (const char* j : kBipedJointNames)
        c << QStringLiteral("%1_deg").arg(QLatin1String(j));
    c << QStringLiteral("com_ref_x_m") << QStringLiteral("com_ref_y_m") << QStringLiteral("com_x_m")
      << QStringLiteral("com_y_m") << QStringLiteral("swing_ref_x_m") << QStringLiteral("swing_ref_y_m")
      << QStringLiteral("swing_x_m") << QStringLiteral("swing_y_m") << QStringLiteral("zmp_ref_x_m")
      << QStringLiteral("zmp_x_m") << QStringLiteral("support_min_x_m") << QStringLiteral("support_max_x_m")
      << QStringLiteral("com_margin_m") << QStringLiteral("zmp_margin_m") << QStringLiteral("ankle_torque_nm")
      << QStringLiteral("status") << QStringLiteral("residual_m") << QStringLiteral("angle_residual_deg")
      << QStringLiteral("iterations") << QStringLiteral("evaluations") << QStringLiteral("stable");
    return c;
}

QByteArray gaitToCsv(const Gait& gait)
{
    QString out = gaitCsvColumns().join(u',') + u'\n';
    for (const GaitFrame& f : gait.frames) {
        QStringList row{num(f.time), phaseName(f.phase), QString::number(f.step), sideName(f.stance), num(f.stanceX)};
        for (int j = 0; j < f.angles.size(); ++j)
            row << num(f.angles[j] / kRadPerDeg);
        row << num(f.comRef.x()) << num(f.comRef.y()) << num(f.com.x()) << num(f.com.y()) << num(f.swingRef.x())
            << num(f.swingRef.y()) << num(f.swing.x()) << num(f.swing.y()) << num(f.zmpRef) << num(f.zmp)
            << num(f.supportMin) << num(f.supportMax) << num(f.comMargin) << num(f.zmpMargin) << num(f.ankleTorque)
            << nameOf(f.status) << num(f.residual) << num(f.angleResidual / kRadPerDeg) << QString::number(f.iterations)
            << QString::number(f.evaluations) << QString::number(int(f.stable()));
        out += row.join(u',') + u'\n';
    }
    return out.toUtf8();
}

QJsonObject qualityToJson(const QualityReport& q)
{
    QJsonObject limits;  // only the joints that explain something
    for (size_t j = 0; j < q.limitHits.size() && j < std::size(kBipedJointNames); ++j)
        if (q.limitHits[j] > 0)
            limits.insert(QLatin1String(kBipedJointNames[j]), q.limitHits[j]);
    return {{QStringLiteral("ok"), q.ok()},
            {QStringLiteral("not_converged_at_limit"), limits},
            {QStringLiteral("frames"), q.frames},
            {QStringLiteral("frames_not_converged"), q.framesNotConverged},
            {QStringLiteral("frames_unstable"), q.framesUnstable},
            {QStringLiteral("frames_zmp_outside"), q.framesZmpOutside},
            {QStringLiteral("frames_over_speed"), q.framesOverSpeed},
            {QStringLiteral("max_com_error_m"), q.maxComError},
            {QStringLiteral("max_swing_error_m"), q.maxSwingError},
            {QStringLiteral("min_com_margin_m"), q.minComMargin},
            {QStringLiteral("min_zmp_margin_m"), q.minZmpMargin},
            {QStringLiteral("max_joint_step_deg"), q.maxJointStep / kRadPerDeg},
            {QStringLiteral("max_joint_speed_deg_s"), q.maxJointSpeed / kRadPerDeg},
            {QStringLiteral("max_reroot_jump_m"), q.maxRerootJump},
            {QStringLiteral("evaluations"), double(q.evaluations)},
            {QStringLiteral("time_ms"), q.timeMs}};
}

QJsonObject gaitToJson(const Gait& gait)
{
    QJsonArray frames;
    for (const GaitFrame& f : gait.frames) {
        QJsonArray angles;
        for (int j = 0; j < f.angles.size(); ++j)
            angles.append(f.angles[j] / kRadPerDeg);
        frames.append(QJsonObject{{QStringLiteral("time_s"), f.time},
                                  {QStringLiteral("phase"), phaseName(f.phase)},
                                  {QStringLiteral("step"), f.step},
                                  {QStringLiteral("stance"), sideName(f.stance)},
                                  {QStringLiteral("stance_foot_x"), f.stanceX},
                                  {QStringLiteral("angles_deg"), angles},
                                  {QStringLiteral("com_ref"), pair(f.comRef)},
                                  {QStringLiteral("com"), pair(f.com)},
                                  {QStringLiteral("swing_ref"), pair(f.swingRef)},
                                  {QStringLiteral("swing"), pair(f.swing)},
                                  {QStringLiteral("zmp_ref_x"), f.zmpRef},
                                  {QStringLiteral("zmp_x"), f.zmp},
                                  {QStringLiteral("support_x"), QJsonArray{f.supportMin, f.supportMax}},
                                  {QStringLiteral("com_margin_m"), f.comMargin},
                                  {QStringLiteral("zmp_margin_m"), f.zmpMargin},
                                  {QStringLiteral("ankle_torque_nm"), f.ankleTorque},
                                  {QStringLiteral("status"), nameOf(f.status)},
                                  {QStringLiteral("residual_m"), f.residual},
                                  {QStringLiteral("angle_residual_deg"), f.angleResidual / kRadPerDeg},
                                  {QStringLiteral("iterations"), f.iterations},
                                  {QStringLiteral("evaluations"), double(f.evaluations)}});
    }
    QJsonArray joints;
    for (const char* j : kBipedJointNames)
        joints.append(QLatin1String(j));
    return {{QStringLiteral("format"), QStringLiteral("gaitswarm-gait")},
            {QStringLiteral("version"), kGaitFormatVersion},
            {QStringLiteral("robot"), robotToJson(gait.robot)},
            {QStringLiteral("gait"), gaitParametersToJson(gait.parameters)},
            {QStringLiteral("pso"), psoSettingsToJson(gait.parameters.ik)},
            {QStringLiteral("cancelled"), gait.cancelled},
            {QStringLiteral("quality"), qualityToJson(gait.quality)},
            {QStringLiteral("joints"), joints},
            {QStringLiteral("frames"), frames}};
}

std::vector<OutputFile> gaitOutputFiles(const Gait& gait, const QString& path, QString* error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("json"))
        return {{path, QJsonDocument(gaitToJson(gait)).toJson(QJsonDocument::Indented)}};
    if (suffix != QLatin1String("csv")) {
        if (error)
            *error = QStringLiteral("%1: unknown gait file type \"%2\" (expected .csv or .json)").arg(path, suffix);
        return {};
    }
    QJsonObject report = qualityToJson(gait.quality);
    report.insert(QStringLiteral("format"), QStringLiteral("gaitswarm-gait-quality"));
    report.insert(QStringLiteral("version"), kGaitQualityFormatVersion);
    report.insert(QStringLiteral("gait_file"), QFileInfo(path).fileName());
    report.insert(QStringLiteral("cancelled"), gait.cancelled);
    report.insert(QStringLiteral("robot"), gait.robot.name);
    report.insert(QStringLiteral("seed"), double(gait.parameters.ik.pso.seed));
    return {{path, gaitToCsv(gait)}, {gaitQualityPath(path), QJsonDocument(report).toJson(QJsonDocument::Indented)}};
}

QString gaitQualityPath(const QString& csvPath) { return csvPath + QStringLiteral(".quality.json"); }

QString saveGait(const Gait& gait, const QString& path)
{
    QString error;
    const std::vector<OutputFile> files = gaitOutputFiles(gait, path, &error);
    if (!error.isEmpty())
        return error;
    // Every file written in full before any replaces what was there (the CSV and its quality file together).
    return writeFilesAtomically(files);
}

namespace {

/// `o[key]` as [x, y] (the path names it); zero after an error.
Eigen::Vector2d readPair(JsonReader& r, const QJsonObject& o, const char* key, const QString& path)
{
    const QJsonArray a = r.array(o, key, path);
    if (r.ok() && a.size() != 2)
        r.fail(JsonReader::join(path, QString::fromLatin1(key)), QJsonValue(a), QStringLiteral("must be [x, y]"));
    const QString p = JsonReader::join(path, QString::fromLatin1(key));
    return r.ok()
               ? Eigen::Vector2d(r.numberAt(a[0], JsonReader::index(p, 0)), r.numberAt(a[1], JsonReader::index(p, 1)))
               : Eigen::Vector2d::Zero();
}

/// One frame of a gait file, `path` its place ("frames[3]").
GaitFrame readFrame(JsonReader& r, const QJsonObject& o, const QString& path)
{
    r.onlyKeys(o, path,
               {"time_s",
                "phase",
                "step",
                "stance",
                "stance_foot_x",
                "angles_deg",
                "com_ref",
                "com",
                "swing_ref",
                "swing",
                "zmp_ref_x",
                "zmp_x",
                "support_x",
                "com_margin_m",
                "zmp_margin_m",
                "ankle_torque_nm",
                "status",
                "residual_m",
                "angle_residual_deg",
                "iterations",
                "evaluations"});
    GaitFrame f;
    f.time = r.number(o, "time_s", path);
    const auto phase = phaseFromName(r.string(o, "phase", path));
    if (r.ok() && !phase)
        r.fail(JsonReader::join(path, QStringLiteral("phase")), o.value(QLatin1String("phase")),
               QStringLiteral("expected double, single_left or single_right"));
    f.phase = phase.value_or(GaitPhase::DoubleSupport);
    f.step = r.integer(o, "step", path);
    const QString stance = r.string(o, "stance", path);
    if (r.ok() && stance != QLatin1String("left") && stance != QLatin1String("right"))
        r.fail(JsonReader::join(path, QStringLiteral("stance")), o.value(QLatin1String("stance")),
               QStringLiteral("expected left or right"));
    f.stance = stance == QLatin1String("right") ? Side::Right : Side::Left;
    f.stanceX = r.number(o, "stance_foot_x", path);
    const QJsonArray angles = r.array(o, "angles_deg", path);
    if (r.ok() && angles.size() != BipedModel::kDof)
        r.fail(JsonReader::join(path, QStringLiteral("angles_deg")), QJsonValue(angles),
               QStringLiteral("must hold 6 angles"));
    f.angles.resize(BipedModel::kDof);
    for (int j = 0; r.ok() && j < BipedModel::kDof; ++j)
        f.angles[j] =
            r.numberAt(angles[j], JsonReader::index(JsonReader::join(path, QStringLiteral("angles_deg")), j)) *
            kRadPerDeg;
    const auto vec = [&](const char* key) { return readPair(r, o, key, path); };
    f.comRef = vec("com_ref");
    f.com = vec("com");
    f.swingRef = vec("swing_ref");
    f.swing = vec("swing");
    f.zmpRef = r.number(o, "zmp_ref_x", path);
    f.zmp = r.number(o, "zmp_x", path);
    const Eigen::Vector2d support = vec("support_x");
    f.supportMin = support.x();
    f.supportMax = support.y();
    f.comMargin = r.number(o, "com_margin_m", path);
    f.zmpMargin = r.number(o, "zmp_margin_m", path);
    f.ankleTorque = r.number(o, "ankle_torque_nm", path);
    const auto status = stopReasonFromString(r.string(o, "status", path));
    if (r.ok() && !status)
        r.fail(JsonReader::join(path, QStringLiteral("status")), o.value(QLatin1String("status")),
               QStringLiteral("unknown status"));
    f.status = status.value_or(StopReason::InvalidInput);
    f.residual = r.number(o, "residual_m", path);
    f.angleResidual = r.number(o, "angle_residual_deg", path) * kRadPerDeg;
    f.iterations = r.integer(o, "iterations", path);
    f.evaluations = r.integer64(o, "evaluations", path);
    r.nonNegative(f.iterations, JsonReader::join(path, QStringLiteral("iterations")));
    r.nonNegative(double(f.evaluations), JsonReader::join(path, QStringLiteral("evaluations")));
    return f;
}

/// The stored quality report, as written (evaluateFrames() recomputes one from the angles, for a check).
QualityReport readQuality(JsonReader& r, const QJsonObject& root, size_t frameCount)
{
    const QJsonObject q = r.object(root, "quality", QString());
    const QString qp = QStringLiteral("quality");
    r.onlyKeys(q, qp,
               {"ok", "not_converged_at_limit", "frames", "frames_not_converged", "frames_unstable",
                "frames_zmp_outside", "frames_over_speed", "max_com_error_m", "max_swing_error_m", "min_com_margin_m",
                "min_zmp_margin_m", "max_joint_step_deg", "max_joint_speed_deg_s", "max_reroot_jump_m", "evaluations",
                "time_ms"});
    QualityReport rep;
    rep.frames = r.integer(q, "frames", qp);
    rep.framesNotConverged = r.integer(q, "frames_not_converged", qp);
    rep.framesUnstable = r.integer(q, "frames_unstable", qp);
    rep.framesZmpOutside = r.integer(q, "frames_zmp_outside", qp);
    rep.framesOverSpeed = r.integer(q, "frames_over_speed", qp);
    rep.maxComError = r.number(q, "max_com_error_m", qp);
    rep.maxSwingError = r.number(q, "max_swing_error_m", qp);
    rep.minComMargin = r.number(q, "min_com_margin_m", qp);
    rep.minZmpMargin = r.number(q, "min_zmp_margin_m", qp);
    rep.maxJointStep = r.number(q, "max_joint_step_deg", qp) * kRadPerDeg;
    rep.maxJointSpeed = r.number(q, "max_joint_speed_deg_s", qp) * kRadPerDeg;
    rep.maxRerootJump = r.number(q, "max_reroot_jump_m", qp);
    rep.evaluations = r.integer64(q, "evaluations", qp);
    rep.timeMs = r.number(q, "time_ms", qp);
    rep.limitHits.assign(std::size(kBipedJointNames), 0);
    if (r.ok() && !q.value(QLatin1String("not_converged_at_limit")).isObject())
        r.fail(QStringLiteral("quality.not_converged_at_limit"), q.value(QLatin1String("not_converged_at_limit")),
               QStringLiteral("must be an object of joint names to frame counts"));
    const QJsonObject limits = q.value(QLatin1String("not_converged_at_limit")).toObject();
    for (auto it = limits.begin(); r.ok() && it != limits.end(); ++it) {
        const auto j = std::find_if(std::begin(kBipedJointNames), std::end(kBipedJointNames),
                                    [&](const char* n) { return it.key() == QLatin1String(n); });
        if (j == std::end(kBipedJointNames))
            r.fail(QStringLiteral("quality.not_converged_at_limit.") + it.key(), it.value(),
                   QStringLiteral("no joint of that name"));
        else
            rep.limitHits[size_t(j - std::begin(kBipedJointNames))] = int(r.nonNegative(
                r.integer(limits, it.key().toLatin1().constData(), QStringLiteral("quality.not_converged_at_limit")),
                QStringLiteral("quality.not_converged_at_limit.") + it.key()));
    }
    for (const auto& [key, value] : {std::pair{"frames", rep.frames},
                                     {"frames_not_converged", rep.framesNotConverged},
                                     {"frames_unstable", rep.framesUnstable},
                                     {"frames_zmp_outside", rep.framesZmpOutside},
                                     {"frames_over_speed", rep.framesOverSpeed}})
        r.nonNegative(value, JsonReader::join(qp, QLatin1String(key)));
    r.nonNegative(double(rep.evaluations), QStringLiteral("quality.evaluations"));
    if (r.ok() && rep.frames != int(frameCount))
        r.fail(QStringLiteral("quality.frames"), q.value(QLatin1String("frames")),
               QStringLiteral("the file holds %1 frames").arg(frameCount));
    return rep;
}

}  // namespace

GaitLoad parseGaitJson(const QByteArray& json, const QString& fileLabel)
{
    JsonReader r(fileLabel);
    const std::optional<QJsonObject> root = r.parse(json);
    if (!root)
        return {std::nullopt, r.error()};
    r.onlyKeys(*root, QString(),
               {"format", "version", "robot", "gait", "pso", "cancelled", "quality", "joints", "frames"});
    const int version = readFormatHeader(r, *root, "gaitswarm-gait", kOldestGaitFormatVersion, kGaitFormatVersion);
    if (!r.ok())
        return {std::nullopt, r.error()};
    Gait g;
    RobotLoad robot = parseRobot(r.object(*root, "robot", QString()), fileLabel, QStringLiteral("robot"));
    if (!robot.robot)
        return {std::nullopt, r.ok() ? robot.error : r.error()};
    g.robot = *robot.robot;
    if (const ParametersRead read = readGaitParameters(*root, fileLabel, g.parameters, version >= 2); !read.ok())
        return {std::nullopt, read.error};
    if (const FieldErrors e = g.parameters.validateFor(g.robot); !e.empty())
        return {std::nullopt, formatErrors(e, fileLabel)};
    if (root->contains(QLatin1String("cancelled")) && !root->value(QLatin1String("cancelled")).isBool())
        r.fail(QStringLiteral("cancelled"), root->value(QLatin1String("cancelled")),
               QStringLiteral("must be true or false"));
    g.cancelled = root->value(QLatin1String("cancelled")).toBool();
    const QJsonArray frames = r.array(*root, "frames", QString());
    for (qsizetype i = 0; r.ok() && i < frames.size(); ++i) {
        const QString path = JsonReader::index(QStringLiteral("frames"), i);
        if (!frames[i].isObject()) {
            r.fail(path, frames[i], QStringLiteral("must be an object"));
            break;
        }
        g.frames.push_back(readFrame(r, frames[i].toObject(), path));
    }
    if (!r.ok())
        return {std::nullopt, r.error()};
    g.quality = readQuality(r, *root, g.frames.size());
    if (!r.ok())
        return {std::nullopt, r.error()};
    // What the file claims, against what its robot, parameters, times and angles give (io/gaitcheck.h).
    if (const QString e = checkGait(g, fileLabel); !e.isEmpty())
        return {std::nullopt, e};
    return {g, QString()};
}

GaitLoad loadGaitJson(const QString& path)
{
    QByteArray data;
    if (QString e = readWholeFile(path, data); !e.isEmpty())
        return {std::nullopt, e};
    return parseGaitJson(data, path);
}

}  // namespace gs
