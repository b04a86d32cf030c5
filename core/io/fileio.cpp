#include "io/fileio.h"

#include "base/plaintext.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace gs {

namespace {

QString cannotRead(const QString& path, const QString& why)
{
    return QStringLiteral("%1: cannot read: %2").arg(escapeUnprintable(path), why);
}
QString cannotWrite(const QString& path, const QString& why)
{
    return QStringLiteral("%1: cannot write: %2").arg(escapeUnprintable(path), why);
}
QString errnoText(int e) { return QString::fromLocal8Bit(std::strerror(e)); }

QString notRegularText(mode_t mode)
{
    if (S_ISDIR(mode))
        return QStringLiteral("it is a folder, not a file");
    if (S_ISFIFO(mode))
        return QStringLiteral("it is a FIFO (named pipe), not a regular file");
    if (S_ISCHR(mode) || S_ISBLK(mode))
        return QStringLiteral("it is a device, not a regular file");
    if (S_ISSOCK(mode))
        return QStringLiteral("it is a socket, not a regular file");
    return QStringLiteral("it is not a regular file");
}

QString tooLarge(const QString& path, qint64 limit)
{
    return cannotRead(path, QStringLiteral("more than the %1 MiB a GaitSwarm file may hold").arg(limit >> 20));
}

QString readResource(const QString& path, QByteArray& data, qint64 limit)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return cannotRead(path, f.errorString());
    if (f.size() > limit)
        return tooLarge(path, limit);
    data = f.read(limit + 1);
    if (data.size() > limit)
        return tooLarge(path, limit);
    return QString();
}

}  // namespace

QString readWholeFile(const QString& path, QByteArray& data, qint64 limit)
{
    data.clear();
    if (path.startsWith(u':'))
        return readResource(path, data, limit);
    // O_NONBLOCK: opening a FIFO with no writer returns at once instead of waiting forever; it is refused below.
    const QByteArray native = QFile::encodeName(path);
    const int fd = ::open(native.constData(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return cannotRead(path, errnoText(errno));
    const auto closeFd = std::unique_ptr<const int, void (*)(const int*)>(&fd, [](const int* p) { ::close(*p); });
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        return cannotRead(path, errnoText(errno));
    if (!S_ISREG(st.st_mode))  // /dev/zero, /dev/urandom, a FIFO, a folder: never read
        return cannotRead(path, notRegularText(st.st_mode));
    if (st.st_size > limit)
        return tooLarge(path, limit);
    // Counted by the bytes that arrive, not by the size: a file that grows while read still stops at the limit.
    data.reserve(qsizetype(st.st_size) + 1);
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && (errno == EINTR || errno == EAGAIN))
            continue;
        if (n < 0) {
            const int e = errno;
            data.clear();
            return cannotRead(path, errnoText(e));
        }
        if (n == 0)
            break;
        if (qint64(data.size()) + n > limit) {
            data.clear();
            return tooLarge(path, limit);
        }
        data.append(buffer, qsizetype(n));
    }
    return QString();
}

QString writeFileAtomically(const QString& path, const QByteArray& data)
{
    return writeFilesAtomically({{path, data}});
}

QString writeFilesAtomically(const std::vector<OutputFile>& files)
{
    for (const OutputFile& f : files)
        if (const QString e = outputProblem(f.path); !e.isEmpty())
            return e;
    // Each QSaveFile writes a temporary beside its target; one that is destroyed uncommitted removes it.
    std::vector<std::unique_ptr<QSaveFile>> saves;
    for (const OutputFile& f : files) {
        auto s = std::make_unique<QSaveFile>(f.path);
        if (!s->open(QIODevice::WriteOnly | QIODevice::Unbuffered))
            return cannotWrite(f.path, s->errorString());
        const qint64 written = s->write(f.data);
        if (written != f.data.size() || s->error() != QFileDevice::NoError) {
            const QString why =
                s->error() != QFileDevice::NoError
                    ? s->errorString()
                    : QStringLiteral("only %1 of %2 bytes written (the disk is full or a file size limit was reached)")
                          .arg(written)
                          .arg(f.data.size());
            s->cancelWriting();
            return cannotWrite(f.path, why + QStringLiteral(" (the previous file is untouched)"));
        }
        if (!s->flush() || s->error() != QFileDevice::NoError) {
            const QString why = s->errorString();
            s->cancelWriting();
            return cannotWrite(f.path, why + QStringLiteral(" (the previous file is untouched)"));
        }
        saves.push_back(std::move(s));
    }
    QStringList replaced;
    for (size_t i = 0; i < saves.size(); ++i) {
        if (!saves[i]->commit()) {
            QString m = cannotWrite(files[i].path, saves[i]->errorString());
            if (!replaced.isEmpty())
                m += QStringLiteral(" (already replaced: %1)").arg(replaced.join(QStringLiteral(", ")));
            return m;
        }
        replaced << files[i].path;
    }
    return QString();
}

QString resolvedPath(const QString& path)
{
    QFileInfo fi(path);
    // A chain of symlinks to a file that does not exist yet: follow it by hand (canonicalFilePath() needs the file).
    for (int depth = 0; depth < 40 && fi.isSymLink() && !fi.exists(); ++depth)
        fi = QFileInfo(fi.symLinkTarget());
    if (fi.exists()) {
        const QString c = fi.canonicalFilePath();
        if (!c.isEmpty())
            return c;
    }
    const QString dir = QFileInfo(fi.absolutePath()).canonicalFilePath();
    return QDir::cleanPath((dir.isEmpty() ? fi.absolutePath() : dir) + u'/' + fi.fileName());
}

QString outputProblem(const QString& path)
{
    if (path.isEmpty())
        return QStringLiteral("an empty file name cannot be written");
    const QString target = resolvedPath(path);
    const QByteArray native = QFile::encodeName(target);
    struct stat st {};
    if (::stat(native.constData(), &st) == 0 && !S_ISREG(st.st_mode))
        return cannotWrite(path, notRegularText(st.st_mode) + QStringLiteral(" (only a regular file is replaced)"));
    const QString dir = QFileInfo(target).absolutePath();
    const QByteArray nativeDir = QFile::encodeName(dir);
    if (::stat(nativeDir.constData(), &st) != 0)
        return cannotWrite(path, QStringLiteral("the folder %1 does not exist").arg(dir));
    if (!S_ISDIR(st.st_mode))
        return cannotWrite(path, QStringLiteral("%1 is not a folder").arg(dir));
    return QString();
}

QString checkOutputs(const std::vector<LabelledPath>& inputs, const std::vector<LabelledPath>& outputs)
{
    const auto sameFile = [](const QString& a, const QString& b) {
        if (resolvedPath(a) == resolvedPath(b))
            return true;
        struct stat sa {
        }, sb{};  // hard links: the same inode under two names
        return ::stat(QFile::encodeName(a).constData(), &sa) == 0 &&
               ::stat(QFile::encodeName(b).constData(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    };
    for (size_t i = 0; i < outputs.size(); ++i) {
        const LabelledPath& o = outputs[i];
        if (const QString e = outputProblem(o.path); !e.isEmpty())
            return QStringLiteral("%1 %2").arg(o.label, e);
        for (const LabelledPath& in : inputs)
            if (sameFile(o.path, in.path))
                return QStringLiteral("%1 %2: is the same file as %3 %4 (an output never replaces an input)")
                    .arg(o.label, o.path, in.label, in.path);
        for (size_t j = 0; j < i; ++j)
            if (sameFile(o.path, outputs[j].path))
                return QStringLiteral("%1 %2: is the same file as %3 %4 (each output needs its own file)")
                    .arg(o.label, o.path, outputs[j].label, outputs[j].path);
    }
    return QString();
}

}  // namespace gs
