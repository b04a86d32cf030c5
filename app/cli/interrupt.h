#pragma once
// Ctrl-C for long CLI work: while an Interrupt lives, SIGINT requests a stop on its stop token (a watcher thread
// polls a flag the handler sets every 20 ms, so a long single solve stops too: the swarm polls the token), and
// progress lines go to stderr at a steady interval (GAITSWARM_PROGRESS_MS, default 1000 ms; the tests use less).

#include <QElapsedTimer>
#include <QString>

#include <csignal>
#include <stop_token>
#include <thread>

namespace gs::cli {

class Interrupt {
public:
    /// `hint` ends each progress line: what Ctrl-C does ("Ctrl-C cancels, writing nothing").
    explicit Interrupt(QString hint);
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
};

}  // namespace gs::cli
