#pragma once
// A fake servo bus on the master side of a Pty, in its own thread: records every byte with its arrival time
// (steady_clock) and answers position reads like Dynamixels (protocol 1.0 / 2.0) or a Maestro would, from a table of
// present positions the test sets (counts or quarter-microseconds per ID / channel).

#include "link/dynamixel1.h"
#include "link/dynamixel2.h"
#include "link/linkprotocol.h"
#include "link/replysplitter.h"
#include "support/pty.h"

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <pthread.h>
#include <sched.h>
#include <thread>
#include <vector>

namespace gs::test {

class FakeServo {
public:
    using Clock = std::chrono::steady_clock;
    struct Chunk {
        Clock::time_point at;
        QByteArray bytes;
    };
    enum class Answer { Good, BadChecksum, WrongId, Silent };

    FakeServo(Pty& pty, LinkProtocol protocol)
        : m_pty(pty)
        , m_protocol(protocol)
        , m_splitter(protocol == LinkProtocol::Maestro ? LinkProtocol::Text : protocol)
    {
    }
    ~FakeServo() { stop(); }

    LinkProtocol protocol() const { return m_protocol; }

    void setPosition(int id, int value)
    {
        std::lock_guard l(m_mutex);
        m_positions[id] = value;
    }
    void setAnswer(Answer a) { m_answer = a; }
    /// The Dynamixel status's error byte (0: none; 0x80: protocol 2.0's hardware alert).
    void setErrorByte(int e) { m_errorByte = e; }
    /// Closes the master side right after the n-th reply (the controller vanishing between two reads).
    void closeAfterReplies(int n) { m_closeAfter = n; }
    /// Stops the line (Pty::stallLine) just before sending the n-th reply: the writes that reply triggers find a
    /// line that takes nothing.
    void stallBeforeReply(int n) { m_stallBefore = n; }
    void start()
    {
        m_run = true;
        m_thread = std::thread([this] {
            // Real-time where allowed (as the link thread is), so arrival times measure the wire, not this
            // thread's place in a loaded machine's run queue.
            sched_param sp{};
            sp.sched_priority = std::min(20, sched_get_priority_max(SCHED_FIFO));
            pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
            loop();
        });
    }
    void stop()
    {
        m_run = false;
        if (m_thread.joinable())
            m_thread.join();
    }
    std::vector<Chunk> chunks() const
    {
        std::lock_guard l(m_mutex);
        return m_chunks;
    }
    QByteArray all() const
    {
        QByteArray b;
        for (const Chunk& c : chunks())
            b += c.bytes;
        return b;
    }
    /// The time the first occurrence of `pattern` had fully arrived, after `from`.
    std::optional<Clock::time_point> arrival(const QByteArray& pattern, Clock::time_point from = {}) const
    {
        QByteArray acc;
        for (const Chunk& c : chunks()) {
            const qsizetype before = acc.size();
            acc += c.bytes;
            const qsizetype at = acc.indexOf(pattern, std::max<qsizetype>(0, before - pattern.size()));
            if (at >= 0 && c.at >= from)
                return c.at;
        }
        return std::nullopt;
    }
    int readsAnswered() const { return m_reads; }

private:
    void loop()
    {
        while (m_run) {
            const QByteArray b = m_pty.read(5);
            if (b.isEmpty())
                continue;
            {
                std::lock_guard l(m_mutex);
                m_chunks.push_back({Clock::now(), b});
            }
            answer(b);
        }
    }
    void answer(const QByteArray& b)
    {
        if (m_protocol == LinkProtocol::Maestro) {
            m_maestro += b;
            // 0x90 ch -> two bytes; other commands are skipped by their length (0x84: 4, 0x9F: 3 + 2n).
            while (!m_maestro.isEmpty()) {
                const quint8 c = quint8(m_maestro[0]);
                qsizetype len = c == 0x90   ? 2
                                : c == 0x84 ? 4
                                : c == 0x9F ? (m_maestro.size() >= 2 ? 3 + 2 * quint8(m_maestro[1]) : 9999)
                                            : 1;
                if (m_maestro.size() < len)
                    return;
                if (c == 0x90)
                    reply(quint8(m_maestro[1]), {});
                m_maestro.remove(0, len);
            }
            return;
        }
        if (m_protocol != LinkProtocol::Dxl1 && m_protocol != LinkProtocol::Dxl2)
            return;
        m_splitter.feed(b);
        while (auto p = m_splitter.next()) {
            if (m_protocol == LinkProtocol::Dxl1 && quint8((*p)[4]) == dxl1::kRead)
                reply(quint8((*p)[2]), *p);
            if (m_protocol == LinkProtocol::Dxl2 && quint8((*p)[7]) == dxl2::kRead)
                reply(quint8((*p)[4]), *p);
        }
    }
    void reply(int id, const QByteArray&)
    {
        int value = 0;
        {
            std::lock_guard l(m_mutex);
            if (!m_positions.count(id))
                return;  // no such servo on the bus: silence
            value = m_positions[id];
        }
        if (m_answer == Answer::Silent)
            return;
        const int replyId = m_answer == Answer::WrongId ? id + 100 : id;
        QByteArray out;
        if (m_protocol == LinkProtocol::Maestro) {
            out.append(char(value & 0xFF)).append(char((value >> 8) & 0xFF));
        } else if (m_protocol == LinkProtocol::Dxl1) {
            // FF FF ID LEN=4 ERR=0 lo hi checksum
            out.append('\xFF').append('\xFF').append(char(replyId)).append(char(4)).append(char(m_errorByte.load()));
            out.append(char(value & 0xFF)).append(char((value >> 8) & 0xFF));
            out.append(char(dxl1::checksum(QByteArrayView(out).sliced(2))));
        } else {
            const char p[5] = {char(m_errorByte.load()), char(value & 0xFF), char((value >> 8) & 0xFF),
                               char((value >> 16) & 0xFF), char((value >> 24) & 0xFF)};
            dxl2::appendInstruction(out, quint8(replyId), dxl2::kStatus, QByteArrayView(p, 5));
        }
        if (m_answer == Answer::BadChecksum)
            out[out.size() - 1] = char(out[out.size() - 1] ^ 0x5A);
        if (m_stallBefore > 0 && m_reads + 1 == m_stallBefore)
            m_pty.stallLine(true);
        ++m_reads;
        m_pty.write(out);
        if (m_closeAfter > 0 && m_reads == m_closeAfter)
            m_pty.closeMaster();
    }

    Pty& m_pty;
    LinkProtocol m_protocol;
    ReplySplitter m_splitter;
    QByteArray m_maestro;
    std::atomic<bool> m_run{false};
    std::atomic<Answer> m_answer{Answer::Good};
    std::atomic<int> m_reads{0};
    std::atomic<int> m_errorByte{0};
    std::atomic<int> m_closeAfter{0};
    std::atomic<int> m_stallBefore{0};
    std::thread m_thread;
    mutable std::mutex m_mutex;
    std::vector<Chunk> m_chunks;
    std::map<int, int> m_positions;
};

}  // namespace gs::test
