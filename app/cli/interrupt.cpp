#include "cli/interrupt.h"

#include "terminal/terminal.h"

#include <QTextStream>

#include <atomic>
#include <chrono>
#include <cstring>

namespace gs::cli {

namespace {
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);  // so the signal handler may store into it
extern "C" void onInterruptSigint(int) { g_interrupted.store(true); }
}  // namespace

Interrupt::Interrupt(QString hint)
    : m_hint(std::move(hint))
{
    g_interrupted = false;
    bool ok = false;
    const qint64 ms = qEnvironmentVariableIntValue("GAITSWARM_PROGRESS_MS", &ok);
    if (ok && ms >= 1)
        m_interval = ms;
    m_clock.start();
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = onInterruptSigint;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &m_previous);
    m_watcher = std::jthread([this](std::stop_token done) {
        while (!done.stop_requested()) {
            if (g_interrupted.load()) {
                m_stop.request_stop();
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    });
}

Interrupt::~Interrupt()
{
    m_watcher.request_stop();
    m_watcher.join();
    ::sigaction(SIGINT, &m_previous, nullptr);
}

bool Interrupt::interrupted() const { return g_interrupted.load(); }

void Interrupt::progress(const QString& line)
{
    const qint64 now = m_clock.elapsed();
    if (now - m_shownAt < m_interval)
        return;
    m_shownAt = now;
    QTextStream err(terminal(stderr));
    err << line << " (" << m_hint << ")\n";
    err.flush();
}

}  // namespace gs::cli
