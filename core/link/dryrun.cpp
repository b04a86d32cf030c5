#include "link/dryrun.h"

#include "link/servounits.h"

namespace gs {

DryRun dryRun(const ServoTable& table, const LinkTrack& track, const PlayOptions& options, bool maestroMultiple,
              const DryRunSink& sink)
{
    DryRun out;
    if (track.poses.empty() || !(track.rateHz > 0.0) || !(options.speed > 0.0) || options.loops < 1) {
        out.error = QStringLiteral("nothing to play: %1 frames at %2 Hz, speed %3, %4 loops")
                        .arg(track.poses.size())
                        .arg(track.rateHz)
                        .arg(options.speed)
                        .arg(options.loops);
        return out;
    }
    for (size_t k = 0; k < track.poses.size(); ++k)
        if (track.poses[k].size() != table.dof()) {
            out.error = QStringLiteral("frame %1 has %2 angles, the robot has %3 joints")
                            .arg(k)
                            .arg(track.poses[k].size())
                            .arg(table.dof());
            return out;
        }
    if (const int j = table.outOfRange(track.poses.front()); j >= 0) {
        out.error = QStringLiteral("the gait's first frame: %1: nothing would be sent")
                        .arg(table.rangeMessage(track.poses.front(), j));
        return out;
    }
    LinkCodec codec(table, maestroMultiple);
    MotionGuard guard(table);
    guard.reset(track.poses.front());
    const double period = 1.0 / (track.rateHz * options.speed);
    const int moveMs = int(roundHalfAway(period * 1000.0));
    const long long total = (long long)track.poses.size() * options.loops;
    if (!sink)
        out.frames.reserve(size_t(total));
    const double moveS = commandedMoveS(table.protocol(), period, period);
    for (long long k = 0; k < total; ++k) {
        DryRunFrame f;
        f.timeS = double(k) * period;
        // Every frame goes out (a held one re-sends the last pose), so each move has one period.
        f.verdict = guard.step(track.poses[size_t(k % (long long)track.poses.size())], moveS, &f.reason);
        out.held += f.verdict == MotionGuard::Verdict::Held;
        out.slowed += f.verdict == MotionGuard::Verdict::Slowed;
        QString e;
        if (!codec.appendFrame(f.bytes, guard.last(), f.timeS, moveMs, &e)) {
            out.error = QStringLiteral("frame %1: %2").arg(k).arg(e);
            out.frames.clear();
            return out;
        }
        f.pose = guard.last();
        if (sink)
            sink(f);
        else
            out.frames.push_back(std::move(f));
    }
    return out;
}

}  // namespace gs
