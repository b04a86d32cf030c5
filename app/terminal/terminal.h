#pragma once
// The CLI's standard output and error, for QTextStream: text passes byte for byte, except the bytes a terminal
// would act on (C0 controls other than line feed and tab, DEL, and the C1 controls U+0080-U+009F as UTF-8), which
// are written as escapes (\r, \x1b, \u009b). So no name, path or value from input can move the cursor, recolour the
// screen or retitle the window, whichever message quotes it; JSON output (which escapes control characters itself)
// passes unchanged. The CLI's own progress line ("\r", "erase to the end of the line") uses writeControl().

#include <QIODevice>

#include <cstdio>

namespace gs {

class TerminalDevice : public QIODevice {
public:
    explicit TerminalDevice(FILE* file);
    ~TerminalDevice() override;
    /// Writes `sequence` raw: for the CLI's own control sequences only, never for text from input.
    void writeControl(const char* sequence);

protected:
    qint64 readData(char*, qint64) override { return -1; }
    qint64 writeData(const char* data, qint64 size) override;

private:
    void put(const QByteArray& bytes);
    FILE* m_file;
    bool m_pendingC2 = false;  ///< a 0xC2 lead byte whose next byte (a C1 control or not) is still to come
};

/// The device for `stdout` or `stderr` (one of each, for the process's lifetime).
TerminalDevice* terminal(FILE* file);

}  // namespace gs
