#include "terminal/terminal.h"

#include <QByteArray>

namespace gs {

namespace {

/// "\xNN" for a C0 control or DEL, "\u00NN" for a C1 control: the escapes of base/plaintext.h.
QByteArray escaped(unsigned char b, bool c1)
{
    return (c1 ? QByteArray("\\u00") : QByteArray("\\x")) + QByteArray::number(b, 16).rightJustified(2, '0');
}

}  // namespace

TerminalDevice::TerminalDevice(FILE* file)
    : m_file(file)
{
    open(QIODevice::WriteOnly | QIODevice::Unbuffered);
}

TerminalDevice::~TerminalDevice()
{
    if (m_pendingC2)
        put(QByteArray(1, char(0xC2)));
}

void TerminalDevice::writeControl(const char* sequence) { put(QByteArray(sequence)); }

qint64 TerminalDevice::writeData(const char* data, qint64 size)
{
    QByteArray out;
    out.reserve(size);
    for (qint64 i = 0; i < size; ++i) {
        const auto b = static_cast<unsigned char>(data[i]);
        if (m_pendingC2) {
            m_pendingC2 = false;
            if (b >= 0x80 && b <= 0x9F) {  // U+0080-U+009F: C1 controls (CSI, OSC, ...)
                out += escaped(b, true);
                continue;
            }
            out += char(0xC2);
        }
        if (b == 0xC2)
            m_pendingC2 = true;
        else if (b == '\r')
            out += "\\r";
        else if ((b < 0x20 && b != '\n' && b != '\t') || b == 0x7F)
            out += escaped(b, false);
        else
            out += char(b);
    }
    put(out);
    return size;
}

void TerminalDevice::put(const QByteArray& bytes)
{
    if (!bytes.isEmpty())
        std::fwrite(bytes.constData(), 1, size_t(bytes.size()), m_file);
    std::fflush(m_file);
}

TerminalDevice* terminal(FILE* file)
{
    static TerminalDevice out(stdout), err(stderr);
    return file == stderr ? &err : &out;
}

}  // namespace gs
