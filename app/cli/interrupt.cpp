#include "cli/interrupt.h"

#include "terminal/terminal.h"

#include <QTextStream>

#include <atomic>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

namespace gs::cli {

namespace {
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_wakeFd{-1};  ///< the live Interrupt's pipe, written by the handler
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);  // for the handler
extern "C" void onInterruptSigint(int)
{
    g_interrupted.store(true);
    const char c = 1;
    if (const int fd = g_wakeFd.load(); fd >= 0) [[maybe_unused]]
        const ssize_t n = ::write(fd, &c, 1);
}
}  // namespace

Interrupt::Interrupt(QString hint, std::function<void()> onInterrupt)
    : m_hint(std::move(hint))
    , m_onInterrupt(std::move(onInterrupt))
{
    g_interrupted = false;
    bool ok = false;
    const qint64 ms = qEnvironmentVariableIntValue("GAITSWARM_PROGRESS_MS", &ok);
    if (ok && ms >= 1)
        m_interval = ms;
    m_clock.start();
    if (::pipe2(m_pipe, O_CLOEXEC | O_NONBLOCK) == 0)
        g_wakeFd = m_pipe[1];
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = onInterruptSigint;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &m_previous);
    m_watcher = std::jthread([this](std::stop_token done) {
        pollfd wake{m_pipe[0], POLLIN, 0};
        while (!done.stop_requested()) {
            // Woken by the handler's byte at once; the timeout only lets the destructor's stop request through.
            [[maybe_unused]] const int ready = ::poll(&wake, m_pipe[0] >= 0 ? 1 : 0, 20);
            if (g_interrupted.load()) {
                m_stop.request_stop();
                if (m_onInterrupt)
                    m_onInterrupt();
                return;
            }
        }
    });
}

Interrupt::~Interrupt()
{
    m_watcher.request_stop();
    m_watcher.join();
    ::sigaction(SIGINT, &m_previous, nullptr);
    g_wakeFd = -1;
    for (const int fd : m_pipe)
        if (fd >= 0)
            ::close(fd);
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
