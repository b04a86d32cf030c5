#include "link/streamrefusal.h"

#include "link/linksafety.h"

namespace gs {

QString streamRefusal(const Gait& gait, const LinkTrack& track, const ServoTable& table, const PlayOptions& options,
                      const StreamCheck& check, const QString& gaitLabel)
{
    const QualityReport& q = gait.quality;
    if (!q.ok() && !check.force)
        return QStringLiteral("%1 is flagged: %2 of %3 frames not converged, %4 unstable (the COM leaves the support "
                              "polygon: the robot may fall); `simulate` shows it; --force goes ahead anyway")
            .arg(gaitLabel)
            .arg(q.framesNotConverged)
            .arg(track.poses.size())
            .arg(q.framesUnstable);
    if (check.baud > 0) {
        LinkCodec codec(table, check.maestroMultipleTargets);
        if (const BandwidthBudget b = LinkSafety::budget(codec, track, options, check.baud); !b.fits)
            return QStringLiteral("%1: %2").arg(gaitLabel, b.message);
    }
    return QString();
}

}  // namespace gs
