#pragma once
// A stream without a port: every gait frame through the same safety rules (MotionGuard) and encoder (LinkCodec) as
// the streamer, timed by the schedule instead of the clock (so none is late or skipped). For `stream --dry-run` and
// for previews. The guard starts on the first frame, where the streamer's ramp-in ends.

#include "link/linkcodec.h"
#include "link/linksettings.h"
#include "link/motionguard.h"

#include <QByteArray>
#include <QString>

#include <functional>
#include <vector>

namespace gs {

struct DryRunFrame {
    double timeS = 0.0;  ///< when the stream would send it: k / (rate x speed)
    QByteArray bytes;
    MotionGuard::Verdict verdict = MotionGuard::Verdict::Sent;
    QString reason;        ///< why it was held or slowed
    Eigen::VectorXd pose;  ///< what the bytes command (radians): the frame, slowed, or the last pose when held
};

struct DryRun {
    std::vector<DryRunFrame> frames;  ///< one per gait frame and loop (none when a sink took them)
    long long held = 0, slowed = 0;
    QString error;  ///< a bad track or options (then frames is empty)
};

/// Takes each frame as it is made, in order, instead of DryRun::frames: a walk looped a million times needs no
/// memory per frame.
using DryRunSink = std::function<void(const DryRunFrame&)>;

/// Every frame of `track`, `options.loops` times. With `sink`, the frames go to it and DryRun::frames stays empty;
/// an encoder error stops it (after the frames before it were given).
DryRun dryRun(const ServoTable& table, const LinkTrack& track, const PlayOptions& options,
              bool maestroMultipleTargets = true, const DryRunSink& sink = {});

}  // namespace gs
