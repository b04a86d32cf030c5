#include "cli/simulatecommand.h"

#include "cli/clioptions.h"
#include "io/fileio.h"
#include "io/gaitfile.h"
#include "sim/simfile.h"
#include "sim/simrobot.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>
#include <numbers>

namespace gs::cli {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

QString mm(double m, int decimals = 1) { return QStringLiteral("%1 mm").arg(m * 1000.0, 0, 'f', decimals); }

QString fallText(const SimReport& r)
{
    const QString where =
        r.fallReason == FallReason::TorsoLow
            ? QStringLiteral("the hip dropped below %1 m").arg(r.fallHipHeight, 0, 'f', 4)
        : r.fallPart.endsWith(QLatin1String("_foot"))
            ? QStringLiteral("the %1 touched the ground with its side, not its sole")
                  .arg(QString(r.fallPart).replace(u'_', u' '))
            : QStringLiteral("the %1 touched the ground").arg(QString(r.fallPart).replace(u'_', u' '));
    return QStringLiteral("FELL %1 at %2 s: %3")
        .arg(fallDirectionName(r.fallDirection))
        .arg(r.fallTime, 0, 'f', 3)
        .arg(where);
}

QString report(const SimResult& res, int frames)
{
    const SimReport& r = res.report;
    const SimSettings& s = res.settings;
    QString out;
    QTextStream t(&out);
    t << QStringLiteral("simulate    %1: %2 frames over %3 s; step %4 ms, %5 velocity / %6 position iterations, "
                        "scale %7, friction %8, settled %9 s\n")
             .arg(res.robot.name)
             .arg(frames)
             .arg(r.duration, 0, 'f', 2)
             .arg(s.timeStep * 1000.0)
             .arg(s.velocityIterations)
             .arg(s.positionIterations)
             .arg(s.lengthScale)
             .arg(s.friction)
             .arg(s.settleTime);
    t << "walk        " << (r.fell ? fallText(r) : QStringLiteral("walked: stayed up to the end")) << '\n';
    const auto foot = [](const SimFootReport& f) {
        return QStringLiteral("off %1 s while planned down, on %2 s while planned up")
            .arg(f.offWhilePlannedDown, 0, 'f', 3)
            .arg(f.onWhilePlannedUp, 0, 'f', 3);
    };
    t << "feet        left " << foot(r.feet[0]) << "; right " << foot(r.feet[1]) << '\n';
    t << QStringLiteral("distance    %1 m walked (COM), planned %2 m%3\n")
             .arg(r.distance, 0, 'f', 4)
             .arg(r.plannedDistance, 0, 'f', 4)
             .arg(r.fell ? QStringLiteral(" (both to the fall)") : QString());
    t << QStringLiteral("torso       max pitch %1 deg at %2 s (planned max %3 deg; positive leaning back)\n")
             .arg(r.maxTorsoPitch / kDeg, 0, 'f', 2)
             .arg(r.maxTorsoPitchTime, 0, 'f', 2)
             .arg(r.planMaxTorsoPitch / kDeg, 0, 'f', 2);
    // The stance foot's slip per step: every step for a short walk, the worst and the mean for a long one.
    QStringList slips;
    const SimStepReport* worst = nullptr;
    double sum = 0.0;
    for (const SimStepReport& st : r.steps) {
        slips << QStringLiteral("%1 %2 %3").arg(st.step).arg(sideName(st.stance)).arg(st.slip * 1000.0, 0, 'f', 2);
        if (!worst || st.slip > worst->slip)
            worst = &st;
        sum += st.slip;
    }
    t << "slip        stance foot per step: ";
    if (!worst)
        t << "no single support\n";
    else if (r.steps.size() <= 8)
        t << "max " << mm(r.maxSlip, 2) << " (step side mm: " << slips.join(QStringLiteral(", ")) << ")\n";
    else
        t << QStringLiteral("max %1 at step %2 (%3 stance), mean %4 over %5 steps\n")
                 .arg(mm(worst->slip, 2))
                 .arg(worst->step)
                 .arg(sideName(worst->stance), mm(sum / double(r.steps.size()), 2))
                 .arg(r.steps.size());
    t << "servos      joint        max torque / stall      at stall    tracking error RMS / max\n";
    for (const SimJointReport& j : r.joints)
        t << QStringLiteral("            %1 %2 / %3 N m (%4%)  %5 s    %6 / %7 deg\n")
                 .arg(j.servo.joint, -12)
                 .arg(j.maxTorque, 5, 'f', 3)
                 .arg(j.servo.stallTorque, 0, 'f', 2)
                 .arg(100.0 * j.maxTorque / j.servo.stallTorque, 3, 'f', 0)
                 .arg(j.saturatedTime, 5, 'f', 3)
                 .arg(j.rmsError / kDeg, 5, 'f', 2)
                 .arg(j.maxError / kDeg, 5, 'f', 2);
    t << QStringLiteral(
             "com         simulated against planned, from the stance foot: max %1, RMS %2; in the world: max "
             "%3, RMS %4\n")
             .arg(mm(r.maxComError), mm(r.rmsComError), mm(r.maxComErrorWorld), mm(r.rmsComErrorWorld));
    t << QStringLiteral("zmp         sole pressure centre against the plan's cart-table ZMP, from the stance foot: max "
                        "%1, RMS %2; in the world: max %3, RMS %4 (%5 frames with load)\n")
             .arg(mm(r.maxZmpError), mm(r.rmsZmpError), mm(r.maxZmpErrorWorld), mm(r.rmsZmpErrorWorld))
             .arg(r.zmpFrames);
    const double simulated = double(r.engineSteps) * s.timeStep;
    t << QStringLiteral("engine      %1 steps (%2 s simulated) in %3 ms: %4x real time\n")
             .arg(r.engineSteps)
             .arg(simulated, 0, 'f', 2)
             .arg(r.wallMs, 0, 'f', 1)
             .arg(r.wallMs > 0.0 ? simulated * 1000.0 / r.wallMs : 0.0, 0, 'f', 0);
    QStringList over;
    for (const SimJointReport& j : r.joints)
        if (j.overStall())
            over << QStringLiteral("%1 (%2 s at its %3 N m stall torque, first at %4 s)")
                        .arg(j.servo.joint)
                        .arg(j.saturatedTime, 0, 'f', 3)
                        .arg(j.servo.stallTorque)
                        .arg(j.firstSaturation, 0, 'f', 3);
    const QString went =
        QStringLiteral("%1 m of the planned %2 m").arg(r.distance, 0, 'f', 3).arg(r.plannedDistance, 0, 'f', 3);
    if (r.ok())
        t << "result      ok: stayed up to the end with every servo within its stall torque; went " << went << '\n';
    else if (r.fell)
        t << "result      " << fallText(r)
          << (over.isEmpty() ? QString() : QStringLiteral("; over stall torque: ") + over.join(QStringLiteral(", ")))
          << '\n';
    else
        t << "result      OVER STALL TORQUE: " << over.join(QStringLiteral(", ")) << '\n';
    t.flush();
    return out;
}
}  // namespace

int runSimulate(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Play a gait on a simulated robot (planar rigid bodies in Box2D, servos with speed and stall-torque limits) "
        "and report whether it walked or fell, how its feet, torso and servos fared, and its COM and ZMP against "
        "the plan (docs/simulation.md). Lateral balance is out of scope: the model is planar.\n"
        "Exit codes: 0 walked with every servo within its stall torque, 1 fell or a servo was asked for more than "
        "its stall torque (the file is still written), 2 bad input."));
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
    SimSettings settings;
    if (p.isSet(QStringLiteral("friction")))
        settings.friction = parseNumber(QStringLiteral("friction"), p.value(QStringLiteral("friction")));
    if (const QString e = settings.validate(); !e.isEmpty())
        throw BadInput{e.startsWith(QLatin1String("sim.friction")) ? QStringLiteral("--friction: ") + e : e};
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
    QTextStream o2(stdout);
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
        o2 << report(res, int(res.frames.size()));
        if (p.isSet(QStringLiteral("out")))
            o2 << "written     " << out << '\n';
    }
    return res.report.ok() ? ExitConverged : ExitNotConverged;
}

}  // namespace gs::cli
