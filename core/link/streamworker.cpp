#include "link/streamworker.h"

#include <QCoreApplication>
#include <QSerialPortInfo>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <utility>

namespace gs {

namespace {
using namespace std::chrono_literals;
constexpr int kMaxEventLogs = 20;  ///< per kind (held, slowed) and play; the report counts them all

double seconds(StreamWorker::Clock::duration d) { return std::chrono::duration<double>(d).count(); }
StreamWorker::Clock::duration fromSeconds(double s)
{
    return std::chrono::duration_cast<StreamWorker::Clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

StreamWorker::StreamWorker(QObject* parent)
    : QObject(parent)
    , m_tick(this)
    , m_readTimer(this)

    , m_drainTimer(this)
{
    m_tick.setSingleShot(true);
    m_tick.setTimerType(Qt::PreciseTimer);
    m_readTimer.setSingleShot(true);
    m_drainTimer.setInterval(1);  // only while bytes wait for the line
    connect(&m_tick, &QTimer::timeout, this, &StreamWorker::tick);
    connect(&m_readTimer, &QTimer::timeout, this, &StreamWorker::onReadTimeout);
    connect(&m_drainTimer, &QTimer::timeout, this, &StreamWorker::onDrain);
}

StreamWorker::~StreamWorker() { closeNow(); }

void StreamWorker::setState(LinkState s)
{
    if (s == m_state)
        return;
    m_state = s;
    Q_EMIT stateChanged(s);
}

void StreamWorker::log(const QString& line) { Q_EMIT logLine(line); }

// ---- the port -----------------------------------------------------------------------------------------------------

void StreamWorker::openPort(const LinkSettings& settings)
{
    if (m_playing)
        finishPlay(StreamReport::End::Stopped, QStringLiteral("port reopened"));
    closeNow();
    // A port failed inside its own signal is released with deleteLater: let it close before the same path opens again.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    m_settings = settings;
    ServoTableBuild b = ServoTable::build(settings.robot, settings.protocol);
    if (!b.table) {
        log(QStringLiteral("cannot drive this robot over %1: %2").arg(protocolName(settings.protocol), b.error));
        Q_EMIT linkError(b.error);
        setState(LinkState::Closed);
        return;
    }
    m_table = std::move(*b.table);
    m_codec = std::make_unique<LinkCodec>(*m_table, settings.maestroMultipleTargets);
    m_safety = std::make_unique<LinkSafety>(*m_table, settings.protocol);
    m_splitter = ReplySplitter(settings.protocol);
    m_port = new QSerialPort(this);
    m_port->setPortName(settings.portName);
    m_port->setBaudRate(settings.baud > 0 ? settings.baud : protocolDefaultBaud(settings.protocol));
    m_port->setDataBits(QSerialPort::Data8);
    m_port->setParity(QSerialPort::NoParity);
    m_port->setStopBits(QSerialPort::OneStop);
    m_port->setFlowControl(QSerialPort::NoFlowControl);
    if (!m_port->open(QIODevice::ReadWrite)) {
        const QString e = QStringLiteral("%1: cannot open (%2)").arg(settings.portName, m_port->errorString());
        delete std::exchange(m_port, nullptr);
        log(e);
        Q_EMIT linkError(e);
        setState(LinkState::Closed);
        return;
    }
    // Queued: QSerialPort may report ReadError again and again once the other end is gone; the first one closes
    // the port, the rest find it closed.
    connect(m_port, &QSerialPort::errorOccurred, this, &StreamWorker::onPortError, Qt::QueuedConnection);
    connect(m_port, &QSerialPort::readyRead, this, &StreamWorker::onReadyRead);
    m_writer.attach(m_port);
    m_open = true;
    m_firstCommand = true;
    m_posed = m_stopOut = m_closeAfterStop = false;
    m_longestFrame = 0;
    m_inFlightCount = 0;
    m_pendingSince.reset();
    log(QStringLiteral("connected to %1 at %2 baud, %3, %4 servos; %5")
            .arg(settings.portName)
            .arg(m_port->baudRate())
            .arg(protocolName(settings.protocol))
            .arg(m_table->size())
            .arg(m_realtime ? QStringLiteral("real-time scheduling")
                            : QStringLiteral("no real-time scheduling (frame timing depends on the machine's load)")));
    setState(LinkState::Idle);
}

void StreamWorker::closePort()
{
    if (!m_port)
        return;
    const bool moving = m_state == LinkState::RampingIn || m_state == LinkState::Playing ||
                        m_state == LinkState::Paused || m_state == LinkState::RampingOut || m_state == LinkState::Live;
    if (moving) {
        m_closeAfterStop = true;
        if (m_state != LinkState::RampingOut)
            log(QStringLiteral("disconnect while moving: the normal stop first (ramp to the exit pose), then close"));
        stop();  // live and reading end at once (Idle); a play ramps out, then finishPlay() closes
        if (m_state != LinkState::Idle)
            return;
    }
    closeNow();
}

void StreamWorker::closeNow()
{
    m_closeAfterStop = false;
    if (!m_port)
        return;
    m_tick.stop();
    m_readTimer.stop();
    m_drainTimer.stop();
    m_phase = Phase::None;
    if (m_stopOut)
        m_writer.waitDrained(std::max(50, m_settings.writeTimeoutMs));  // an emergency stop still queued
    m_writer.detach();
    m_port->disconnect(this);
    m_port->close();
    delete std::exchange(m_port, nullptr);
    m_open = false;
    if (m_playing)
        finishPlay(StreamReport::End::Stopped, QStringLiteral("port closed"));
    log(QStringLiteral("disconnected"));
    setState(LinkState::Closed);
}

void StreamWorker::onPortError(QSerialPort::SerialPortError e)
{
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError || !m_port || !m_port->isOpen())
        return;
    // A pty whose other end closed, a USB adapter pulled out: QSerialPort says "Inappropriate ioctl for device" or
    // "Input/output error"; what happened is that the port is gone.
    const bool vanished = e == QSerialPort::ResourceError || e == QSerialPort::ReadError;
    failLink(vanished ? QStringLiteral("%1: the port vanished (%2)").arg(m_settings.portName, m_port->errorString())
                      : QStringLiteral("%1: %2").arg(m_settings.portName, m_port->errorString()));
}

void StreamWorker::failLink(const QString& reason, bool lastStop)
{
    m_tick.stop();
    m_readTimer.stop();
    m_drainTimer.stop();
    QSerialPort* port = std::exchange(m_port, nullptr);
    bool attempt = false;
    if (port && lastStop && m_safety) {
        // The line took nothing for writeTimeoutMs: throw the backlog away and try once more to stop the robot.
        m_writer.discard();
        const QByteArray stop = m_safety->stopBytes(*m_codec, m_posed, m_longestFrame, 0.0);
        attempt = !stop.isEmpty() && m_writer.send(stop, nullptr);
    }
    m_open = false;
    m_closeAfterStop = false;
    log(QStringLiteral("link failed, port closed: %1").arg(reason));
    const bool capturing = m_state == LinkState::Reading && m_after == After::Capture;
    m_phase = Phase::None;
    setState(LinkState::Failed);  // before finished(): a receiver sees the state the report ends in
    if (m_playing)
        finishPlay(StreamReport::End::Error, reason);
    if (capturing)
        Q_EMIT captureFailed(reason);
    Q_EMIT linkError(reason);
    if (port) {
        if (attempt) {  // reported first; then up to another writeTimeoutMs for the line to take the stop
            const QString what = protocolHasTorqueOff(m_settings.protocol) ? QStringLiteral("torque off")
                                                                           : QStringLiteral("the last pose held");
            log(m_writer.waitDrained(m_settings.writeTimeoutMs)
                    ? QStringLiteral("last attempt: %1 taken by the line").arg(what)
                    : QStringLiteral("last attempt at %1: not taken by the line in %2 ms")
                          .arg(what)
                          .arg(m_settings.writeTimeoutMs));
        }
        m_writer.detach();
        port->disconnect(this);
        port->deleteLater();  // maybe inside its own readyRead: closed and freed once its signal has returned
    }
}

// ---- starting: read the present pose (or take the home pose), then torque on and ramp in ---------------------------

Eigen::VectorXd StreamWorker::defaultHome() const
{
    return Eigen::VectorXd::Zero(m_table->dof()).cwiseMax(m_table->lower()).cwiseMin(m_table->upper());
}

bool StreamWorker::validPose(const Eigen::VectorXd& q, const QString& what, QString& error) const
{
    if (q.size() != m_table->dof()) {
        error = QStringLiteral("%1 has %2 angles, the robot has %3 joints").arg(what).arg(q.size()).arg(m_table->dof());
        return false;
    }
    if (const int j = m_table->outOfRange(q); j >= 0) {
        error = QStringLiteral("%1: %2").arg(what, m_table->rangeMessage(q, j));
        return false;
    }
    return true;
}

void StreamWorker::refuse(const QString& reason)
{
    log(QStringLiteral("refused: %1").arg(reason));
    StreamReport r;
    r.end = StreamReport::End::Refused;
    r.reason = reason;
    r.framesTotal = int(std::min<long long>(std::numeric_limits<int>::max(),
                                            (long long)m_track.poses.size() * std::max(1, m_options.loops)));
    m_playing = false;
    Q_EMIT finished(r);
}

void StreamWorker::play(const LinkTrack& track, const PlayOptions& options)
{
    m_track = track;
    m_options = options;
    if (!m_port)
        return refuse(QStringLiteral("no port open: connect first"));
    if (m_state != LinkState::Idle && m_state != LinkState::EmergencyStopped)
        return refuse(QStringLiteral("busy (%1): stop first").arg(linkStateName(m_state)));
    if (track.poses.empty())
        return refuse(QStringLiteral("the gait has no frames"));
    if (!(track.rateHz > 0.0 && track.rateHz <= 1000.0))
        return refuse(QStringLiteral("frame rate %1 Hz: must lie in (0, 1000]").arg(track.rateHz));
    if (!(options.speed > 0.0 && options.speed <= 10.0))
        return refuse(QStringLiteral("speed %1: must lie in (0, 10]").arg(options.speed));
    if (options.loops < 1)
        return refuse(QStringLiteral("loops %1: must be at least 1").arg(options.loops));
    if ((long long)track.poses.size() * options.loops > std::numeric_limits<int>::max())
        return refuse(QStringLiteral("%1 frames x %2 loops: more frames than a stream counts (%3); fewer loops")
                          .arg(track.poses.size())
                          .arg(options.loops)
                          .arg(std::numeric_limits<int>::max()));
    if (!(options.rampSpeedScale > 0.0 && options.rampSpeedScale <= 1.0))
        return refuse(QStringLiteral("ramp speed scale %1: must lie in (0, 1]").arg(options.rampSpeedScale));
    for (size_t k = 0; k < track.poses.size(); ++k)
        if (track.poses[k].size() != m_table->dof())
            return refuse(QStringLiteral("frame %1 has %2 angles, the robot has %3 joints")
                              .arg(k)
                              .arg(track.poses[k].size())
                              .arg(m_table->dof()));
    QString e;
    if (!validPose(track.poses.front(), QStringLiteral("the gait's first frame"), e))
        return refuse(e + QStringLiteral(": nothing sent"));
    m_exitPose = options.exitPose.value_or(track.poses.front());
    if (!validPose(m_exitPose, QStringLiteral("exit pose"), e))
        return refuse(e);
    if (m_stopOut && m_writer.pending() > 0)
        return refuse(QStringLiteral("the emergency stop is still waiting for the line to take it"));
    if (const BandwidthBudget b = LinkSafety::budget(*m_codec, track, options, m_port->baudRate()); !b.fits)
        return refuse(b.message);
    if (!planWatchdog(1.0 / (track.rateHz * std::min(1.0, options.speed))))
        return;
    m_report = StreamReport();
    m_report.framesTotal = int(track.poses.size()) * options.loops;
    m_lateness.clear();
    m_gaitPeriodsSum = 0;
    m_gaitPeriodsCount = 0;
    m_slowLogged = m_heldLogged = m_behindLogged = 0;
    m_stopOut = false;
    m_stopAsked = false;
    m_playing = true;
    log(QStringLiteral("play: %1 frames at %2 Hz x %3, %4 loop(s)")
            .arg(track.poses.size())
            .arg(track.rateHz)
            .arg(options.speed)
            .arg(options.loops));
    beginStart(After::Ramp);
}

void StreamWorker::startLive(const PlayOptions& options)
{
    if (!m_port || (m_state != LinkState::Idle && m_state != LinkState::EmergencyStopped)) {
        log(QStringLiteral("live mode refused: %1")
                .arg(m_port ? QStringLiteral("busy (%1)").arg(linkStateName(m_state)) : QStringLiteral("no port")));
        return;
    }
    m_options = options;
    m_track = LinkTrack{m_settings.liveRateHz, {}};
    m_playing = false;
    if (!planWatchdog(1.0 / m_settings.liveRateHz))
        return;
    beginStart(After::Live);
}

bool StreamWorker::planWatchdog(double longestIntervalS)
{
    m_watchdogMs = 0;
    if (!protocolHasWatchdog(m_settings.protocol))
        return true;
    const WatchdogPlan w = LinkSafety::watchdog(longestIntervalS, m_settings.watchdogMs);
    if (!w.ok()) {
        if (m_playing || m_track.poses.size() > 0)
            refuse(w.error);
        else
            log(QStringLiteral("live mode refused: %1").arg(w.error));
        return false;
    }
    if (!w.note.isEmpty())
        log(w.note);
    m_watchdogMs = w.ms;
    return true;
}

void StreamWorker::beginStart(After after)
{
    m_stopOut = false;
    m_after = after;
    if (protocolCanRead(m_settings.protocol))
        return beginRead(after);
    const Eigen::VectorXd home = m_options.homePose.value_or(defaultHome());
    startFrom(home, false);
}

void StreamWorker::startFrom(const Eigen::VectorXd& start, bool wasRead)
{
    QString e;
    if (!validPose(start, wasRead ? QStringLiteral("the present pose") : QStringLiteral("the home pose"), e)) {
        setState(LinkState::Idle);
        if (m_after == After::Ramp)
            refuse(e + (wasRead ? QStringLiteral(": move the robot into its calibrated range first") : QString()));
        else
            log(QStringLiteral("live mode refused: %1").arg(e));
        return;
    }
    m_safety->reset(start, Clock::now());
    const double period = 1.0 / m_track.rateHz;
    const int moveMs = int(roundHalfAway(period * 1000.0));
    // Hold where the robot is, then torque on (a Dynamixel moves nowhere: its goal is its present position), then
    // the watchdog. A watchdog error left from an earlier session is cleared first (writing 0 clears it).
    if (protocolHasWatchdog(m_settings.protocol) && !write(m_codec->watchdog(0)))
        return;
    if (!sendPose(start, 0.0, moveMs))
        return;
    if (protocolHasTorqueOff(m_settings.protocol) && !write(m_codec->torque(true)))
        return;
    if (protocolHasWatchdog(m_settings.protocol)) {
        if (!write(m_codec->watchdog(m_watchdogMs)))
            return;
        log(QStringLiteral("bus watchdog armed: %1 ms").arg(m_watchdogMs));
    }
    m_firstByte = Clock::now();
    if (m_after == After::Live) {
        m_liveTarget = start;
        setState(LinkState::Live);
        enterPhase(Phase::Live, Clock::now() + fromSeconds(period));
        return;
    }
    m_report.startPoseRead = wasRead;
    m_report.startPose = start;
    m_ramp = rampPoses(*m_table, start, m_track.poses.front(), m_track.rateHz, m_options.rampSpeedScale,
                       m_track.maxJointSpeed);
    m_report.rampInFrames = int(m_ramp.size());
    log(QStringLiteral("ramp in from the %1 pose: %2 frames")
            .arg(wasRead ? QStringLiteral("read") : QStringLiteral("home"))
            .arg(m_ramp.size()));
    enterPhase(m_ramp.empty() ? Phase::Gait : Phase::RampIn, Clock::now() + fromSeconds(period));
}

// ---- the clock ------------------------------------------------------------------------------------------------------

long long StreamWorker::phaseCount() const
{
    switch (m_phase) {
    case Phase::RampIn:
    case Phase::RampOut: return (long long)m_ramp.size();
    case Phase::Gait: return (long long)m_track.poses.size() * m_options.loops;
    case Phase::Hold:
    case Phase::Live: return std::numeric_limits<long long>::max() / 2;
    case Phase::None: return 0;
    }
    return 0;
}

double StreamWorker::phasePeriod() const
{
    return m_phase == Phase::Gait ? 1.0 / (m_track.rateHz * m_options.speed) : 1.0 / m_track.rateHz;
}

const Eigen::VectorXd& StreamWorker::phasePose(long long k) const
{
    switch (m_phase) {
    case Phase::RampIn:
    case Phase::RampOut: return m_ramp[size_t(k)];
    case Phase::Gait: return m_track.poses[size_t(k % (long long)m_track.poses.size())];
    case Phase::Live: return m_liveTarget;
    default: return m_safety->last();
    }
}

void StreamWorker::enterPhase(Phase p, Clock::time_point firstDue)
{
    m_phase = p;
    m_phaseStart = firstDue;
    m_lastIndex = -1;
    switch (p) {
    case Phase::RampIn: setState(LinkState::RampingIn); break;
    case Phase::Gait: setState(LinkState::Playing); break;
    case Phase::RampOut: setState(LinkState::RampingOut); break;
    case Phase::Live: setState(LinkState::Live); break;
    default: break;
    }
    arm(firstDue);
}

void StreamWorker::arm(Clock::time_point due)
{
    m_nextDue = due;
    const Clock::duration left = due - Clock::now();
    // Wake a little early on the event loop's millisecond timer, then wait out the rest precisely in tick().
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(left - 1500us);
    m_tick.start(std::max(0, int(ms.count())));
}

void StreamWorker::tick()
{
    if (m_phase == Phase::None || !m_port)
        return;
    Clock::time_point now = Clock::now();
    if (now < m_nextDue) {
        if (m_nextDue - now > 2ms)
            return arm(m_nextDue);
        std::this_thread::sleep_until(m_nextDue);
        now = Clock::now();
    }
    const double period = phasePeriod();
    const long long count = phaseCount();
    long long k = (long long)std::floor(seconds(now - m_phaseStart) / period + 1e-9);
    if (k >= count) {
        if (m_lastIndex < count - 1) {
            k = count - 1;  // the last frame is never skipped: it is where the phase ends
        } else {
            // The phase is over; the next one starts one period after this one's last frame was due.
            const Clock::time_point next = m_phaseStart + fromSeconds(count * period);
            switch (m_phase) {
            case Phase::RampIn: return enterPhase(Phase::Gait, next);
            case Phase::Gait: return beginRampOut(next);
            case Phase::RampOut:
                return finishPlay(m_stopAsked ? StreamReport::End::Stopped : StreamReport::End::Completed, {});
            default: return;
            }
        }
    }
    if (k <= m_lastIndex)
        return arm(m_phaseStart + fromSeconds((m_lastIndex + 1) * period));
    handleFrame(k, m_phaseStart + fromSeconds(k * period), now);
    if (m_phase != Phase::None && m_port)
        arm(m_phaseStart + fromSeconds((k + 1) * period));
}

void StreamWorker::handleFrame(long long k, Clock::time_point due, Clock::time_point now)
{
    const bool gait = m_phase == Phase::Gait;
    const double period = phasePeriod();
    const int moveMs = int(roundHalfAway(period * 1000.0));
    if (lineBehind()) {
        // More than a frame still waits for the line: queueing another would only build a backlog (and delay an
        // emergency stop). This frame is skipped; the write timeout says when the line has stopped altogether.
        if (gait)
            ++m_report.framesSkipped;
        if (m_behindLogged++ < kMaxEventLogs)
            log(QStringLiteral("%1 %2 not queued: %3 bytes still wait for the line")
                    .arg(gait ? QStringLiteral("frame") : QStringLiteral("step"))
                    .arg(k)
                    .arg(m_writer.pending()));
        m_lastIndex = k;
        checkDrain();
        return;
    }
    if (m_phase == Phase::Hold) {  // paused: the held pose again, so watchdogs and serial timeouts stay fed
        m_lastIndex = k;
        m_safety->resent(due);
        sendPose(m_safety->last(), seconds(now - m_firstByte), moveMs, &due);
        return;
    }
    if (gait && k > m_lastIndex + 1)
        m_report.framesSkipped += int(k - m_lastIndex - 1);
    QString reason;
    const bool wantReason = m_slowLogged < kMaxEventLogs || m_heldLogged < kMaxEventLogs;
    const MotionGuard::Verdict v = m_safety->frame(phasePose(k), due, period, wantReason ? &reason : nullptr);
    const QString where = gait ? QStringLiteral("frame %1").arg(k)
                               : QStringLiteral("%1 step %2").arg(m_phase == Phase::Live ? "live" : "ramp").arg(k);
    if (v == MotionGuard::Verdict::Held) {
        if (gait)
            ++m_report.framesHeld;
        if (m_heldLogged++ < kMaxEventLogs)
            log(QStringLiteral("%1: %2").arg(where, reason));
    } else {
        if (v == MotionGuard::Verdict::Slowed) {
            if (gait)
                ++m_report.framesSlowed;
            if (m_slowLogged++ < kMaxEventLogs)
                log(QStringLiteral("%1: %2").arg(where, reason));
        }
        if (gait) {
            ++m_report.framesSent;
            if (m_report.framesSent > 1) {
                m_gaitPeriodsSum += std::chrono::duration_cast<std::chrono::nanoseconds>(now - m_lastGaitSend).count();
                ++m_gaitPeriodsCount;
            }
            m_lastGaitSend = now;
        } else if (m_phase == Phase::RampOut) {
            ++m_report.rampOutFrames;
        }
    }
    m_lastIndex = k;
    // Held or not, the pose in force goes out: a held frame re-sends the last pose (keeps watchdogs fed).
    const double streamTime = gait ? double(k) * period : seconds(due - m_firstByte);
    if (!sendPose(m_safety->last(), streamTime, moveMs, &due))
        return;
    if (gait && (now - m_lastProgress > 100ms || k + 1 == phaseCount())) {
        m_lastProgress = now;
        Q_EMIT progress(int(k + 1), m_report.framesTotal);
    }
}

}  // namespace gs
