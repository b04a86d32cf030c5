#include "link/gaitstreamer.h"

#include "link/streamworker.h"

#include <QElapsedTimer>
#include <QSerialPortInfo>

#if defined(Q_OS_UNIX)
#include <pthread.h>
#include <sched.h>
#endif

namespace gs {

namespace {
constexpr int kCloseWaitMs = 30000;  ///< the longest ramp to the exit pose waited for when the streamer goes away
}

LinkTrack trackFromGait(const Gait& gait)
{
    LinkTrack t;
    t.rateHz = gait.parameters.rate;
    t.maxJointSpeed = gait.parameters.maxJointSpeed;
    t.poses.reserve(gait.frames.size());
    for (const GaitFrame& f : gait.frames)
        t.poses.push_back(f.angles);
    return t;
}

GaitStreamer::GaitStreamer(QObject* parent)
    : QObject(parent)
{
    qRegisterMetaType<gs::LinkState>();
    qRegisterMetaType<gs::StreamReport>();
    qRegisterMetaType<Eigen::VectorXd>();
    m_thread.setObjectName(QStringLiteral("gaitswarm-link"));
    m_worker = new StreamWorker;
    m_worker->moveToThread(&m_thread);
    connect(m_worker, &StreamWorker::stateChanged, this, [this](LinkState s) {
        m_state.store(s);
        Q_EMIT stateChanged(s);
    });
    connect(m_worker, &StreamWorker::logLine, this, &GaitStreamer::logLine);
    connect(m_worker, &StreamWorker::progress, this, &GaitStreamer::progress);
    connect(m_worker, &StreamWorker::finished, this, &GaitStreamer::finished);
    connect(m_worker, &StreamWorker::captured, this, &GaitStreamer::captured);
    connect(m_worker, &StreamWorker::captureFailed, this, &GaitStreamer::captureFailed);
    connect(m_worker, &StreamWorker::linkError, this, &GaitStreamer::linkError);
    m_thread.start(QThread::TimeCriticalPriority);
    // Frames on time under load: real-time scheduling for the link thread where the system allows it (root,
    // CAP_SYS_NICE or an RLIMIT_RTPRIO grant); it only ever sleeps between frames, so it cannot starve the machine.
    QMetaObject::invokeMethod(
        m_worker,
        [w = m_worker] {
#if defined(Q_OS_UNIX)
            sched_param sp{};
            sp.sched_priority = std::min(20, sched_get_priority_max(SCHED_FIFO));
            w->setRealtime(pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0);
#else
            w->setRealtime(false);
#endif
        },
        Qt::QueuedConnection);
}

GaitStreamer::~GaitStreamer()
{
    StreamWorker* w = m_worker;
    // A robot that moves is brought to its exit pose first (the normal stop), never dropped: closePort() ramps out
    // and closes when the ramp ends (a stalled line fails within writeTimeoutMs and closes too).
    QMetaObject::invokeMethod(w, &StreamWorker::closePort, Qt::QueuedConnection);
    QElapsedTimer waited;
    waited.start();
    while (!w->portClosed() && waited.elapsed() < kCloseWaitMs)
        QThread::msleep(5);
    QMetaObject::invokeMethod(
        w,
        [w] {
            w->closeNow();
            delete w;
        },
        Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

QStringList GaitStreamer::availablePorts()
{
    QStringList names;
    for (const QSerialPortInfo& p : QSerialPortInfo::availablePorts())
        names << p.systemLocation();
    return names;
}

void GaitStreamer::connectPort(const LinkSettings& settings)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, settings] { w->openPort(settings); }, Qt::QueuedConnection);
}

bool GaitStreamer::isMoving() const
{
    const LinkState s = state();
    return s == LinkState::Reading || s == LinkState::RampingIn || s == LinkState::Playing || s == LinkState::Paused ||
           s == LinkState::RampingOut || s == LinkState::Live;
}

void GaitStreamer::disconnectPort()
{
    QMetaObject::invokeMethod(m_worker, &StreamWorker::closePort, Qt::QueuedConnection);
}

void GaitStreamer::play(const LinkTrack& track, const PlayOptions& options)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, track, options] { w->play(track, options); }, Qt::QueuedConnection);
}

void GaitStreamer::pause() { QMetaObject::invokeMethod(m_worker, &StreamWorker::pause, Qt::QueuedConnection); }

void GaitStreamer::resume() { QMetaObject::invokeMethod(m_worker, &StreamWorker::resume, Qt::QueuedConnection); }

void GaitStreamer::stop() { QMetaObject::invokeMethod(m_worker, &StreamWorker::stop, Qt::QueuedConnection); }

void GaitStreamer::emergencyStop()
{
    QMetaObject::invokeMethod(m_worker, &StreamWorker::emergencyStop, Qt::QueuedConnection);
}

void GaitStreamer::startLive(const PlayOptions& options)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, options] { w->startLive(options); }, Qt::QueuedConnection);
}

void GaitStreamer::setLivePose(const Eigen::VectorXd& q)
{
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker, q] { w->setLiveTarget(q); }, Qt::QueuedConnection);
}

void GaitStreamer::stopLive() { QMetaObject::invokeMethod(m_worker, &StreamWorker::stopLive, Qt::QueuedConnection); }

void GaitStreamer::capture() { QMetaObject::invokeMethod(m_worker, &StreamWorker::capture, Qt::QueuedConnection); }

}  // namespace gs
