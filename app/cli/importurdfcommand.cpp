#include "cli/importurdfcommand.h"

#include "cli/clioptions.h"
#include "io/fileio.h"
#include "io/robotfile.h"
#include "terminal/terminal.h"
#include "urdf/urdfimportreport.h"

#include <QJsonDocument>
#include <QTextStream>

namespace gs::cli {

namespace {

/// --map left_hip=JOINT,left_knee=JOINT,... (the option may also be given several times).
JointMap parseMap(const QStringList& values)
{
    JointMap map;
    for (const QString& value : values)
        for (const QString& item : value.split(u',', Qt::SkipEmptyParts)) {
            const qsizetype eq = item.indexOf(u'=');
            if (eq <= 0 || eq == item.size() - 1)
                throw BadInput{QStringLiteral("--map %1: \"%2\" is not GAITSWARM_JOINT=URDF_JOINT").arg(value, item)};
            const QString role = item.left(eq).trimmed();
            if (map.contains(role))
                throw BadInput{QStringLiteral("--map %1: %2 is given twice").arg(value, role)};
            map.insert(role, item.mid(eq + 1).trimmed());
        }
    return map;
}

LegChoice parseLeg(const QCommandLineParser& p)
{
    if (!p.isSet(QStringLiteral("leg")))
        return LegChoice::Mean;
    const QString v = p.value(QStringLiteral("leg"));
    if (v == QLatin1String("left"))
        return LegChoice::Left;
    if (v == QLatin1String("right"))
        return LegChoice::Right;
    throw BadInput{QStringLiteral("--leg %1: must be left or right").arg(v)};
}

}  // namespace

int runImportUrdf(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Import a biped from its URDF as a GaitSwarm robot file (docs/urdf-import.md): the legs found by structure, "
        "projected onto the sagittal plane at the zero pose, every link's mass on the segment it rides on, the pitch "
        "joints' limits, velocity and effort. Prints the mapping and why, the lengths and masses, everything frozen, "
        "lumped or dropped.\nExit codes: 0 written, 2 refused or bad input (nothing written)."));
    p.addPositionalArgument(QStringLiteral("import-urdf"), QStringLiteral("The command."));
    p.addPositionalArgument(QStringLiteral("ROBOT.urdf"), QStringLiteral("The URDF file (expand a xacro file first)."));
    p.addOptions({
        {QStringLiteral("map"),
         QStringLiteral("Override the detection joint by joint: left_hip=JOINT,left_knee=JOINT,...,right_ankle=JOINT."),
         QStringLiteral("MAP")},
        {QStringLiteral("package-path"),
         QStringLiteral("Where package:// meshes are looked for, before the URDF's folder (may be repeated)."),
         QStringLiteral("DIR")},
        {QStringLiteral("leg"),
         QStringLiteral("Take both legs' lengths and foot from this leg instead of their mean: left or right."),
         QStringLiteral("left|right")},
        {QStringLiteral("out"), QStringLiteral("The robot file to write (required)."), QStringLiteral("ROBOT.json")},
        {QStringLiteral("json"), QStringLiteral("Print what was found as one JSON object.")},
    });
    if (!parseArguments(p, arguments))
        return ExitConverged;
    const QStringList positional = p.positionalArguments();
    if (positional.size() < 2)
        throw BadInput{QStringLiteral("give the URDF file: gaitswarm-cli import-urdf ROBOT.urdf --out ROBOT.json")};
    if (positional.size() > 2)
        throw BadInput{QStringLiteral("unexpected argument \"%1\" (options start with --)").arg(positional.at(2))};
    if (!p.isSet(QStringLiteral("out")))
        throw BadInput{QStringLiteral("--out ROBOT.json is required")};
    const QString urdf = positional.at(1), out = p.value(QStringLiteral("out"));
    if (const QString e = checkOutputs({{QStringLiteral("ROBOT.urdf"), urdf}}, {{QStringLiteral("--out"), out}});
        !e.isEmpty())
        throw BadInput{e};
    UrdfImportOptions options;
    options.map = parseMap(p.values(QStringLiteral("map")));
    options.packagePaths = p.values(QStringLiteral("package-path"));
    options.leg = parseLeg(p);
    const UrdfImport r = importUrdf(urdf, options);
    QTextStream stdOut(terminal(stdout));
    const bool json = p.isSet(QStringLiteral("json"));
    const auto printJson = [&] { stdOut << QJsonDocument(importReportJson(r)).toJson(QJsonDocument::Compact) << '\n'; };
    if (!r.robot) {
        if (json)
            printJson();  // "status": "refused", with the refusal
        throw BadInput{QStringLiteral("refused: ") + r.refusal};
    }
    // Written first: a report saying "imported" must mean the file is there.
    if (const QString e = saveRobotFile(*r.robot, out); !e.isEmpty())
        throw BadInput{e};
    if (json)
        printJson();
    else
        stdOut << importReportText(r) << "Written: " << out << '\n';
    return ExitConverged;
}

}  // namespace gs::cli
