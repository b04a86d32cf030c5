#include "gait/gaitreport.h"

#include "base/units.h"
#include "kinematics/modelfactory.h"

#include <QStringList>
#include <QTextStream>

#include <algorithm>

namespace gs {

QString gaitReportText(const Gait& g)
{
    const QualityReport& q = g.quality;
    const GaitParameters& p = g.parameters;
    QString s;
    QTextStream t(&s);
    const double duration = g.frames.empty() ? 0.0 : g.frames.back().time;
    t << QStringLiteral("gait        %1 steps of %2 m, period %3 s, %4 Hz: %5 frames over %6 s (%7)\n")
             .arg(p.steps)
             .arg(p.stepLength)
             .arg(p.period)
             .arg(p.rate)
             .arg(q.frames)
             .arg(duration, 0, 'f', 2)
             .arg(g.robot.name);
    t << QStringLiteral("converged   %1 of %2 frames").arg(q.frames - q.framesNotConverged).arg(q.frames);
    // Why the others did not, by status: `unreachable` is proven by the geometry, the rest merely not found.
    QStringList why;
    for (StopReason r : {StopReason::Unreachable, StopReason::Stalled, StopReason::MaxIterations,
                         StopReason::TimeBudget, StopReason::Cancelled, StopReason::InvalidInput}) {
        const auto n =
            std::count_if(g.frames.begin(), g.frames.end(), [&](const GaitFrame& f) { return f.status == r; });
        if (n > 0)
            why << QStringLiteral("%1 %2").arg(n).arg(nameOf(r));
    }
    if (!why.isEmpty())
        t << " (the others: " << why.join(QStringLiteral(", ")) << ')';
    t << '\n';
    t << QStringLiteral("stable      %1 of %2 frames (COM projection inside the support polygon), min margin %3 m\n")
             .arg(q.frames - q.framesUnstable)
             .arg(q.frames)
             .arg(q.minComMargin, 0, 'f', 4);
    t << QStringLiteral("zmp         min margin %1 m, %2 frames outside the support polygon\n")
             .arg(q.minZmpMargin, 0, 'f', 4)
             .arg(q.framesZmpOutside);
    t << QStringLiteral("errors      max COM %1 m, max swing foot %2 m\n")
             .arg(q.maxComError, 0, 'g', 3)
             .arg(q.maxSwingError, 0, 'g', 3);
    t << QStringLiteral("continuity  max joint step %1 deg, max joint speed %2 deg/s, %3 frames over %4 deg/s\n")
             .arg(q.maxJointStep / kRadPerDeg, 0, 'f', 2)
             .arg(q.maxJointSpeed / kRadPerDeg, 0, 'f', 1)
             .arg(q.framesOverSpeed)
             .arg(p.maxJointSpeed / kRadPerDeg, 0, 'f', 0);
    t << QStringLiteral("re-rooting  max point jump %1 m\n").arg(q.maxRerootJump, 0, 'g', 3);
    QStringList limited;
    const auto model = makeModel(g.robot);
    for (size_t j = 0; j < q.limitHits.size(); ++j)
        if (q.limitHits[j] > 0)
            limited << QStringLiteral("%1 in %2").arg(model->joints()[j].name).arg(q.limitHits[j]);
    if (!limited.isEmpty())
        t << "limits      joints on a limit (within 0.5 deg) in non-converged frames: "
          << limited.join(QStringLiteral(", ")) << '\n';
    t << QStringLiteral("solver      %1 FK evaluations, %2 ms\n").arg(q.evaluations).arg(q.timeMs, 0, 'f', 1);
    if (g.cancelled)
        t << "result      CANCELLED\n";
    else if (q.ok())
        t << "result      ok: every frame converged and stable\n";
    else
        t << QStringLiteral("result      FLAGGED: %1 frames not converged, %2 unstable\n")
                 .arg(q.framesNotConverged)
                 .arg(q.framesUnstable);
    t.flush();
    return s;
}

}  // namespace gs
