#include "io/projectfile.h"

#include "gait/gaitfields.h"
#include "ik/ikfields.h"
#include "io/fieldjson.h"
#include "io/fileio.h"
#include "io/robotfile.h"
#include "pso/psofields.h"
#include "pso/psopresets.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace gs {

namespace {

/// "gait.keyframes": an array of objects, each read by its field table ("phase" required). Structural problems
/// go to r; refused values come back.
FieldErrors readKeyframes(JsonReader& r, const QJsonObject& gait, std::vector<SwingKeyframe>& out)
{
    FieldErrors errors;
    const QString arrayPath = QStringLiteral("gait.keyframes");
    const QJsonArray a = r.array(gait, "keyframes", QStringLiteral("gait"));
    std::vector<SwingKeyframe> keyframes;
    for (qsizetype i = 0; r.ok() && i < a.size(); ++i) {
        const QString path = JsonReader::index(arrayPath, i);
        if (!a[i].isObject()) {
            r.fail(path, a[i], QStringLiteral("must be an object"));
            break;
        }
        const QJsonObject o = a[i].toObject();
        SwingKeyframe k;
        const FieldErrors e = readFields(r, o, path, swingKeyframeFields(), k);
        if (r.ok() && !o.contains(QLatin1String("phase")))
            r.fail(JsonReader::join(path, QStringLiteral("phase")), QJsonValue(QJsonValue::Undefined),
                   QStringLiteral("required field is missing"));
        errors.insert(errors.end(), e.begin(), e.end());
        keyframes.push_back(k);
    }
    if (r.ok())
        out = std::move(keyframes);
    return errors;
}

}  // namespace

int readFormatHeader(JsonReader& r, const QJsonObject& root, const char* format, int oldest, int newest)
{
    const QString f = r.string(root, "format", QString());
    if (r.ok() && f != QLatin1String(format))
        r.fail(QStringLiteral("format"), QJsonValue(f), QStringLiteral("must be \"%1\"").arg(QLatin1String(format)));
    const int v = r.integer(root, "version", QString());
    if (r.ok() && (v < oldest || v > newest))
        r.fail(
            QStringLiteral("version"), QString::number(v),
            oldest == newest
                ? QStringLiteral("unsupported version (this build reads version %1)").arg(newest)
                : QStringLiteral("unsupported version (this build reads versions %1 to %2)").arg(oldest).arg(newest));
    return r.ok() ? v : 0;
}

ParametersRead readGaitParameters(const QJsonObject& root, const QString& fileLabel, GaitParameters& p, bool keyframes)
{
    JsonReader r(fileLabel);
    ParametersRead out;
    if (root.contains(QLatin1String("gait"))) {
        const QJsonObject o = r.object(root, "gait", QString());
        if (r.ok())
            out.errors = readFields(r, o, QStringLiteral("gait"), gaitFields(), p,
                                    keyframes ? QStringList{QStringLiteral("keyframes")} : QStringList{});
        if (r.ok() && keyframes && o.contains(QLatin1String("keyframes"))) {
            const FieldErrors k = readKeyframes(r, o, p.keyframes);
            out.errors.insert(out.errors.end(), k.begin(), k.end());
        }
    }
    if (r.ok() && root.contains(QLatin1String("pso"))) {
        QJsonObject o = r.object(root, "pso", QString());
        // Files of the version before the solver scaled with the robot carry refine_below_m, an absolute length the
        // solver no longer has (refine_below, a fraction of the robot's length, replaced it). It only chose when
        // the refinement starts, never what counts as converged, so it is read and dropped: the file still opens.
        if (o.value(QLatin1String("refine_below_m")).isDouble() && !o.contains(QLatin1String("refine_below")))
            o.remove(QLatin1String("refine_below_m"));
        if (r.ok() && o.contains(QLatin1String("preset"))) {  // first: the keys beside it override the preset's
            const QString name = r.string(o, "preset", QStringLiteral("pso"));
            const std::optional<PsoSettings> preset = withPsoPreset(name, p.ik.pso);
            if (r.ok() && !preset) {
                QStringList names;
                for (const PsoPresetInfo& i : psoPresets())
                    names << i.name;
                r.fail(QStringLiteral("pso.preset"), o.value(QLatin1String("preset")),
                       QStringLiteral("expected one of: %1").arg(names.join(QStringLiteral(", "))));
            }
            if (preset)
                p.ik.pso = *preset;
        }
        QStringList ikKeys{QStringLiteral("preset")};
        for (const Field<IkSettings>& f : ikFields())
            ikKeys << QLatin1String(f.info.key);
        if (r.ok()) {
            const FieldErrors pso = readFields(r, o, QStringLiteral("pso"), psoFields(), p.ik.pso, ikKeys);
            out.errors.insert(out.errors.end(), pso.begin(), pso.end());
        }
        if (r.ok()) {
            QStringList psoKeys{QStringLiteral("preset")};
            for (const Field<PsoSettings>& f : psoFields())
                psoKeys << QLatin1String(f.info.key);
            const FieldErrors ik = readFields(r, o, QStringLiteral("pso"), ikFields(), p.ik, psoKeys);
            out.errors.insert(out.errors.end(), ik.begin(), ik.end());
        }
    }
    if (!r.ok()) {
        out.error = r.error();
        out.errors.clear();
        return out;
    }
    // What the tables cannot see alone (the settings' cross-field rules), without repeating a range refused above.
    // A refused gait value was not applied (the struct holds the default there), so the keyframes' rules, which
    // depend on the other gait values, are judged only when none was refused.
    const bool gaitRefused = std::any_of(out.errors.begin(), out.errors.end(),
                                         [](const FieldError& x) { return x.path.startsWith(QLatin1String("gait.")); });
    for (const FieldError& e : p.validate())
        if (std::none_of(out.errors.begin(), out.errors.end(), [&](const FieldError& x) { return x.path == e.path; }) &&
            !(gaitRefused && e.path.startsWith(QLatin1String("gait.keyframes"))))
            out.errors.push_back(e);
    out.error = formatErrors(out.errors, fileLabel);
    return out;
}

QJsonObject gaitParametersToJson(const GaitParameters& p)
{
    QJsonObject o;
    writeFields(o, p, gaitFields());
    QJsonArray keyframes;
    for (const SwingKeyframe& k : p.keyframes) {
        QJsonObject ko;
        writeFields(ko, k, swingKeyframeFields());
        keyframes.append(ko);
    }
    o.insert(QStringLiteral("keyframes"), keyframes);
    return o;
}

QJsonObject psoSettingsToJson(const IkSettings& ik)
{
    QJsonObject o;
    writeFields(o, ik.pso, psoFields());
    writeFields(o, ik, ikFields());
    return o;
}

ProjectLoad parseProject(const QByteArray& json, const QString& fileLabel)
{
    JsonReader r(fileLabel);
    const std::optional<QJsonObject> root = r.parse(json);
    if (!root)
        return {std::nullopt, r.error(), {}};
    if (r.ok() && root->value(QLatin1String("format")).toString() == QLatin1String("gaitswarm-robot"))
        r.fail(QStringLiteral("format"), root->value(QLatin1String("format")),
               QStringLiteral("this is a robot file, not a project: pass it with --robot, or embed it as a "
                              "project's \"robot\" (docs/project-file.md)"));
    r.onlyKeys(*root, QString(), {"format", "version", "name", "robot", "gait", "pso"});
    const int version =
        readFormatHeader(r, *root, "gaitswarm-project", kOldestProjectFormatVersion, kProjectFormatVersion);
    if (!r.ok())
        return {std::nullopt, r.error(), {}};
    Project p;
    if (root->contains(QLatin1String("name"))) {
        p.name = r.name(*root, "name", QString());
        if (!r.ok())
            return {std::nullopt, r.error(), {}};
    }
    const QJsonValue robot = root->value(QLatin1String("robot"));
    if (robot.isString() && robot.toString() == QLatin1String("default")) {
        p.robot = defaultRobot();
    } else if (robot.isObject()) {
        RobotLoad l = parseRobot(robot.toObject(), fileLabel, QStringLiteral("robot"));
        if (!l.robot)
            return {std::nullopt, l.error, l.errors};
        p.robot = *l.robot;
    } else {
        r.fail(QStringLiteral("robot"), robot,
               QStringLiteral("must be \"default\" or a robot object (docs/robot-file.md)"));
        return {std::nullopt, r.error(), {}};
    }
    const ParametersRead read = readGaitParameters(*root, fileLabel, p.gait, version >= 2);
    if (!read.ok())
        return {std::nullopt, read.error, read.errors};
    if (const FieldErrors e = p.gait.validateFor(p.robot); !e.empty())
        return {std::nullopt, formatErrors(e, fileLabel), e};
    return {p, QString(), {}};
}

ProjectLoad loadProjectFile(const QString& path)
{
    QByteArray data;
    if (QString e = readWholeFile(path, data); !e.isEmpty())
        return {std::nullopt, e, {}};
    return parseProject(data, path);
}

Project defaultProject()
{
    ProjectLoad l = loadProjectFile(QString::fromLatin1(kDefaultProjectResource));
    Q_ASSERT_X(l.project, "defaultProject", qPrintable(l.error));  // a build defect, caught by the tests
    return *l.project;
}

bool Project::hasBuiltinRobot() const { return robot == defaultRobot(); }

QJsonObject projectToJson(const Project& p)
{
    return {{QStringLiteral("format"), QStringLiteral("gaitswarm-project")},
            {QStringLiteral("version"), kProjectFormatVersion},
            {QStringLiteral("name"), p.name},
            {QStringLiteral("robot"),
             p.hasBuiltinRobot() ? QJsonValue(QStringLiteral("default")) : QJsonValue(robotToJson(p.robot))},
            {QStringLiteral("gait"), gaitParametersToJson(p.gait)},
            {QStringLiteral("pso"), psoSettingsToJson(p.gait.ik)}};
}

QString saveProjectFile(const Project& p, const QString& path)
{
    return writeFileAtomically(path, QJsonDocument(projectToJson(p)).toJson(QJsonDocument::Indented));
}

}  // namespace gs
