#pragma once
// What the stream refuses before it sends a byte, in one place: `stream`, `stream --dry-run` and `export` all ask it
// (docs/robot-link.md, docs/export.md), so a walk the stream refuses is not written as code that plays it unasked.

#include "gait/gaitgenerator.h"
#include "link/dryrun.h"
#include "link/servotable.h"

#include <QString>

namespace gs {

struct StreamCheck {
    bool force = false;  ///< --force: a flagged gait goes ahead
    qint32 baud = 0;     ///< the line's baud rate; 0: no serial line carries the frames (no bandwidth check)
    bool maestroMultipleTargets = false;
};

/// Empty when the play may go ahead; else why not, naming `gaitLabel`: a flagged gait (frames not converged or
/// unstable: the robot may fall) without `force`, then a play whose bytes exceed 80% of what the baud rate carries
/// (LinkSafety::budget, naming the rate that would fit).
QString streamRefusal(const Gait& gait, const LinkTrack& track, const ServoTable& table, const PlayOptions& options,
                      const StreamCheck& check, const QString& gaitLabel);

}  // namespace gs
