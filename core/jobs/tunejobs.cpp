#include "jobs/tunejobs.h"

namespace gs {

JobTicket TuneJobs::start(const Revision& from, RobotDescription robot, GaitParameters gait, TuneSettings settings)
{
    return launch(from, [this, robot = std::move(robot), gait = std::move(gait),
                         settings = std::move(settings)](const JobTicket& ticket, std::stop_token stop) {
        TuneControl control;
        control.stop = stop;
        control.threadPriority = QThread::IdlePriority;  // the window first: a drag stays smooth while it tunes
        std::optional<GaitParameters> shown;
        control.progress = [&](const TuneProgress& p) {
            post(ticket, [this, ticket, p] { Q_EMIT progress(ticket, p); });
            if (shown && *shown == p.bestGait)
                return;  // the same best walk: drawn already
            shown = p.bestGait;
            GaitControl gc;
            gc.stop = stop;
            GaitOutcome g = generateGait(robot, p.bestGait, gc);
            if (g.gait && !g.gait->cancelled)
                post(ticket, [this, ticket, walk = std::move(*g.gait), p] {
                    Q_EMIT bestWalk(ticket, walk, p.bestScore, p.bestFeasible);
                });
        };
        TuneOutcome outcome = tuneWalk(robot, gait, settings, control);
        finish(ticket, [this, ticket, outcome = std::move(outcome)] { Q_EMIT finished(ticket, outcome); });
    });
}

}  // namespace gs
