#include "sim/simreporttext.h"

#include "base/units.h"

#include <QTextStream>

namespace gs {

namespace {
constexpr double kDeg = kRadPerDeg;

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

/// The run, the walk, the feet, the distance and the torso.
void writeRun(QTextStream& t, const SimResult& res, int frames)
{
    const SimReport& r = res.report;
    const SimSettings& s = res.settings;
    // Box2D's line as it always was; MuJoCo's names its world and has no iterations or scale to show.
    const QString engine =
        s.engine == SimEngine::MuJoCo
            ? (s.world == SimWorldKind::Free ? QStringLiteral("MuJoCo free world, hips %1 m apart").arg(s.hipWidth)
                                             : QStringLiteral("MuJoCo sagittal world"))
            : QStringLiteral("%1 velocity / %2 position iterations, scale %3")
                  .arg(s.velocityIterations)
                  .arg(s.positionIterations)
                  .arg(s.lengthScale);
    t << QStringLiteral("simulate    %1: %2 frames over %3 s; step %4 ms, %5, friction %6, settled %7 s\n")
             .arg(res.robot.name)
             .arg(frames)
             .arg(r.duration, 0, 'f', 2)
             .arg(s.timeStep * 1000.0)
             .arg(engine)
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
}

void writeSlip(QTextStream& t, const SimReport& r)
{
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
}

/// The servos' table, the COM and ZMP against the plan, the engine's pace.
void writeServosAndErrors(QTextStream& t, const SimReport& r, const SimSettings& s)
{
    t << "servos      joint        max torque / stall      at stall    tracking error RMS / max    work\n";
    for (const SimJointReport& j : r.joints)
        t << QStringLiteral("            %1 %2 / %3 N m (%4%)  %5 s    %6 / %7 deg           %8 J\n")
                 .arg(j.servo.joint, -12)
                 .arg(j.maxTorque, 5, 'f', 3)
                 .arg(j.servo.stallTorque, 0, 'f', 2)
                 .arg(100.0 * j.maxTorque / j.servo.stallTorque, 3, 'f', 0)
                 .arg(j.saturatedTime, 5, 'f', 3)
                 .arg(j.rmsError / kDeg, 5, 'f', 2)
                 .arg(j.maxError / kDeg, 5, 'f', 2)
                 .arg(j.work, 6, 'f', 3);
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
}

/// A line per check, then the result.
void writeVerdict(QTextStream& t, const SimReport& r)
{
    QStringList failed;
    for (const SimCheck& c : r.checks) {
        const bool atLeast = c.name == QLatin1String("distance");
        const bool below = c.name == QLatin1String("stall_torque"), of = c.name == QLatin1String("no_fall");
        t << QStringLiteral("check       %1 %2 %3 %4 %5 %6: %7\n")
                 .arg(c.name, -13)
                 .arg(c.met ? QStringLiteral("met    ") : QStringLiteral("FAILED "))
                 .arg(c.value, 0, 'f', 3)
                 .arg(atLeast ? QStringLiteral(">=")
                      : below ? QStringLiteral("<")
                      : of    ? QStringLiteral("of")
                              : QStringLiteral("<="))
                 .arg(c.limit, 0, 'f', 3)
                 .arg(c.unit, c.detail);
        if (!c.met)
            failed << c.name;
    }
    const QString went =
        QStringLiteral("%1 m of the planned %2 m").arg(r.distance, 0, 'f', 3).arg(r.plannedWalkDistance, 0, 'f', 3);
    if (r.ok())
        t << "result      ok: every check met; went " << went << '\n';
    else if (r.checks.empty())
        t << "result      no verdict (the run was cancelled)\n";
    else
        t << "result      NOT OK: " << failed.join(QStringLiteral(", ")) << " failed; went " << went
          << (r.fell ? QStringLiteral("; ") + fallText(r) : QString()) << '\n';
}

}  // namespace

QString simReportText(const SimResult& res, int frames)
{
    QString out;
    QTextStream t(&out);
    writeRun(t, res, frames);
    writeSlip(t, res.report);
    writeServosAndErrors(t, res.report, res.settings);
    writeVerdict(t, res.report);
    t.flush();
    return out;
}

}  // namespace gs
