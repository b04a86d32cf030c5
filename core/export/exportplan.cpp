#include "export/exportplan.h"

#include "base/units.h"
#include "link/dryrun.h"
#include "link/gaitstreamer.h"
#include "link/motionguard.h"

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

/// The wire values of `poses` through the table; empty `error` when every value has one.
ValueRows wireRows(const ServoTable& table, const std::vector<Eigen::VectorXd>& poses, QString& error)
{
    ValueRows rows;
    rows.width = table.size();
    rows.values.reserve(poses.size() * size_t(table.size()));
    for (const Eigen::VectorXd& q : poses)
        for (int i = 0; i < table.size(); ++i) {
            const WireValue w = table.wire(i, q[table.channel(i).joint]);
            if (!w.ok() && error.isEmpty())
                error = QStringLiteral("%1: %2").arg(table.channel(i).jointName, w.error);
            rows.values.push_back(w.value);
        }
    return rows;
}

/// The first gait frame the dry run held, as `stream` names it: frame, joint, value, range.
QString heldFrame(const ServoTable& table, const LinkTrack& track, const DryRun& d)
{
    for (size_t k = 0; k < d.frames.size(); ++k) {
        if (d.frames[k].verdict != MotionGuard::Verdict::Held)
            continue;
        const Eigen::VectorXd& q = track.poses[k % track.poses.size()];
        return QStringLiteral("frame %1 (t = %2 s): %3: nothing written")
            .arg(k)
            .arg(d.frames[k].timeS, 0, 'f', 3)
            .arg(table.rangeMessage(q, table.outOfRange(q)));
    }
    return QString();
}

}  // namespace

long long ExportPlan::periodUs() const { return roundHalfAway(1e6 / rateHz); }

ExportPlanBuild buildExportPlan(const Gait& gait, const RobotDescription& robot, ExportProtocol protocol, int loops,
                                const QString& gaitName, const QString& gaitChecksum)
{
    const LinkProtocol link = linkProtocolOf(protocol);
    // A pwm servo's id is a pin or a driver channel: exportWalk checks it against the board (Mega pins 0-69).
    ServoTableBuild b = ServoTable::build(robot, link, protocol == ExportProtocol::Pwm ? kMaxPwmPin : -1);
    if (!b.table)
        return {std::nullopt, b.error, true};
    const ServoTable& table = *b.table;
    const LinkTrack track = trackFromGait(gait);
    PlayOptions o;
    // The guard's state entering a frame is the pose it last sent, nothing else: when the second loop repeats the
    // first, every later loop repeats it too. Two loops decide what N loops would, in the memory of two (65535 loops
    // of a 300-frame walk were 20 million frames, 4.4 GB, before).
    o.loops = std::min(loops, 2);
    const DryRun d = dryRun(table, track, o);
    if (!d.error.isEmpty())
        return {std::nullopt, d.error};
    if (const QString held = heldFrame(table, track, d); !held.isEmpty())
        return {std::nullopt, held};

    const size_t n = track.poses.size();
    std::vector<Eigen::VectorXd> sent;
    sent.reserve(n);
    for (size_t k = 0; k < n; ++k)
        sent.push_back(d.frames[k].pose);
    // Every loop must tell the servos the same numbers, or one loop's table would not play the others.
    for (size_t k = n; k < d.frames.size(); ++k)
        if (d.frames[k].pose != sent[k % n])
            return {std::nullopt,
                    QStringLiteral("loop %1, frame %2: %3: the walk's last frame is too far from its first for the "
                                   "joints' max speed, so a loop would not repeat the first; export with --loop 1")
                        .arg(k / n + 1)
                        .arg(k % n)
                        .arg(d.frames[k].reason)};

    ExportPlan p;
    p.gaitName = gaitName;
    p.gaitChecksum = gaitChecksum;
    p.robotName = robot.name;
    p.protocol = protocol;
    p.rateHz = track.rateHz;
    p.loops = loops;
    for (int i = 0; i < table.size(); ++i) {
        p.servoIds.push_back(table.channel(i).calibration.servoId);
        p.jointNames << table.channel(i).jointName;
    }
    for (size_t k = 0; k < n; ++k)
        p.slowed += d.frames[k].verdict == MotionGuard::Verdict::Slowed;
    const Eigen::VectorXd home = Eigen::VectorXd::Zero(table.dof()).cwiseMax(table.lower()).cwiseMin(table.upper());
    const Eigen::VectorXd& exit = track.poses.front();
    QString error;
    p.home = wireRows(table, {home}, error);
    p.rampIn = wireRows(
        table, rampPoses(table, home, track.poses.front(), track.rateHz, o.rampSpeedScale, track.maxJointSpeed), error);
    p.frames = wireRows(table, sent, error);
    p.rampOut = wireRows(
        table, rampPoses(table, d.frames.back().pose, exit, track.rateHz, o.rampSpeedScale, track.maxJointSpeed),
        error);
    p.exitPose = wireRows(table, {exit}, error);
    if (!error.isEmpty())
        return {std::nullopt, error};
    return {std::move(p), {}};
}

}  // namespace gs
