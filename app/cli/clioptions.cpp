#include "cli/clioptions.h"

#include "base/units.h"
#include "cli/fieldoptions.h"
#include "ik/ikfields.h"
#include "pso/psofields.h"
#include "pso/psopresets.h"
#include "terminal/terminal.h"

#include <QTextStream>

#include <cmath>
#include <numbers>

namespace gs::cli {

void addRobotOptions(QCommandLineParser& p)
{
    p.addOption(
        {QStringLiteral("robot"),
         QStringLiteral("Robot description file (JSON, docs/robot-file.md). Default: the built-in 6-servo biped."),
         QStringLiteral("FILE")});
}

void addPsoOptions(QCommandLineParser& p)
{
    const IkSettings defaults;
    QStringList presets;
    for (const PsoPresetInfo& i : psoPresets())
        presets << QStringLiteral("'%1' (%2)").arg(i.name, i.description);
    p.addOption({QStringLiteral("preset"),
                 QStringLiteral("Named swarm settings, applied before the other options (file key pso.preset): ") +
                     presets.join(QStringLiteral("; ")) + u'.',
                 QStringLiteral("NAME")});
    p.addOption({QStringLiteral("inertia"),
                 QStringLiteral("Inertia weight: a number W in [0, 1.5] (the constant model; file keys pso.inertia "
                                "and pso.w; default 0.7298), 'linear' (0.9 -> 0.4 over the iterations, Shi and "
                                "Eberhart) or 'constriction' (Clerc: chi 0.7298, c1 = c2 = 2.05)."),
                 QStringLiteral("W|linear|constriction")});
    addFieldOptions(p, psoFields(), defaults.pso, QStringLiteral("pso"));
    addFieldOptions(p, ikFields(), defaults, QStringLiteral("pso"));
    p.addOption({QStringLiteral("no-refine"),
                 QStringLiteral("Pure PSO: no damped-least-squares refinement of the swarm's best (file key "
                                "pso.refine = false).")});
}

bool parseArguments(QCommandLineParser& p, const QStringList& arguments)
{
    const QCommandLineOption help = p.addHelpOption();
    if (!p.parse(arguments))
        throw BadInput{p.errorText()};
    if (p.isSet(help)) {
        QTextStream(terminal(stdout)) << p.helpText();
        return false;
    }
    return true;
}

void rejectExtraArguments(const QCommandLineParser& p)
{
    if (p.positionalArguments().size() > 1)
        throw BadInput{
            QStringLiteral("unexpected argument \"%1\" (options start with --)").arg(p.positionalArguments().at(1))};
}

double parseNumber(const QString& option, const QString& text)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw BadInput{QStringLiteral("--%1 %2: not a finite number").arg(option, text)};
    return v;
}

long long parseInteger(const QString& option, const QString& text, long long min, long long max)
{
    bool ok = false;
    const long long v = text.trimmed().toLongLong(&ok);
    if (!ok)
        throw BadInput{QStringLiteral("--%1 %2: not an integer").arg(option, text)};
    if (v < min || v > max)
        throw BadInput{QStringLiteral("--%1 %2: must lie in [%3, %4]").arg(option, text).arg(min).arg(max)};
    return v;
}

Eigen::Vector2d parsePoint(const QString& option, const QString& text)
{
    const QStringList parts = text.split(u',');
    if (parts.size() != 2)
        throw BadInput{QStringLiteral("--%1 %2: expected X,Y in metres (for example 0.05,0.02)").arg(option, text)};
    bool okX = false, okY = false;
    const Eigen::Vector2d v(parts[0].trimmed().toDouble(&okX), parts[1].trimmed().toDouble(&okY));
    if (!okX || !okY || !v.allFinite())
        throw BadInput{QStringLiteral("--%1 %2: not a finite number pair X,Y (metres)").arg(option, text)};
    if (v.cwiseAbs().maxCoeff() > 1000.0)
        throw BadInput{QStringLiteral("--%1 %2: must lie within 1000 m of the origin").arg(option, text)};
    return v;
}

RobotDescription robotFrom(const QCommandLineParser& p)
{
    if (!p.isSet(QStringLiteral("robot")))
        return defaultRobot();
    const RobotLoad l = loadRobotFile(p.value(QStringLiteral("robot")));
    if (!l.robot)
        throw BadInput{l.error};
    return *l.robot;
}

IkSettings ikSettingsFrom(const QCommandLineParser& p, IkSettings s)
{
    if (p.isSet(QStringLiteral("preset"))) {
        const QString name = p.value(QStringLiteral("preset"));
        const std::optional<PsoSettings> preset = withPsoPreset(name, s.pso);
        if (!preset) {
            QStringList names;
            for (const PsoPresetInfo& i : psoPresets())
                names << i.name;
            throw BadInput{
                QStringLiteral("--preset %1: expected one of: %2").arg(name, names.join(QStringLiteral(", ")))};
        }
        s.pso = *preset;
    }
    if (p.isSet(QStringLiteral("inertia"))) {
        const QString v = p.value(QStringLiteral("inertia"));
        if (auto m = inertiaModeFromString(v); m == InertiaMode::Constriction) {
            s.pso.useConstriction();  // c1 = c2 = 2.05 unless --c1/--c2 say otherwise, below
        } else if (m == InertiaMode::Linear) {
            s.pso.inertia = InertiaMode::Linear;
        } else {
            bool ok = false;
            s.pso.inertia = InertiaMode::Constant;
            s.pso.w = v.trimmed().toDouble(&ok);
            if (!ok || !std::isfinite(s.pso.w))
                throw BadInput{QStringLiteral("--inertia %1: expected a number, linear or constriction").arg(v)};
        }
    }
    applyFieldOptions(p, psoFields(), s.pso);
    applyFieldOptions(p, ikFields(), s);
    if (p.isSet(QStringLiteral("no-refine")))
        s.refine = false;
    if (const FieldErrors e = s.validate(); !e.empty())
        throw BadInput{formatErrors(e)};
    return s;
}

}  // namespace gs::cli
