#pragma once
// One lane of background work on its own small thread pool, so that a long job in one lane (a physics run, a
// tuning run) never delays another lane's jobs (a drag's solves).
//
// Starting a job supersedes the lane's older job: it is asked to stop through its std::stop_token and whatever it
// still reports is dropped, never delivered late, so a newer drag always wins over the solve in flight. cancel()
// does the same without a new job: the result in flight is discarded. stop() is the other way to end a job: it
// asks it to stop and still delivers what it had (the Cancel button, which wants the partial best). Reports arrive
// as signals on the thread the lane lives in (the GUI thread), tagged with a JobTicket: the job's id and the
// Revision it was computed from, which the owner checks against its own before it accepts anything (revision.h).
// Needs no QtGui: the CLI, tests and the designer share it.
//
// Adding a lane (the solve, walk, physics and tuning lanes of core/jobs are made this way):
//   1. A subclass with a start(Revision from, <inputs by value>) that returns `launch(from, work)`. `work(ticket,
//      stop)` runs on the lane's pool: it passes `stop` to the core's long call, reports progress with
//      post(ticket, [..]{ Q_EMIT progress(ticket, ...); }) and its result, once, with
//      finish(ticket, [..]{ Q_EMIT finished(ticket, result); }). Signals take `const gs::JobTicket&` first.
//   2. In the owner: connect finished/progress, and in the slot drop the report unless
//      `ticket.from.<the counter it depends on>` equals the owner's current counter (a tuning run depends on
//      `project`, a walk on `walk`, a solve on `ikModel`); when that input changes, advance the counter and
//      cancel() the lane. Wire the UI's Cancel button to stop() if the partial result is worth showing.
//   3. A test holds a job in flight with setResultGate() (a StepGate the job waits at before it delivers its
//      result), changes the input, releases the gate and checks the old result is not shown.

#include "jobs/revision.h"
#include "jobs/stepgate.h"

#include <QFuture>
#include <QList>
#include <QObject>
#include <QThreadPool>

#include <functional>
#include <memory>
#include <mutex>
#include <stop_token>

namespace gs {

class JobLane : public QObject {
    Q_OBJECT
public:
    /// `threads`: the lane's pool. Two by default, so that a superseded job winding down (within one solver
    /// iteration, one simulated frame) never holds up the job that superseded it.
    explicit JobLane(QObject* parent = nullptr, int threads = 2);
    /// Discards every job still running and waits for them (they stop within one solver iteration).
    ~JobLane() override;

    /// The id of the newest job (0 before the first); only its reports are delivered.
    quint64 currentId() const { return m_current; }
    /// Whether any job (current, superseded or discarded) is still running on the pool.
    bool busy() const;
    /// Whether the current job has yet to deliver its result (false once delivered, cancelled or superseded).
    bool pending() const { return m_pending; }
    /// Discards the current job: it is asked to stop and nothing it reports is delivered (its id is no longer
    /// current). Nothing is pending afterwards.
    void cancel();
    /// Stops and delivers: the current job is asked to stop and still delivers its (partial) result.
    void stop();
    /// Waits until no job runs (for tests and shutdown; never called on a GUI path).
    void waitForIdle();
    /// For tests: from now on every job, once it has computed its result and before it delivers it, waits at
    /// `gate` (one step per job, or the gate set free), whether it was superseded, cancelled or stopped meanwhile
    /// or not; so a test can change the inputs while a job is in flight. Null: no gate. The lane's destructor sets
    /// every gate it was given free.
    void setResultGate(std::shared_ptr<StepGate> gate);
    /// The lane's thread pool (its size is the most jobs that run at once in this lane).
    QThreadPool* pool() { return &m_pool; }

protected:
    /// Supersedes the current job and runs `work` on the lane's pool with the new job's ticket and stop token.
    JobTicket launch(const Revision& from, std::function<void(const JobTicket& ticket, std::stop_token stop)> work);
    /// From any thread: runs `deliver` on the lane's thread, unless the ticket's job is no longer current by then.
    void post(const JobTicket& ticket, std::function<void()> deliver);
    /// As post(), for the job's final report (its result): passes the result gate first, and ends pending().
    void finish(const JobTicket& ticket, std::function<void()> deliver);

private:
    QThreadPool m_pool;
    quint64 m_next = 0;
    quint64 m_current = 0;
    bool m_pending = false;
    std::stop_source m_stop;
    std::mutex m_gateMutex;  ///< m_gate is read by the workers
    std::shared_ptr<StepGate> m_gate;
    QList<QFuture<void>> m_running;
    QList<std::shared_ptr<StepGate>> m_gates;  ///< every gate a job may wait at: set free on destruction
};

}  // namespace gs
