#include "cli/tunecommand.h"

#include "cli/clioptions.h"
#include "cli/interrupt.h"
#include "cli/projectoptions.h"
#include "io/fileio.h"
#include "io/gaitfile.h"
#include "pso/psopresets.h"
#include "terminal/terminal.h"
#include "tune/tunereport.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QTextStream>

#include <unistd.h>

namespace gs::cli {

namespace {

void addTuneOptions(QCommandLineParser& p)
{
    const TuneSettings d;
    QStringList presets;
    for (const PsoPresetInfo& i : psoPresets())
        presets << i.name;
    p.addOptions({
        {QStringLiteral("objective"),
         QStringLiteral("speed (m/s walked, maximised; default), cost_of_transport (servo work / (m g distance), "
                        "minimised, at the project's step length) or margin (the worst of the ZMP margin and the "
                        "torque headroom, maximised)."),
         QStringLiteral("NAME")},
        {QStringLiteral("vary"),
         QStringLiteral("Gait fields to vary, comma-separated or repeated, each NAME or NAME=LO:HI in file units "
                        "(gait.step_length=0.02:0.08). Default: step_length, period, double_support_ratio, "
                        "lift_height, com_height, apex_phase, torso_pitch (docs/tuning.md gives their ranges)."),
         QStringLiteral("NAME[=LO:HI],...")},
        {QStringLiteral("steps"), QStringLiteral("Steps every candidate walks (default %1).").arg(d.steps),
         QStringLiteral("N")},
        {QStringLiteral("robust"),
         QStringLiteral("Worlds each candidate must walk in, its score its worst world's (default %1; 1: the "
                        "plain world).")
             .arg(d.robustness.worlds),
         QStringLiteral("K")},
        {QStringLiteral("friction-range"), QStringLiteral("The worlds' friction multipliers (default 0.6:1.4)."),
         QStringLiteral("LO:HI")},
        {QStringLiteral("mass-range"), QStringLiteral("The worlds' mass multipliers (default 0.9:1.1)."),
         QStringLiteral("LO:HI")},
        {QStringLiteral("weak-stall"), QStringLiteral("The stall torque multiplier of the worst world (default 0.8)."),
         QStringLiteral("F")},
        {QStringLiteral("friction"),
         QStringLiteral("The plain world's friction, as `simulate --friction` (default %1).").arg(d.friction),
         QStringLiteral("MU")},
        {QStringLiteral("max-stall-share"),
         QStringLiteral("Constraint: every servo's torque at most this share of its stall torque (default %1).")
             .arg(d.limits.stallShare),
         QStringLiteral("F")},
        {QStringLiteral("max-speed-share"),
         QStringLiteral("Constraint: every planned joint speed at most this share of its servo's speed (default %1).")
             .arg(d.limits.speedShare),
         QStringLiteral("F")},
        {QStringLiteral("min-zmp-margin"),
         QStringLiteral("Constraint: the plan's ZMP margin at least this (m, default %1).").arg(d.limits.zmpMargin),
         QStringLiteral("M")},
        {QStringLiteral("max-slip"),
         QStringLiteral("Constraint: the stance foot slips at most this per step (m, default %1).").arg(d.limits.slip),
         QStringLiteral("M")},
        {QStringLiteral("evaluations"), QStringLiteral("Candidate walks to try (default %1).").arg(d.evaluations),
         QStringLiteral("N")},
        {QStringLiteral("time-budget"), QStringLiteral("Stop after this many seconds (default: none)."),
         QStringLiteral("S")},
        {QStringLiteral("threads"), QStringLiteral("Threads (default: one per core)."), QStringLiteral("N")},
        {QStringLiteral("seed"), QStringLiteral("The swarm's seed (default %1).").arg(d.seed), QStringLiteral("N")},
        {QStringLiteral("preset"),
         QStringLiteral("The swarm's algorithm: %1 (default %2).").arg(presets.join(QStringLiteral(", ")), d.preset),
         QStringLiteral("NAME")},
        {QStringLiteral("particles"), QStringLiteral("Swarm size (default %1).").arg(d.particles), QStringLiteral("N")},
        {QStringLiteral("out"), QStringLiteral("The tuned project (JSON; required)."),
         QStringLiteral("TUNED.project.json")},
        {QStringLiteral("gait-out"), QStringLiteral("Also write the tuned walk as a gait file."),
         QStringLiteral("WALK.json")},
        {QStringLiteral("json"), QStringLiteral("Print the report as one JSON object.")},
    });
}

std::pair<double, double> parseRange(const QString& option, const QString& text)
{
    const QStringList parts = text.split(u':');
    if (parts.size() != 2)
        throw BadInput{QStringLiteral("--%1 %2: expected LO:HI").arg(option, text)};
    return {parseNumber(option, parts[0]), parseNumber(option, parts[1])};
}

std::vector<TuneParameter> varyFrom(const QCommandLineParser& p, const Project& pr, TuneObjective objective)
{
    if (!p.isSet(QStringLiteral("vary")))
        return defaultTuneParameters(objective, pr.robot, tuneBaseGait(pr.gait, TuneSettings{}));
    std::vector<TuneParameter> out;
    for (const QString& option : p.values(QStringLiteral("vary"))) {
        for (const QString& item : option.split(u',', Qt::SkipEmptyParts)) {
            const QString name = item.section(u'=', 0, 0).trimmed();
            const auto path = canonicalTunePath(name);
            if (!path) {
                QStringList names;
                for (const QString& f : tunableGaitFields())
                    names << f;
                throw BadInput{QStringLiteral("--vary %1: not a gait field that can be varied (%2)")
                                   .arg(formatText(name), names.join(QStringLiteral(", ")))};
            }
            TuneParameter tp = defaultTuneRange(*path, pr.robot, pr.gait);
            if (item.contains(u'=')) {
                const auto [lo, hi] = parseRange(QStringLiteral("vary"), item.section(u'=', 1));
                tp.lo = lo;
                tp.hi = hi;
            }
            out.push_back(tp);
        }
    }
    return out;
}

TuneSettings settingsFrom(const QCommandLineParser& p, const Project& pr)
{
    TuneSettings s;
    auto set = [&](const char* name) { return p.isSet(QLatin1String(name)); };
    auto value = [&](const char* name) { return p.value(QLatin1String(name)); };
    if (set("objective")) {
        const auto o = tuneObjectiveFromString(value("objective"));
        if (!o)
            throw BadInput{QStringLiteral("--objective %1: expected speed, cost_of_transport or margin")
                               .arg(formatText(value("objective")))};
        s.objective = *o;
    }
    if (set("steps"))
        s.steps = int(parseInteger(QStringLiteral("steps"), value("steps"), 1, 1000));
    if (set("robust"))
        s.robustness.worlds = int(parseInteger(QStringLiteral("robust"), value("robust"), 1, 32));
    if (set("friction-range"))
        std::tie(s.robustness.frictionLo, s.robustness.frictionHi) =
            parseRange(QStringLiteral("friction-range"), value("friction-range"));
    if (set("mass-range"))
        std::tie(s.robustness.massLo, s.robustness.massHi) =
            parseRange(QStringLiteral("mass-range"), value("mass-range"));
    const std::pair<const char*, double*> reals[] = {
        {"weak-stall", &s.robustness.weakStall},
        {"friction", &s.friction},
        {"max-stall-share", &s.limits.stallShare},
        {"max-speed-share", &s.limits.speedShare},
        {"min-zmp-margin", &s.limits.zmpMargin},
        {"max-slip", &s.limits.slip},
        {"time-budget", &s.timeBudget},
    };
    for (const auto& [name, target] : reals)
        if (set(name))
            *target = parseNumber(QLatin1String(name), value(name));
    if (set("evaluations"))
        s.evaluations = parseInteger(QStringLiteral("evaluations"), value("evaluations"), 1, 10000000);
    if (set("threads"))
        s.threads = int(parseInteger(QStringLiteral("threads"), value("threads"), 1, 1024));
    if (set("seed"))
        s.seed = std::uint64_t(parseInteger(QStringLiteral("seed"), value("seed"), 0, (1LL << 53)));
    if (set("particles"))
        s.particles = int(parseInteger(QStringLiteral("particles"), value("particles"), 2, 10000));
    if (set("preset"))
        s.preset = value("preset");
    s.parameters = varyFrom(p, pr, s.objective);
    if (const FieldErrors e = validate(s); !e.empty())
        throw BadInput{formatErrors(e)};
    return s;
}

/// The progress line: in place on a terminal (carriage return), a line a second otherwise.
class ProgressLine {
public:
    explicit ProgressLine(Interrupt& interrupt)
        : m_interrupt(interrupt)
        , m_tty(isatty(STDERR_FILENO) == 1)
    {
    }
    ~ProgressLine() { finish(); }
    /// Ends the line in place, so what follows starts on a line of its own.
    void finish()
    {
        if (m_shown)
            QTextStream(terminal(stderr)) << '\n';
        m_shown = false;
    }
    void show(const TuneProgress& p, const QString& unit)
    {
        const QString line = QStringLiteral("tune: %1/%2 walks, best %3 %4%5, %6 walks/s, %7 s left")
                                 .arg(p.evaluations)
                                 .arg(p.budget)
                                 .arg(p.bestScore, 0, 'g', 4)
                                 .arg(unit, p.bestFeasible ? QString() : QStringLiteral(" (infeasible)"))
                                 .arg(p.rate, 0, 'f', 1)
                                 .arg(p.timeLeft, 0, 'f', 0);
        if (!m_tty) {
            m_interrupt.progress(line);
            return;
        }
        terminal(stderr)->writeControl("\r");
        QTextStream(terminal(stderr)) << line << " (Ctrl-C stops, writing the best so far)";
        terminal(stderr)->writeControl("\x1b[K");  // erase the rest of the last line
        m_shown = true;
    }

private:
    Interrupt& m_interrupt;
    bool m_tty = false;
    bool m_shown = false;
};

}  // namespace

int runTune(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Tune the walk: a particle swarm searches the gait's fields, each candidate walk generated by IK-PSO and "
        "simulated in physics in K worlds, for the fastest (most efficient, safest) walk that meets every "
        "constraint in its worst world (docs/tuning.md). Writes the tuned project.\n"
        "Exit codes: 0 a walk meeting every constraint was found, 1 none was (or Ctrl-C): the best effort is still "
        "written and the report names each constraint it fails, 2 bad input (nothing written)."));
    p.addPositionalArgument(QStringLiteral("tune"), QStringLiteral("The command."));
    addProjectOption(p);
    addRobotOptions(p);
    addTuneOptions(p);
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    if (!p.isSet(QStringLiteral("out")))
        throw BadInput{QStringLiteral("--out TUNED.project.json is required")};
    const QString out = p.value(QStringLiteral("out"));
    const QString gaitOut = p.value(QStringLiteral("gait-out"));
    if (QFileInfo(out).suffix().toLower() != QLatin1String("json"))
        throw BadInput{QStringLiteral("--out %1: the project file must end in .json").arg(out)};
    if (p.isSet(QStringLiteral("gait-out")) && QFileInfo(gaitOut).suffix().toLower() != QLatin1String("json"))
        throw BadInput{QStringLiteral("--gait-out %1: the gait file must end in .json").arg(gaitOut)};
    std::vector<LabelledPath> inputs, outputs{{QStringLiteral("--out"), out}};
    for (const char* name : {"project", "robot"})
        if (p.isSet(QLatin1String(name)))
            inputs.push_back({QStringLiteral("--") + QLatin1String(name), p.value(QLatin1String(name))});
    if (p.isSet(QStringLiteral("gait-out")))
        outputs.push_back({QStringLiteral("--gait-out"), gaitOut});
    if (const QString e = checkOutputs(inputs, outputs); !e.isEmpty())
        throw BadInput{e};
    Project pr = projectOptionFrom(p);
    const TuneSettings settings = settingsFrom(p, pr);
    checkGaitFor(p, tuneBaseGait(pr.gait, settings), pr.robot);

    Interrupt interrupt(QStringLiteral("Ctrl-C stops, writing the best so far"));
    ProgressLine line(interrupt);
    TuneControl control;
    control.stop = interrupt.token();
    const QString unit = scoreUnit(settings.objective);
    control.progress = [&](const TuneProgress& pg) { line.show(pg, unit); };
    TuneOutcome o = tuneWalk(pr.robot, pr.gait, settings, control);
    line.finish();
    if (interrupt.interrupted())
        QTextStream(terminal(stderr)) << "gaitswarm-cli: interrupted (Ctrl-C): writing the best walk so far\n";
    if (!o.result)
        throw BadInput{o.error};
    const TuneResult& r = *o.result;

    Project tuned = pr;
    tuned.gait = r.tunedGait;
    std::vector<OutputFile> files{{out, QJsonDocument(projectToJson(tuned)).toJson(QJsonDocument::Indented)}};
    if (p.isSet(QStringLiteral("gait-out"))) {
        GaitOutcome g = generateGait(tuned.robot, tuned.gait);  // deterministic: the walk the tuner judged
        if (!g.gait)
            throw BadInput{g.error};
        QString error;
        std::vector<OutputFile> gf = gaitOutputFiles(*g.gait, gaitOut, &error);
        if (!error.isEmpty())
            throw BadInput{error};
        files.insert(files.end(), gf.begin(), gf.end());
    }
    if (const QString e = writeFilesAtomically(files); !e.isEmpty())
        throw BadInput{e};
    QTextStream o2(terminal(stdout));
    if (p.isSet(QStringLiteral("json"))) {
        QJsonObject j = tuneReportToJson(r);
        j.insert(QStringLiteral("file"), out);
        if (p.isSet(QStringLiteral("gait-out")))
            j.insert(QStringLiteral("gait_file"), gaitOut);
        o2 << QJsonDocument(j).toJson(QJsonDocument::Compact) << '\n';
    } else {
        o2 << tuneReportText(r) << "written     " << out
           << (p.isSet(QStringLiteral("gait-out")) ? QStringLiteral(" and ") + gaitOut : QString()) << '\n';
    }
    return r.ok() && !r.cancelled ? ExitConverged : ExitNotConverged;
}

}  // namespace gs::cli
