#pragma once
// Whole-file reads and atomic writes, with messages that name the file. Shared by every file format.
//
// Reads refuse what is not a regular file (a directory, a device such as /dev/zero, a FIFO, a socket) before
// reading a byte, and stop at kMaxFileBytes counted as they arrive (a size the system reports is never trusted).
// Writes go through QSaveFile: every write is checked, and a short or failed write cancels the commit, so the
// previous file is untouched and no temporary file is left behind. A target that exists and is not a regular file
// (a device node, a FIFO, a directory) is refused, never replaced.

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <vector>

namespace gs {

/// The largest file a reader takes: 512 MiB. The largest gait (kMaxGaitFrames, 200000 frames) is about 275 MB in
/// JSON (1.4 kB a frame), so every gait the programs write reads back (tst_gaitfile checks the margin).
inline constexpr qint64 kMaxFileBytes = qint64(512) << 20;

/// Empty on success (then `data` holds the file), otherwise "path: cannot read: reason". Paths starting with ":/"
/// are Qt resources.
QString readWholeFile(const QString& path, QByteArray& data, qint64 limit = kMaxFileBytes);

/// One output of a command: where it goes and what it holds.
struct OutputFile {
    QString path;
    QByteArray data;
};

/// Writes through QSaveFile: on any failure the previous file is untouched. Empty on success, otherwise
/// "path: cannot write: reason".
QString writeFileAtomically(const QString& path, const QByteArray& data);
/// Several files replaced together: every file is opened and written in full to its temporary first, and only when
/// all of them succeeded are they committed (in order). On a failure nothing is replaced. (A commit is a rename: if
/// one fails after another succeeded, the message says which files were replaced.)
QString writeFilesAtomically(const std::vector<OutputFile>& files);

/// The path a write to `path` really reaches: symlinks resolved (QSaveFile writes through them), made absolute,
/// the file name kept when the file does not exist yet. Two paths name the same file when these are equal.
QString resolvedPath(const QString& path);
/// Why `path` cannot be written (empty when it can be tried): it exists and is not a regular file, or its folder
/// does not exist or is not a folder. Checked before any work, so a run that would fail to write fails first.
QString outputProblem(const QString& path);
/// Empty when every output can be tried and none names an input or another output (after symlinks); otherwise
/// the first problem. `inputs` and `outputs` are (label, path) pairs, label as the user spelt it ("--out").
struct LabelledPath {
    QString label;
    QString path;
};
QString checkOutputs(const std::vector<LabelledPath>& inputs, const std::vector<LabelledPath>& outputs);

}  // namespace gs
