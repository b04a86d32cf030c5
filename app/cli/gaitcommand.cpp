#include "cli/gaitcommand.h"

#include "base/units.h"
#include "cli/clioptions.h"
#include "cli/fieldoptions.h"
#include "cli/interrupt.h"
#include "cli/projectoptions.h"
#include "gait/gaitfields.h"
#include "gait/gaitreport.h"
#include "io/fileio.h"
#include "io/gaitcheck.h"
#include "io/gaitfile.h"
#include "io/projectfile.h"
#include "io/projectsizing.h"
#include "io/robotfile.h"
#include "kinematics/modelfactory.h"
#include "terminal/terminal.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QTextStream>

namespace gs::cli {

namespace {

void addGaitOptions(QCommandLineParser& p)
{
    addProjectOption(p);
    addFieldOptions(p, gaitFields(), defaultProject().gait, QStringLiteral("gait"));
}

Project projectFrom(const QCommandLineParser& p, QString* sizedNote = nullptr)
{
    Project pr = projectOptionFrom(p, sizedNote);
    applyFieldOptions(p, gaitFields(), pr.gait);
    pr.gait.ik = ikSettingsFrom(p, pr.gait.ik);
    checkGaitFor(p, pr.gait, pr.robot);
    return pr;
}

/// Refuses, before any work, a walk of more frames than a gait file may hold (kMaxGaitFrames, docs/limits.md).
void checkWorkBound(const Project& pr)
{
    const long long frames = gaitFrameCount(pr.robot, pr.gait);
    if (frames > kMaxGaitFrames)
        throw BadInput{QStringLiteral("the walk would have %1 frames, more than the %2 a gait may have: fewer --steps, "
                                      "a lower --rate or a shorter --period")
                           .arg(frames)
                           .arg(kMaxGaitFrames)};
}

/// The most forward-kinematics evaluations a walk may spend, all frames together (RELIABILITY.md: the measured
/// worst case). A walk that needs more stops there and writes nothing.
constexpr long long kMaxGaitEvaluations = 2000000000LL;

struct Generated {
    std::optional<Gait> gait;
    int framesDone = 0, framesTotal = 0;
};

/// The walk, with progress on stderr and Ctrl-C cancelling it (cli/interrupt.h); nothing when interrupted.
Generated generateInterruptible(const Project& pr)
{
    Interrupt interrupt(QStringLiteral("Ctrl-C cancels, writing nothing"));
    Generated out;
    GaitControl c;
    c.stop = interrupt.token();
    c.progress = [&](int done, int total) {
        out.framesDone = done;
        out.framesTotal = total;
        if (done < total)
            interrupt.progress(QStringLiteral("gait: frame %1 of %2 (%3%), %4 s")
                                   .arg(done)
                                   .arg(total)
                                   .arg(100.0 * done / total, 0, 'f', 0)
                                   .arg(interrupt.elapsedSeconds(), 0, 'f', 0));
    };
    // GAITSWARM_WALK_EVALUATIONS may lower the bound (never raise it): the tests reach it in a second.
    bool okBudget = false;
    long long budget = qEnvironmentVariable("GAITSWARM_WALK_EVALUATIONS").toLongLong(&okBudget);
    if (!okBudget || budget < 1 || budget > kMaxGaitEvaluations)
        budget = kMaxGaitEvaluations;
    long long evaluations = 0;
    bool overBudget = false;
    c.onFrame = [&](const GaitFrame& f, int, int) {
        evaluations += f.evaluations;
        if (evaluations > budget && !overBudget) {
            overBudget = true;
            interrupt.requestStop();
        }
    };
    GaitOutcome o = generateGait(pr.robot, pr.gait, c);
    if (!o.gait)
        throw BadInput{o.error};
    if (overBudget)
        throw BadInput{QStringLiteral("the walk needed more than %1 evaluations (the bound of a walk) after %2 of %3 "
                                      "frames: nothing written; fewer --particles or --iterations, a larger "
                                      "--tolerance, or fewer frames")
                           .arg(budget)
                           .arg(out.framesDone)
                           .arg(out.framesTotal)};
    if (!interrupt.interrupted())
        out.gait = std::move(*o.gait);
    return out;
}

Gait generate(const Project& pr)
{
    GaitOutcome o = generateGait(pr.robot, pr.gait);
    if (!o.gait)
        throw BadInput{o.error};
    return std::move(*o.gait);
}

/// What `gait` prints once the files are written: the sizing, the quality report (or its JSON), a hint when the walk
/// converges on few frames (which setting is likely wrong for this robot), the files.
void printGaitResult(const QCommandLineParser& p, const Project& pr, const Gait& g, const QString& sized)
{
    const QString out = p.value(QStringLiteral("out"));
    const QString suffix = QFileInfo(out).suffix().toLower();
    QTextStream o(terminal(stdout));
    // A walk that converges on few frames: which setting is likely wrong for this robot.
    const QString hint =
        2 * g.quality.framesNotConverged > g.quality.frames ? sizingHint(pr.robot, pr.gait) : QString();
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject j = qualityToJson(g.quality);
        if (!hint.isEmpty())
            j.insert(QStringLiteral("hint"), hint);
        j.insert(QStringLiteral("file"), out);
        if (!sized.isEmpty())
            j.insert(QStringLiteral("sized"), sized);
        o << QJsonDocument(j).toJson(QJsonDocument::Compact) << '\n';
    } else {
        if (!sized.isEmpty())
            o << "sized       " << sized << " (options given override them)\n";
        o << gaitReportText(g);
        if (!hint.isEmpty())
            o << "hint        " << hint << '\n';
        o << "written     " << out
          << (suffix == QLatin1String("csv") ? QStringLiteral(" and %1.quality.json").arg(out) : QString()) << '\n';
        if (p.isSet(QStringLiteral("save-project")))
            o << "project     " << p.value(QStringLiteral("save-project")) << '\n';
    }
}
}  // namespace

int runGait(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Generate a walk of N steps: the inverted pendulum gives the COM reference, IK-PSO solves every frame. "
        "Writes FILE.csv (plus FILE.csv.quality.json) or FILE.json and prints the quality report.\n"
        "Exit codes: 0 every frame converged and stable, 1 otherwise (the file is still written and flagged), "
        "2 bad input."));
    p.addPositionalArgument(QStringLiteral("gait"), QStringLiteral("The command."));
    addRobotOptions(p);
    addGaitOptions(p);
    addPsoOptions(p);
    p.addOptions({
        {QStringLiteral("out"), QStringLiteral("Output file: .csv or .json (required)."), QStringLiteral("FILE")},
        {QStringLiteral("json"), QStringLiteral("Print the quality report as one JSON object.")},
        {QStringLiteral("save-project"),
         QStringLiteral(
             "Also write the project as used (with the options above applied) to FILE: a starting point to edit."),
         QStringLiteral("FILE")},
    });
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    if (!p.isSet(QStringLiteral("out")))
        throw BadInput{QStringLiteral("--out FILE.csv|FILE.json is required")};
    const QString out = p.value(QStringLiteral("out"));
    const QString suffix = QFileInfo(out).suffix().toLower();
    if (suffix != QLatin1String("csv") && suffix != QLatin1String("json"))
        throw BadInput{QStringLiteral("--out %1: the file must end in .csv or .json").arg(out)};
    // Every output checked before any work and any write: none may be an input, another output (after symlinks)
    // or anything but a regular file, and each one's folder must exist.
    std::vector<LabelledPath> inputs, outputs{{QStringLiteral("--out"), out}};
    for (const char* name : {"project", "robot"})
        if (p.isSet(QLatin1String(name)))
            inputs.push_back({QStringLiteral("--") + QLatin1String(name), p.value(QLatin1String(name))});
    if (suffix == QLatin1String("csv"))
        outputs.push_back({QStringLiteral("--out's quality file"), gaitQualityPath(out)});
    if (p.isSet(QStringLiteral("save-project")))
        outputs.push_back({QStringLiteral("--save-project"), p.value(QStringLiteral("save-project"))});
    if (const QString e = checkOutputs(inputs, outputs); !e.isEmpty())
        throw BadInput{e};
    QString sized;
    const Project pr = projectFrom(p, &sized);
    checkWorkBound(pr);
    Generated generated = generateInterruptible(pr);
    if (!generated.gait) {
        QTextStream(terminal(stderr)) << QStringLiteral(
                                             "gaitswarm-cli: interrupted (Ctrl-C) after %1 of %2 frames: nothing "
                                             "written, every file as it was\n")
                                             .arg(generated.framesDone)
                                             .arg(generated.framesTotal);
        return ExitNotConverged;
    }
    const Gait& g = *generated.gait;
    // The gait and the project replace what was there together, or not at all.
    std::vector<OutputFile> files = gaitOutputFiles(g, out);
    if (p.isSet(QStringLiteral("save-project")))
        files.push_back({p.value(QStringLiteral("save-project")),
                         QJsonDocument(projectToJson(pr)).toJson(QJsonDocument::Indented)});
    if (const QString e = writeFilesAtomically(files); !e.isEmpty())
        throw BadInput{e};
    printGaitResult(p, pr, g, sized);
    return g.quality.ok() && !g.cancelled ? ExitConverged : ExitNotConverged;
}

int runDemo(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        QStringLiteral("The built-in project's walk on the default robot, printed every 0.1 s, then its quality report "
                       "(nothing is written; use `gait --out` for files)."));
    p.addPositionalArgument(QStringLiteral("demo"), QStringLiteral("The command."));
    addRobotOptions(p);
    addGaitOptions(p);
    addPsoOptions(p);
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    const Gait g = generate(projectFrom(p));
    QTextStream o(terminal(stdout));
    o << "GaitSwarm demo: IK-PSO walk of " << g.robot.name << "\n";
    o << QStringLiteral("%1 %2 %3 %4 %5 %6  %7\n")
             .arg("t (s)", 6)
             .arg("phase", 13)
             .arg("COM x (m)", 10)
             .arg("swing x,y (m)", 16)
             .arg("margin (m)", 10)
             .arg("status", 10)
             .arg("angles (deg): left hip knee ankle, right hip knee ankle");
    const int every = std::max(1, int(g.parameters.rate / 10));
    for (size_t i = 0; i < g.frames.size(); i += size_t(every)) {
        const GaitFrame& f = g.frames[i];
        QString angles;
        for (int j = 0; j < f.angles.size(); ++j)
            angles += QStringLiteral(" %1").arg(f.angles[j] / kRadPerDeg, 6, 'f', 1);
        o << QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                 .arg(f.time, 6, 'f', 2)
                 .arg(phaseName(f.phase), 13)
                 .arg(f.com.x(), 10, 'f', 4)
                 .arg(QStringLiteral("%1,%2").arg(f.swing.x(), 0, 'f', 4).arg(f.swing.y(), 0, 'f', 4), 16)
                 .arg(f.comMargin, 10, 'f', 4)
                 .arg(nameOf(f.status), 10)
                 .arg(angles);
    }
    o << '\n' << gaitReportText(g);
    return g.quality.ok() ? ExitConverged : ExitNotConverged;
}

}  // namespace gs::cli
