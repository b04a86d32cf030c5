#include "export/maestroscript.h"

#include "export/cheader.h"

#include <map>

namespace gs {

namespace {

constexpr int kCommandBytes = 1, kCallBytes = 1, kJumpBytes = 3;

class Writer {
public:
    explicit Writer(const ExportPlan& p)
        : m_plan(p)
    {
    }

    /// Lines for `rows`' rows `picked`, started at `startUs` (relative to the block's start), each until the next.
    void block(const ValueRows& rows, const std::vector<int>& picked, const std::vector<long long>& startUs,
               long long endUs, const char* indent)
    {
        for (size_t k = 0; k < picked.size(); ++k) {
            const long long next = k + 1 < picked.size() ? startUs[k + 1] : endUs;
            const int delay = int((next + 500) / 1000 - (startUs[k] + 500) / 1000);
            line(rows, picked[k], delay, indent);
        }
    }

    void line(const ValueRows& rows, int row, int delayMs, const char* indent)
    {
        m_body += indent;
        for (int i = 0; i < rows.width; ++i) {
            m_body += QByteArray::number(rows.at(row, i)) + ' ';
            m_bytes += maestroLiteralBytes(rows.at(row, i));
        }
        m_body += "frame_" + QByteArray::number(delayMs) + '\n';
        m_bytes += kCallBytes;
        m_delays[delayMs] = true;
    }

    void raw(const QByteArray& text, int bytes)
    {
        m_body += text;
        m_bytes += bytes;
    }

    /// The subroutines: the targets come off the stack last channel first.
    QByteArray subs()
    {
        QByteArray out;
        for (const auto& [delay, used] : m_delays) {
            out += "\nsub frame_" + QByteArray::number(delay) + "  # the targets of one frame, then " +
                   QByteArray::number(delay) + " ms\n ";
            for (int i = m_plan.servoCount() - 1; i >= 0; --i) {
                out += " " + QByteArray::number(m_plan.servoIds[size_t(i)]) + " servo";
                m_bytes += maestroLiteralBytes(m_plan.servoIds[size_t(i)]) + kCommandBytes;
            }
            out += "\n  " + QByteArray::number(delay) + " delay\n  return\n";
            m_bytes += maestroLiteralBytes(delay) + 2 * kCommandBytes;
        }
        return out;
    }

    QByteArray body() const { return m_body; }
    int bytes() const { return m_bytes; }

private:
    const ExportPlan& m_plan;
    QByteArray m_body;
    int m_bytes = 0;
    std::map<int, bool> m_delays;
};

std::vector<int> allRows(const ValueRows& r)
{
    std::vector<int> v(size_t(r.rows()));
    for (int k = 0; k < r.rows(); ++k)
        v[size_t(k)] = k;
    return v;
}

std::vector<long long> times(const std::vector<int>& rows, double periodUs)
{
    std::vector<long long> t;
    for (int k : rows)
        t.push_back((long long)(k * periodUs + 0.5));
    return t;
}

}  // namespace

int maestroLiteralBytes(int value) { return value >= 0 && value <= 255 ? 2 : 3; }

MaestroScript maestroScript(const ExportPlan& p, int every)
{
    const double period = 1e6 / p.rateHz;
    Writer w(p);
    std::vector<int> kept;
    for (int k = 0; k < p.frames.rows(); k += every)
        kept.push_back(k);
    const std::vector<int> in = allRows(p.rampIn), out = allRows(p.rampOut);

    w.raw("# ramp in: from the home pose to the first frame, at the servos' max speed\n", 0);
    w.block(p.rampIn, in, times(in, period), (long long)(in.size() * period + 0.5), "");
    const long long loopUs = (long long)(p.frames.rows() * period + 0.5);
    if (p.loops > 1) {
        w.raw("# the walk, " + QByteArray::number(p.loops) + " times\n" + QByteArray::number(p.loops) +
                  "\nbegin\n  dup while\n",
              maestroLiteralBytes(p.loops) + kCommandBytes + kJumpBytes);
        w.block(p.frames, kept, times(kept, period), loopUs, "  ");
        w.raw("  1 minus\nrepeat\ndrop\n", maestroLiteralBytes(1) + kCommandBytes + kJumpBytes + kCommandBytes);
    } else {
        w.raw("# the walk\n", 0);
        w.block(p.frames, kept, times(kept, period), loopUs, "");
    }
    w.raw("# ramp out: to the exit pose\n", 0);
    w.block(p.rampOut, out, times(out, period), (long long)(out.size() * period + 0.5), "");
    w.raw("quit\n", kCommandBytes);

    const QByteArray subs = w.subs();
    MaestroScript s;
    s.bytes = w.bytes();
    s.keptFrames = int(kept.size());
    s.text += exportProvenance(p, "maestro-script", "# ", maestroComment);
    s.text += "# compiled size: " + QByteArray::number(s.bytes) +
              " bytes of script memory (counted as Pololu's Maestro user's guide, 6.c, counts)\n";
    if (every > 1)
        s.text += "# --every " + QByteArray::number(every) + ": " + QByteArray::number(s.keptFrames) + " of " +
                  QByteArray::number(p.frames.rows()) + " frames kept, each held " + QByteArray::number(every) +
                  " frame periods: the walk lasts as long, its poses coarser\n";
    s.text += "# Targets in quarter-microseconds (6000 = 1500 us); channel speed and acceleration 0 (unlimited) in "
              "the\n# Control Center, as the link assumes. Run it first with the robot held (docs/export.md).\n\n";
    s.text += w.body() + subs;
    return s;
}

}  // namespace gs
