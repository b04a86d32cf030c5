#include "cli/simulatecommand.h"

#include "cli/clioptions.h"
#include "cli/fieldoptions.h"
#include "io/fileio.h"
#include "io/gaitfile.h"
#include "sim/simfile.h"
#include "sim/simreporttext.h"
#include "sim/simrobot.h"
#include "sim/simverdict.h"
#include "terminal/terminal.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>

namespace gs::cli {

namespace {

/// --friction and the sim and sim.verdict fields, validated.
SimSettings simSettingsFrom(const QCommandLineParser& p)
{
    SimSettings settings;
    if (p.isSet(QStringLiteral("friction")))
        settings.friction = parseNumber(QStringLiteral("friction"), p.value(QStringLiteral("friction")));
    applyFieldOptions(p, simFields(), settings);
    applyFieldOptions(p, simVerdictFields(), settings.verdict);
    if (const QString e = settings.validate(); !e.isEmpty())
        throw BadInput{e.startsWith(QLatin1String("sim.friction")) ? QStringLiteral("--friction: ") + e : e};
    return settings;
}

/// The report on stdout: text, or one JSON object with --json.
void printSimResult(const QCommandLineParser& p, const SimResult& res, const QString& gaitPath, const QString& out)
{
    QTextStream o2(terminal(stdout));
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject j = simReportToJson(res.report);
        j.insert(QStringLiteral("gait_file"), gaitPath);
        j.insert(QStringLiteral("robot"), res.robot.name);
        j.insert(QStringLiteral("frames"), int(res.frames.size()));
        j.insert(QStringLiteral("settings"), simSettingsToJson(res.settings));
        j.insert(QStringLiteral("time_ms"), res.report.wallMs);
        if (p.isSet(QStringLiteral("out")))
            j.insert(QStringLiteral("file"), out);
        o2 << QJsonDocument(j).toJson(QJsonDocument::Compact) << '\n';
    } else {
        o2 << simReportText(res, int(res.frames.size()));
        if (p.isSet(QStringLiteral("out")))
            o2 << "written     " << out << '\n';
    }
}

}  // namespace

int runSimulate(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Play a gait on a simulated robot (rigid bodies in Box2D's plane, or MuJoCo's sagittal or free world: "
        "--engine, --world; servos with speed and stall-torque limits) and report whether it walked or fell, how its "
        "feet, torso and servos fared, and its COM and ZMP against the plan (docs/simulation.md). The walk is planar: "
        "in the free world a robot without lateral balance falls sideways.\n"
        "The verdict is six checks, each with its value and limit: upright, distance, tracking, stall_torque, "
        "feet_down, no_fall (the options below set the limits).\n"
        "Exit codes: 0 every check met, 1 a check failed (the report names it; the file is still written), 2 bad "
        "input."));
    p.addPositionalArgument(QStringLiteral("simulate"), QStringLiteral("The command."));
    p.addOptions({
        {QStringLiteral("gait"), QStringLiteral("Gait file to simulate (JSON, as `gait --out FILE.json` writes)."),
         QStringLiteral("FILE.json")},
        {QStringLiteral("robot"),
         QStringLiteral("Robot file to simulate instead of the one the gait holds (docs/robot-file.md)."),
         QStringLiteral("FILE")},
        {QStringLiteral("friction"), QStringLiteral("Coulomb friction between the feet and the ground (default 0.8)."),
         QStringLiteral("MU")},
        {QStringLiteral("out"),
         QStringLiteral(
             "Also write the simulated frames: FILE.csv (one row a frame) or FILE.json (report and frames)."),
         QStringLiteral("FILE")},
        {QStringLiteral("json"), QStringLiteral("Print the report as one JSON object.")},
    });
    const SimSettings defaults;
    addFieldOptions(p, simFields(), defaults, QStringLiteral("sim"));
    addFieldOptions(p, simVerdictFields(), defaults.verdict, QStringLiteral("sim.verdict"));
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    if (!p.isSet(QStringLiteral("gait")))
        throw BadInput{QStringLiteral("--gait FILE.json is required")};
    const QString out = p.value(QStringLiteral("out"));
    if (p.isSet(QStringLiteral("out"))) {
        const QString suffix = QFileInfo(out).suffix().toLower();
        if (suffix != QLatin1String("csv") && suffix != QLatin1String("json"))
            throw BadInput{QStringLiteral("--out %1: the file must end in .csv or .json").arg(out)};
    }
    const SimSettings settings = simSettingsFrom(p);
    const QString gaitPath = p.value(QStringLiteral("gait"));
    if (p.isSet(QStringLiteral("out"))) {  // before any work: never over an input, a device or a missing folder
        std::vector<LabelledPath> inputs{{QStringLiteral("--gait"), gaitPath}};
        if (p.isSet(QStringLiteral("robot")))
            inputs.push_back({QStringLiteral("--robot"), p.value(QStringLiteral("robot"))});
        if (const QString e = checkOutputs(inputs, {{QStringLiteral("--out"), out}}); !e.isEmpty())
            throw BadInput{e};
    }
    GaitLoad load = loadGaitJson(gaitPath);
    if (!load.gait)
        throw BadInput{load.error};
    Gait gait = std::move(*load.gait);
    if (p.isSet(QStringLiteral("robot")))
        gait.robot = robotFrom(p);
    if (const QString e = SimRobot::check(gait.robot, settings); !e.isEmpty()) {
        // A robot file's fields have no "robot." prefix; the gait file holds its robot under "robot".
        const bool own = p.isSet(QStringLiteral("robot")) && e.startsWith(QLatin1String("robot."));
        throw BadInput{
            QStringLiteral("%1: %2").arg(own ? p.value(QStringLiteral("robot")) : gaitPath, own ? e.mid(6) : e)};
    }
    SimOutcome o = simulateGait(gait, settings);
    if (!o.result)
        throw BadInput{QStringLiteral("%1: %2").arg(gaitPath, o.error)};
    const SimResult& res = *o.result;
    if (p.isSet(QStringLiteral("out")))
        if (const QString e = saveSim(res, out); !e.isEmpty())
            throw BadInput{e};
    printSimResult(p, res, gaitPath, out);
    return res.report.ok() ? ExitConverged : ExitNotConverged;
}

}  // namespace gs::cli
