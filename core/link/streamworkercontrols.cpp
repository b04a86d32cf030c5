// The streamer worker's controls: pause, resume, stop, emergency stop, live mode (the clock and the start are in
// streamworker.cpp).

#include "link/streamworker.h"

namespace gs {

namespace {
using namespace std::chrono_literals;
double seconds(StreamWorker::Clock::duration d) { return std::chrono::duration<double>(d).count(); }
StreamWorker::Clock::duration fromSeconds(double s)
{
    return std::chrono::duration_cast<StreamWorker::Clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

// ---- pause, stop, emergency stop, live
// --------------------------------------------------------------------------------

void StreamWorker::pause()
{
    if (m_phase != Phase::RampIn && m_phase != Phase::Gait && m_phase != Phase::RampOut)
        return;
    m_pausedPhase = m_phase;
    m_pauseStart = Clock::now();
    // The held pose keeps going out at the frame period (Hold has no end).
    const Clock::time_point first = m_pauseStart + fromSeconds(phasePeriod());
    const Clock::time_point phaseStart = m_phaseStart;
    const long long lastIndex = m_lastIndex;
    m_phase = Phase::Hold;
    m_phaseStart = first;
    m_lastIndex = -1;
    arm(first);
    // Remember where the paused phase was, to resume it as if no time had passed.
    m_resumePhaseStart = phaseStart;
    m_resumeLastIndex = lastIndex;
    log(QStringLiteral("paused"));
    setState(LinkState::Paused);
}

void StreamWorker::resume()
{
    if (m_phase != Phase::Hold)
        return;
    const Clock::duration paused = Clock::now() - m_pauseStart;
    m_phase = m_pausedPhase;
    m_phaseStart = m_resumePhaseStart + paused;
    m_lastIndex = m_resumeLastIndex;
    log(QStringLiteral("resumed after %1 s").arg(seconds(paused), 0, 'f', 2));
    setState(m_phase == Phase::RampIn ? LinkState::RampingIn
             : m_phase == Phase::Gait ? LinkState::Playing
                                      : LinkState::RampingOut);
    arm(m_phaseStart + fromSeconds((m_lastIndex + 1) * phasePeriod()));
}

void StreamWorker::stop()
{
    if (m_state == LinkState::Live)
        return stopLive();
    if (m_state == LinkState::Reading && m_after == After::Ramp) {
        m_readTimer.stop();
        setState(LinkState::Idle);
        m_playing = false;
        StreamReport r = m_report;
        r.end = StreamReport::End::Stopped;
        r.reason = QStringLiteral("stopped before the first frame");
        Q_EMIT finished(r);
        return;
    }
    if (m_phase == Phase::Hold && m_pausedPhase == Phase::RampOut)
        return resume();  // already on the way to the exit pose
    if (!m_playing || m_phase == Phase::RampOut)
        return;
    m_stopAsked = true;
    log(QStringLiteral("stop: ramping to the exit pose"));
    beginRampOut(Clock::now() + fromSeconds(1.0 / m_track.rateHz));
}

void StreamWorker::beginRampOut(Clock::time_point firstDue)
{
    m_phase = Phase::RampOut;  // phasePeriod() of the ramp, for enterPhase
    m_ramp = rampPoses(*m_table, m_safety->last(), m_exitPose, m_track.rateHz, m_options.rampSpeedScale,
                       m_track.maxJointSpeed);
    if (m_ramp.empty())
        m_ramp.push_back(m_exitPose);  // one frame at the exit pose: the ramp's end is always sent
    enterPhase(Phase::RampOut, firstDue);
}

void StreamWorker::finishPlay(StreamReport::End end, const QString& reason)
{
    m_tick.stop();
    m_phase = Phase::None;
    if (end == StreamReport::End::Completed || end == StreamReport::End::Stopped) {
        if (protocolHasWatchdog(m_settings.protocol) && m_port && write(m_codec->watchdog(0)))
            log(QStringLiteral("bus watchdog disarmed"));
        if (m_port)
            setState(LinkState::Idle);
    }
    const bool close = m_closeAfterStop && m_port && end != StreamReport::End::EmergencyStop;
    if (!m_playing) {
        if (close)
            closeNow();
        return;
    }
    m_playing = false;
    m_report.end = end;
    m_report.reason = reason;
    m_report.latenessP50Ms = m_lateness.percentileMs(0.50);
    m_report.latenessP99Ms = m_lateness.percentileMs(0.99);
    m_report.latenessMaxMs = m_lateness.maxMs();
    m_report.meanPeriodMs = m_gaitPeriodsCount ? double(m_gaitPeriodsSum) / m_gaitPeriodsCount / 1e6 : 0.0;
    m_report.durationS = seconds(Clock::now() - m_firstByte);
    log(QStringLiteral("play ended (%1): %2 of %3 frames sent, %4 late, %5 skipped, %6 held, %7 slowed%8")
            .arg(end == StreamReport::End::Completed       ? QStringLiteral("completed")
                 : end == StreamReport::End::Stopped       ? QStringLiteral("stopped")
                 : end == StreamReport::End::EmergencyStop ? QStringLiteral("emergency stop")
                                                           : QStringLiteral("error"))
            .arg(m_report.framesSent)
            .arg(m_report.framesTotal)
            .arg(m_report.framesLate)
            .arg(m_report.framesSkipped)
            .arg(m_report.framesHeld)
            .arg(m_report.framesSlowed)
            .arg(reason.isEmpty() ? QString() : QStringLiteral(": ") + reason));
    Q_EMIT finished(m_report);
    if (close)
        closeNow();  // disconnect asked while moving: the robot stands at the exit pose now
}

void StreamWorker::emergencyStop()
{
    m_stopAt = Clock::now();
    m_tick.stop();
    m_readTimer.stop();
    m_phase = Phase::None;
    m_closeAfterStop = false;
    if (m_port) {
        // Out first: whatever has not reached the wire (here, in QSerialPort, in the tty's queue) is thrown away,
        // then the stop (a resync byte where a cut frame needs one, then torque off or the hold). Its bytes are
        // exempt from the write timeout: they wait for the line as long as it takes and are never discarded.
        m_writer.discard();
        m_inFlightCount = 0;
        m_pendingSince.reset();
        m_stopOut = true;
        const QByteArray stop =
            m_safety->stopBytes(*m_codec, m_posed, m_longestFrame, seconds(Clock::now() - m_firstByte));
        QString e;
        if (!stop.isEmpty() && !m_writer.send(stop, &e)) {
            failLink(QStringLiteral("%1: the emergency stop could not be written (%2)").arg(m_settings.portName, e));
            return;
        }
        if (!stop.isEmpty()) {
            const bool queued = m_writer.pending() > 0;
            log(QStringLiteral("EMERGENCY STOP: %1%2")
                    .arg(protocolHasTorqueOff(m_settings.protocol) ? QStringLiteral("torque off")
                                                                   : QStringLiteral("last pose held"))
                    .arg(queued ? QStringLiteral(" (the line takes nothing now: it goes out first when it does)")
                                : QString()));
            checkDrain();
        }
        setState(LinkState::EmergencyStopped);
    }
    if (m_playing)
        finishPlay(StreamReport::End::EmergencyStop, QStringLiteral("emergency stop"));
}

void StreamWorker::setLiveTarget(const Eigen::VectorXd& q)
{
    if (m_state != LinkState::Live)
        return;
    if (q.size() != m_table->dof()) {
        log(QStringLiteral("live pose with %1 angles ignored: the robot has %2 joints")
                .arg(q.size())
                .arg(m_table->dof()));
        return;
    }
    m_liveTarget = q;  // only the latest counts: the clock sends at most liveRateHz poses a second
}

void StreamWorker::stopLive()
{
    if (m_state != LinkState::Live)
        return;
    m_tick.stop();
    m_phase = Phase::None;
    if (protocolHasWatchdog(m_settings.protocol) && write(m_codec->watchdog(0)))
        log(QStringLiteral("bus watchdog disarmed"));
    log(QStringLiteral("live mode off"));
    if (m_port)
        setState(LinkState::Idle);  // closePort() goes on to close
}

QString linkStateName(LinkState s)
{
    switch (s) {
    case LinkState::Closed: return QStringLiteral("closed");
    case LinkState::Idle: return QStringLiteral("idle");
    case LinkState::Reading: return QStringLiteral("reading");
    case LinkState::RampingIn: return QStringLiteral("ramping in");
    case LinkState::Playing: return QStringLiteral("playing");
    case LinkState::Paused: return QStringLiteral("paused");
    case LinkState::RampingOut: return QStringLiteral("ramping out");
    case LinkState::Live: return QStringLiteral("live");
    case LinkState::EmergencyStopped: return QStringLiteral("emergency stopped");
    case LinkState::Failed: return QStringLiteral("failed");
    }
    return QString();
}

}  // namespace gs
