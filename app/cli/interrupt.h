#pragma once
// Ctrl-C for the CLI, the one mechanism: while an Interrupt lives, SIGINT requests a stop on its stop token and
// calls its `onInterrupt` once. The handler only sets a flag and writes a byte to a pipe (both async-signal-safe); a
// watcher thread wakes on the byte at once, so a long single solve stops too (the swarm polls the token) and the
// stream's emergency stop leaves without delay (its callback posts it to the event loop). Progress lines go to
// stderr at a steady interval (GAITSWARM_PROGRESS_MS, default 1000 ms; the tests use less).

#include <QElapsedTimer>
#include <QString>

#include <csignal>
#include <functional>
#include <stop_token>
#include <thread>

namespace gs::cli {

class Interrupt {
public:
    /// `hint` ends each progress line: what Ctrl-C does ("Ctrl-C cancels, writing nothing"). `onInterrupt`, when
    /// given, runs once on the watcher thread when Ctrl-C arrives (post to the event loop from it).
    explicit Interrupt(QString hint, std::function<void()> onInterrupt = {});
    ~Interrupt();  ///< restores the previous SIGINT handling
    Interrupt(const Interrupt&) = delete;
    Interrupt& operator=(const Interrupt&) = delete;

    std::stop_token token() const { return m_stop.get_token(); }
    /// Stops the work for another reason (a budget reached); interrupted() stays false.
    void requestStop() { m_stop.request_stop(); }
    bool interrupted() const;
    /// Prints `line` on stderr when the interval has passed since the last one (never in the first interval).
    void progress(const QString& line);
    double elapsedSeconds() const { return double(m_clock.elapsed()) / 1000.0; }

private:
    std::stop_source m_stop;
    std::jthread m_watcher;
    struct sigaction m_previous;
    QElapsedTimer m_clock;
    qint64 m_shownAt = 0, m_interval = 1000;
    QString m_hint;
    std::function<void()> m_onInterrupt;
    int m_pipe[2] = {-1, -1};  ///< the handler writes to [1], the watcher waits on [0]
};

}  // namespace gs::cli
