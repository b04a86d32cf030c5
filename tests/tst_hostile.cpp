// The programs against a hostile user and a hostile machine (issue: reliability): devices and FIFOs as inputs,
// outputs over inputs, a full disk, a file size limit, a read-only or vanished folder, SIGKILL while writing,
// Ctrl-C, and messages that must not mislead. Every case: the exit code, the reason on stderr, and every file in
// the folder byte for byte as it was, with no temporary left behind.

#include "io/gaitfile.h"
#include "support/testfiles.h"

#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace {
const QString kCli = QStringLiteral(GAITSWARM_CLI);
const QString kRender = QStringLiteral(GAITSWARM_RENDER);
const QString kDesigner = QStringLiteral(GAITSWARM_DESIGNER);
const QString kRobot = QStringLiteral(GAITSWARM_TEST_DATA "/../../resources/robots/default-biped.json");

struct Run {
    int code = -1;
    QByteArray out, err;
    qint64 ms = 0;
};

/// Runs a program with a file size limit of `fileLimitBytes` (0: none) and SIGXFSZ ignored, so a write past the
/// limit fails with EFBIG instead of killing the process: what `ulimit -f` does in a shell.
Run run(const QString& program, const QStringList& args, rlim_t fileLimitBytes = 0)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::SeparateChannels);
    if (fileLimitBytes > 0)
        p.setChildProcessModifier([fileLimitBytes] {
            ::signal(SIGXFSZ, SIG_IGN);
            const rlimit l{fileLimitBytes, fileLimitBytes};
            ::setrlimit(RLIMIT_FSIZE, &l);
        });
    QElapsedTimer t;
    t.start();
    p.start(program, args);
    if (!p.waitForFinished(30000)) {  // a hang is a failure, never a stuck suite
        p.kill();
        p.waitForFinished();
        return {-2, p.readAllStandardOutput(), p.readAllStandardError(), t.elapsed()};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError(), t.elapsed()};
}

/// Every file under `dir` (recursively; hidden ones too) with its bytes: what "untouched" is compared against.
QMap<QString, QByteArray> snapshot(const QString& dir)
{
    QMap<QString, QByteArray> files;
    QDirIterator it(dir, QDir::Files | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFileInfo fi(path);
        QByteArray data;
        if (fi.isFile() && !fi.isSymLink()) {
            QFile f(path);
            if (f.open(QIODevice::ReadOnly))
                data = f.readAll();
        } else {
            data = "(not a regular file) " + fi.symLinkTarget().toUtf8();
        }
        files.insert(QDir(dir).relativeFilePath(path), data);
    }
    return files;
}

using test::readFile;
using test::writeFile;

bool isRoot() { return ::geteuid() == 0; }

/// A tmpfs of `bytes` mounted at `dir` (root only); unmounted on destruction.
struct TmpfsMount {
    QString dir;
    bool ok = false;
    TmpfsMount(const QString& d, qint64 bytes, bool readOnly = false)
        : dir(d)
    {
        QDir().mkpath(dir);
        const QByteArray opts = "size=" + QByteArray::number(bytes);
        ok = ::mount("tmpfs", QFile::encodeName(dir).constData(), "tmpfs", readOnly ? MS_RDONLY : 0,
                     opts.constData()) == 0;
    }
    ~TmpfsMount()
    {
        if (ok)
            ::umount2(QFile::encodeName(dir).constData(), MNT_DETACH);
    }
};
}  // namespace

class TestHostile : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QByteArray m_gait, m_project, m_robot;  ///< real files the CLI wrote, used as inputs and as "previous" files

private Q_SLOTS:
    void initTestCase()
    {
        qputenv("GAITSWARM_PROGRESS_MS", "50");  // the gait command's progress lines come soon, for the tests to act on
        QVERIFY(m_dir.isValid());
        const QString g = m_dir.filePath(QStringLiteral("g.json")), p = m_dir.filePath(QStringLiteral("p.json"));
        const Run r =
            run(kCli, {QStringLiteral("gait"), QStringLiteral("--out"), g, QStringLiteral("--save-project"), p});
        QVERIFY2(r.code == 0, r.err.constData());
        m_gait = readFile(g);
        m_project = readFile(p);
        m_robot = readFile(kRobot);
        QVERIFY(!m_gait.isEmpty() && !m_project.isEmpty() && !m_robot.isEmpty());
    }

    // ---- inputs that are not files ----------------------------------------------------------------------------

    void nonRegularInputsAreRefused_data()
    {
        QTest::addColumn<QString>("program");
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString gait = QStringLiteral("gait"), out = QStringLiteral("@D@/o.csv");
        QTest::addRow("/dev/zero as --project")
            << kCli
            << QStringList{gait, QStringLiteral("--project"), QStringLiteral("/dev/zero"), QStringLiteral("--out"), out}
            << "/dev/zero: cannot read: it is a device, not a regular file";
        QTest::addRow("/dev/urandom as --robot")
            << kCli
            << QStringList{gait, QStringLiteral("--robot"), QStringLiteral("/dev/urandom"), QStringLiteral("--out"),
                           out}
            << "/dev/urandom: cannot read: it is a device";
        QTest::addRow("/dev/zero as simulate --gait")
            << kCli << QStringList{QStringLiteral("simulate"), QStringLiteral("--gait"), QStringLiteral("/dev/zero")}
            << "/dev/zero: cannot read: it is a device";
        QTest::addRow("/dev/urandom as stream --gait")
            << kCli
            << QStringList{QStringLiteral("stream"),     QStringLiteral("--gait"), QStringLiteral("/dev/urandom"),
                           QStringLiteral("--protocol"), QStringLiteral("ssc32"),  QStringLiteral("--dry-run")}
            << "/dev/urandom: cannot read: it is a device";
        QTest::addRow("/dev/zero as render --gait")
            << kRender
            << QStringList{QStringLiteral("--gait"), QStringLiteral("/dev/zero"), QStringLiteral("--out"),
                           QStringLiteral("@D@/o.png")}
            << "/dev/zero: cannot read: it is a device";
        QTest::addRow("FIFO with no writer as --project")
            << kCli
            << QStringList{gait, QStringLiteral("--project"), QStringLiteral("@D@/fifo"), QStringLiteral("--out"), out}
            << "@D@/fifo: cannot read: it is a FIFO (named pipe), not a regular file";
        QTest::addRow("FIFO with no writer as simulate --gait")
            << kCli << QStringList{QStringLiteral("simulate"), QStringLiteral("--gait"), QStringLiteral("@D@/fifo")}
            << "@D@/fifo: cannot read: it is a FIFO";
        QTest::addRow("a folder as --robot")
            << kCli << QStringList{gait, QStringLiteral("--robot"), QStringLiteral("@D@"), QStringLiteral("--out"), out}
            << "cannot read: it is a folder, not a file";
    }
    void nonRegularInputsAreRefused()
    {
        QFETCH(QString, program);
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir dir;
        QCOMPARE(::mkfifo(QFile::encodeName(dir.filePath(QStringLiteral("fifo"))).constData(), 0600), 0);
        for (QString& a : args)
            a.replace(QLatin1String("@D@"), dir.path());
        message.replace(QLatin1String("@D@"), dir.path());
        const auto before = snapshot(dir.path());
        const Run r = run(program, args);
        QVERIFY2(r.code == 2, r.err.constData());
        QVERIFY2(r.ms < 10000, "took too long: it read the device or waited on the FIFO");
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
        QCOMPARE(snapshot(dir.path()), before);
    }

    // ---- outputs that would destroy something -----------------------------------------------------------------

    void outputsNeverReplaceInputsOrDevices_data()
    {
        QTest::addColumn<QString>("program");
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString gait = QStringLiteral("gait"), sim = QStringLiteral("simulate");
        const QString o = QStringLiteral("--out"), sp = QStringLiteral("--save-project");
        QTest::addRow("gait --project p --out p")
            << kCli
            << QStringList{gait, QStringLiteral("--project"), QStringLiteral("@D@/p.json"), o,
                           QStringLiteral("@D@/p.json")}
            << "--out @D@/p.json: is the same file as --project @D@/p.json (an output never replaces an input)";
        QTest::addRow("gait --robot r --out r")
            << kCli
            << QStringList{gait, QStringLiteral("--robot"), QStringLiteral("@D@/r.json"), o,
                           QStringLiteral("@D@/r.json")}
            << "--out @D@/r.json: is the same file as --robot @D@/r.json";
        QTest::addRow("gait --out through a symlink to --project")
            << kCli
            << QStringList{gait, QStringLiteral("--project"), QStringLiteral("@D@/p.json"), o,
                           QStringLiteral("@D@/to-p.json")}
            << "--out @D@/to-p.json: is the same file as --project @D@/p.json";
        QTest::addRow("gait --out a hard link of --project")
            << kCli
            << QStringList{gait, QStringLiteral("--project"), QStringLiteral("@D@/p.json"), o,
                           QStringLiteral("@D@/hard.json")}
            << "--out @D@/hard.json: is the same file as --project @D@/p.json";
        QTest::addRow("gait --save-project a symlink to --out")
            << kCli << QStringList{gait, o, QStringLiteral("@D@/g.json"), sp, QStringLiteral("@D@/to-g.json")}
            << "--save-project @D@/to-g.json: is the same file as --out @D@/g.json (each output needs its own file)";
        QTest::addRow("gait --save-project the quality file")
            << kCli << QStringList{gait, o, QStringLiteral("@D@/w.csv"), sp, QStringLiteral("@D@/w.csv.quality.json")}
            << "--save-project @D@/w.csv.quality.json: is the same file as --out's quality file";
        QTest::addRow("gait --out a device node") << kCli << QStringList{gait, o, QStringLiteral("@D@/null.json")}
                                                  << "--out @D@/null.json: cannot write: it is a device, not a regular "
                                                     "file (only a regular file is replaced)";
        QTest::addRow("gait --out a FIFO") << kCli << QStringList{gait, o, QStringLiteral("@D@/fifo.csv")}
                                           << "--out @D@/fifo.csv: cannot write: it is a FIFO";
        QTest::addRow("gait --out a folder") << kCli << QStringList{gait, o, QStringLiteral("@D@/folder.json")}
                                             << "--out @D@/folder.json: cannot write: it is a folder";
        QTest::addRow("gait --save-project fine, --out in a missing folder: nothing written")
            << kCli << QStringList{gait, sp, QStringLiteral("@D@/new.json"), o, QStringLiteral("@D@/missing/o.csv")}
            << "--out @D@/missing/o.csv: cannot write: the folder @D@/missing does not exist";
        QTest::addRow("gait --out fine, --save-project in a missing folder: nothing written")
            << kCli << QStringList{gait, o, QStringLiteral("@D@/new.json"), sp, QStringLiteral("@D@/missing/p.json")}
            << "--save-project @D@/missing/p.json: cannot write: the folder @D@/missing does not exist";
        QTest::addRow("render --gait g --out g")
            << kRender
            << QStringList{QStringLiteral("--gait"), QStringLiteral("@D@/g.json"), o, QStringLiteral("@D@/g.json")}
            << "--out @D@/g.json: is the same file as --gait @D@/g.json";
        QTest::addRow("render --out a device node")
            << kRender << QStringList{o, QStringLiteral("@D@/null.json")} << "it is a device, not a regular file";
        QTest::addRow("simulate --gait g --out g")
            << kCli
            << QStringList{sim, QStringLiteral("--gait"), QStringLiteral("@D@/g.json"), o, QStringLiteral("@D@/g.json")}
            << "--out @D@/g.json: is the same file as --gait @D@/g.json";
        QTest::addRow("simulate --out through a symlink to --gait")
            << kCli
            << QStringList{sim, QStringLiteral("--gait"), QStringLiteral("@D@/g.json"), o,
                           QStringLiteral("@D@/to-g.json")}
            << "--out @D@/to-g.json: is the same file as --gait @D@/g.json";
        QTest::addRow("simulate --out over --robot") << kCli << QStringList{sim,
                                                                            QStringLiteral("--gait"),
                                                                            QStringLiteral("@D@/g.json"),
                                                                            QStringLiteral("--robot"),
                                                                            QStringLiteral("@D@/r.json"),
                                                                            o,
                                                                            QStringLiteral("@D@/r.json")}
                                                     << "--out @D@/r.json: is the same file as --robot @D@/r.json";
    }
    void outputsNeverReplaceInputsOrDevices()
    {
        QFETCH(QString, program);
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString d = dir.path();
        writeFile(d + QStringLiteral("/p.json"), m_project);
        writeFile(d + QStringLiteral("/r.json"), m_robot);
        writeFile(d + QStringLiteral("/g.json"), m_gait);
        QVERIFY(QFile::link(d + QStringLiteral("/p.json"), d + QStringLiteral("/to-p.json")));
        QVERIFY(QFile::link(d + QStringLiteral("/g.json"), d + QStringLiteral("/to-g.json")));
        QCOMPARE(::link(QFile::encodeName(d + QStringLiteral("/p.json")).constData(),
                        QFile::encodeName(d + QStringLiteral("/hard.json")).constData()),
                 0);
        QCOMPARE(::mkfifo(QFile::encodeName(d + QStringLiteral("/fifo.csv")).constData(), 0600), 0);
        QVERIFY(QDir(d).mkdir(QStringLiteral("folder.json")));
        if (QTest::currentDataTag() && QByteArray(QTest::currentDataTag()).contains("device")) {
            if (::mknod(QFile::encodeName(d + QStringLiteral("/null.json")).constData(), S_IFCHR | 0666,
                        makedev(1, 3)) != 0)
                QSKIP("mknod needs root: no device node to write over");
        }
        for (QString& a : args)
            a.replace(QLatin1String("@D@"), d);
        message.replace(QLatin1String("@D@"), d);
        const auto before = snapshot(d);
        const Run r = run(program, args);
        QVERIFY2(r.code == 2, r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
        QVERIFY2(r.out.isEmpty(), r.out.constData());
        QCOMPARE(snapshot(d), before);  // nothing replaced, nothing new, no temporary
    }

    /// stream's only output is its port: a gait or robot file given as the port is never written (a regular file
    /// is not a terminal; the port fails to open and the file is as it was).
    void aFileGivenAsThePortIsNeverWritten()
    {
        QTemporaryDir dir;
        const QString g = dir.filePath(QStringLiteral("g.json"));
        writeFile(g, m_gait);
        const auto before = snapshot(dir.path());
        const Run r = run(kCli, {QStringLiteral("stream"), QStringLiteral("--gait"), g, QStringLiteral("--port"), g,
                                 QStringLiteral("--protocol"), QStringLiteral("dxl1")});
        QVERIFY2(r.code == 1 || r.code == 2, r.err.constData());
        QVERIFY2(r.err.contains("cannot open"), r.err.constData());
        QCOMPARE(snapshot(dir.path()), before);
    }

    // ---- a machine that fails part-way ----------------------------------------------------------------------

    /// Every writer under a file size limit smaller than its output: exit 2, why, the previous file as it was and
    /// no temporary left. (The limit is what `ulimit -f` sets, SIGXFSZ ignored so the write itself fails.)
    void fileSizeLimitLeavesThePreviousFile_data()
    {
        QTest::addColumn<QString>("program");
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("target");
        QTest::addColumn<int>("limit");
        const QString o = QStringLiteral("--out");
        QTest::addRow("gait CSV") << kCli << QStringList{QStringLiteral("gait"), o, QStringLiteral("@D@/w.csv")}
                                  << "w.csv" << 20000;
        QTest::addRow("gait JSON") << kCli << QStringList{QStringLiteral("gait"), o, QStringLiteral("@D@/w.json")}
                                   << "w.json" << 20000;
        QTest::addRow("PNG") << kRender << QStringList{o, QStringLiteral("@D@/w.png")} << "w.png" << 4000;
        // The designer's screenshot said "cannot write: Unknown error" (libpng's) where the others give the system's.
        QTest::addRow("designer screenshot")
            << kDesigner << QStringList{QStringLiteral("--screenshot"), QStringLiteral("@D@/w.png")} << "w.png" << 4000;
        QTest::addRow("simulation CSV") << kCli
                                        << QStringList{QStringLiteral("simulate"), QStringLiteral("--gait"),
                                                       QStringLiteral("@D@/g.json"), o, QStringLiteral("@D@/s.csv")}
                                        << "s.csv" << 4000;
        QTest::addRow("simulation JSON") << kCli
                                         << QStringList{QStringLiteral("simulate"), QStringLiteral("--gait"),
                                                        QStringLiteral("@D@/g.json"), o, QStringLiteral("@D@/s.json")}
                                         << "s.json" << 4000;
    }
    void fileSizeLimitLeavesThePreviousFile()
    {
        QFETCH(QString, program);
        QFETCH(QStringList, args);
        QFETCH(QString, target);
        QFETCH(int, limit);
        QTemporaryDir dir;
        const QString d = dir.path();
        writeFile(d + QStringLiteral("/g.json"), m_gait);
        for (QString& a : args)
            a.replace(QLatin1String("@D@"), d);
        // The previous files: what a first successful run wrote, then marked so a replacement would show.
        Run first = run(program, args);
        QVERIFY2(first.code == 0 || first.code == 1, first.err.constData());
        for (const QString& name : QDir(d).entryList(QDir::Files)) {
            if (name == QLatin1String("g.json"))
                continue;
            QByteArray old = readFile(d + u'/' + name);
            QVERIFY(old.size() > 0);
            writeFile(d + u'/' + name, old + "\n");  // still bigger than the limit; distinguishable
        }
        const auto before = snapshot(d);
        QVERIFY(QFileInfo(d + u'/' + target).size() > limit);
        const Run r = run(program, args, rlim_t(limit));
        QVERIFY2(r.code == 2, r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("cannot write")), r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("file size limit")) ||
                     QString::fromUtf8(r.err).contains(QStringLiteral("File too large")),
                 r.err.constData());
        QCOMPARE(snapshot(d), before);
    }

    /// A full disk (a small tmpfs, root only): the gait CSV fits, its quality file does not; and a JSON that does
    /// not fit at all. Nothing replaced, nothing left.
    void fullDiskLeavesThePreviousFiles_data()
    {
        QTest::addColumn<QString>("out");
        QTest::addRow("gait CSV fits, its quality file does not") << "w.csv";
        QTest::addRow("gait JSON does not fit") << "w.json";
        QTest::addRow("simulation JSON does not fit") << "s.json";
    }
    void fullDiskLeavesThePreviousFiles()
    {
        QFETCH(QString, out);
        if (!isRoot())
            QSKIP("mounting a small tmpfs needs root");
        QTemporaryDir scratch;
        const QString src = scratch.path();
        writeFile(src + QStringLiteral("/g.json"), m_gait);
        const bool sim = out.startsWith(u's');
        const QStringList args = sim ? QStringList{QStringLiteral("simulate"), QStringLiteral("--gait"),
                                                   src + QStringLiteral("/g.json"), QStringLiteral("--out")}
                                     : QStringList{QStringLiteral("gait"), QStringLiteral("--out")};
        // Sizes of what the run writes, measured on a roomy disk, in tmpfs pages.
        const Run sized = run(kCli, args + QStringList{src + u'/' + out});
        QVERIFY2(sized.code == 0 || sized.code == 1, sized.err.constData());
        const auto pages = [](qint64 b) { return (b + 4095) / 4096 * 4096; };
        const qint64 main = pages(QFileInfo(src + u'/' + out).size());
        const QString qualityName = out + QStringLiteral(".quality.json");
        const qint64 quality = pages(QFileInfo(src + u'/' + qualityName).size());
        // The disk holds the previous files; then a CSV's new main file fits exactly and its quality file does
        // not, while a JSON file gets half of its size.
        const qint64 size = out.endsWith(QLatin1String(".csv")) ? 2 * main + quality : main + main / 2;
        TmpfsMount m(scratch.filePath(QStringLiteral("disk")), std::max<qint64>(size, 4096));
        if (!m.ok)
            QSKIP("tmpfs cannot be mounted here");
        const QString d = m.dir;
        QVERIFY(QFile::copy(src + u'/' + out, d + u'/' + out));
        if (QFileInfo::exists(src + u'/' + qualityName))
            QVERIFY(QFile::copy(src + u'/' + qualityName, d + u'/' + qualityName));
        const auto before = snapshot(d);
        const Run r = run(kCli, args + QStringList{d + u'/' + out});
        QVERIFY2(r.code == 2, (r.out + r.err).constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("cannot write")), r.err.constData());
        QCOMPARE(snapshot(d), before);
    }

    /// A read-only folder (a read-only tmpfs, root only; permission bits do not stop root) for the project while
    /// the gait's folder is fine: nothing written anywhere.
    void readOnlyFolderWritesNothing_data()
    {
        QTest::addColumn<bool>("projectReadOnly");
        QTest::addRow("project's folder read-only") << true;
        QTest::addRow("gait's folder read-only") << false;
    }
    void readOnlyFolderWritesNothing()
    {
        QFETCH(bool, projectReadOnly);
        if (!isRoot())
            QSKIP("mounting a read-only tmpfs needs root");
        QTemporaryDir dir;
        TmpfsMount ro(dir.filePath(QStringLiteral("ro")), 1 << 20, true);
        if (!ro.ok)
            QSKIP("tmpfs cannot be mounted here");
        const QString rw = dir.path();
        const QString project = (projectReadOnly ? ro.dir : rw) + QStringLiteral("/p.json");
        const QString gait = (projectReadOnly ? rw : ro.dir) + QStringLiteral("/w.csv");
        const auto before = snapshot(rw);
        const Run r = run(
            kCli, {QStringLiteral("gait"), QStringLiteral("--out"), gait, QStringLiteral("--save-project"), project});
        QVERIFY2(r.code == 2, r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("cannot write")), r.err.constData());
        QCOMPARE(snapshot(rw), before);
    }

    /// The output folder removed while the walk is generated (after the up-front checks): exit 2, nothing left.
    void vanishedFolderWritesNothing()
    {
        QTemporaryDir dir;
        const QString sub = dir.filePath(QStringLiteral("out"));
        QVERIFY(QDir().mkpath(sub));
        QProcess p;
        p.start(kCli, {QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("200"),
                       QStringLiteral("--out"), sub + QStringLiteral("/w.json"), QStringLiteral("--save-project"),
                       dir.filePath(QStringLiteral("p.json"))});
        QVERIFY(p.waitForStarted());
        QByteArray err;  // the first progress line: the up-front checks are behind it
        QTRY_VERIFY_WITH_TIMEOUT(
            (err += p.readAllStandardError()).contains("gait: frame") || p.state() != QProcess::Running, 20000);
        QVERIFY2(p.state() == QProcess::Running, "finished before the folder could be removed");
        QVERIFY(QDir(sub).removeRecursively());
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
    }

    /// SIGKILL while a large gait is being written (caught by watching the process's open files for one in the
    /// target's folder) and at the moment it ends: the target is always the previous file or a complete new one
    /// that reads back, never a cut-off file, and no temporary lingers (QSaveFile writes an unnamed O_TMPFILE).
    void killedWhileWritingNeverTruncates()
    {
        QTemporaryDir dir;
        const QString target = dir.filePath(QStringLiteral("big.json"));
        const QStringList args{QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("30"),
                               QStringLiteral("--out"), target};
        Run first = run(kCli, args);
        QVERIFY2(first.code == 0 || first.code == 1, first.err.constData());
        const QByteArray old = readFile(target) + "\n";  // marked: a replacement would show
        QVERIFY(old.size() > 3000000);
        int duringWrite = 0, replaced = 0;
        for (int k = 0; k < 4; ++k) {
            writeFile(target, old);
            QProcess p;
            p.start(kCli, args);
            QVERIFY(p.waitForStarted());
            const QString fds = QStringLiteral("/proc/%1/fd").arg(p.processId());
            bool caught = false;
            QElapsedTimer t;
            t.start();
            while (!caught && t.elapsed() < 30000 && p.state() == QProcess::Running) {
                for (const QFileInfo& fd :
                     QDir(fds).entryInfoList(QDir::AllEntries | QDir::System | QDir::NoDotAndDotDot))
                    if (fd.symLinkTarget().startsWith(dir.path() + u'/'))
                        caught = true;  // a file open for writing in the target's folder: the write is under way
            }
            ::kill(pid_t(p.processId()), SIGKILL);
            p.waitForFinished();
            duringWrite += caught;
            const QByteArray now = readFile(target);
            if (now != old) {
                const gs::GaitLoad l = gs::parseGaitJson(now, target);
                QVERIFY2(l.gait, qPrintable(QStringLiteral("kill %1: a damaged file under the target name: %2")
                                                .arg(k)
                                                .arg(l.error.left(300))));
                ++replaced;
            }
            QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
                     QStringList{QStringLiteral("big.json")});
        }
        qInfo("4 kills: %d while the file was open for writing, %d after it was replaced", duringWrite, replaced);
        QVERIFY2(duringWrite > 0, "no kill landed while the file was being written: the test proved nothing");
    }

    /// Ctrl-C during a long walk: exit 1, "interrupted", nothing written, the previous file as it was.
    void ctrlCWritesNothing()
    {
        QTemporaryDir dir;
        writeFile(dir.filePath(QStringLiteral("w.csv")), "previous\n");
        const auto before = snapshot(dir.path());
        QProcess p;
        p.start(kCli, {QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("200"),
                       QStringLiteral("--out"), dir.filePath(QStringLiteral("w.csv")), QStringLiteral("--save-project"),
                       dir.filePath(QStringLiteral("p.json"))});
        QVERIFY(p.waitForStarted());
        QByteArray err;
        QTRY_VERIFY_WITH_TIMEOUT((err += p.readAllStandardError()).contains("gait: frame"), 20000);  // progress shown
        QVERIFY(err.contains("Ctrl-C cancels"));
        ::kill(pid_t(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(10000));
        err += p.readAllStandardError();
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(err.contains("interrupted (Ctrl-C)") && err.contains("nothing written"), err.constData());
        QCOMPARE(snapshot(dir.path()), before);
    }

    /// A solve at the bounds (minutes of work) shows progress and stops on Ctrl-C with the best so far, flagged.
    /// The goals conflict (the swing foot near the floor, the COM 0.3 m ahead of the stance ankle) but nothing
    /// proves them out of reach up front, so the swarm searches its whole budget (a target 5 m away would be proven
    /// unreachable and stop at once).
    void ctrlCStopsALongSolve()
    {
        QProcess p;
        p.start(kCli, {QStringLiteral("solve"), QStringLiteral("--target"), QStringLiteral("0.05,0.02"),
                       QStringLiteral("--com"), QStringLiteral("0.3,0.1"), QStringLiteral("--particles"),
                       QStringLiteral("1000"), QStringLiteral("--iterations"), QStringLiteral("100000"),
                       QStringLiteral("--stall"), QStringLiteral("0")});
        QVERIFY(p.waitForStarted());
        QByteArray err;
        QTRY_VERIFY_WITH_TIMEOUT((err += p.readAllStandardError()).contains("solve: iteration"), 20000);
        ::kill(pid_t(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(p.exitCode(), 1);
        const QByteArray out = p.readAllStandardOutput();
        QVERIFY2(out.contains("status      cancelled") && out.contains("residual"), out.constData());
    }

    /// A walk whose settings make it endless stops at the walk's evaluation bound, says so and writes nothing
    /// (the bound lowered through GAITSWARM_WALK_EVALUATIONS so the test takes a second, not half an hour).
    void aWalkOverItsEvaluationBoundWritesNothing()
    {
        QTemporaryDir dir;
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("GAITSWARM_WALK_EVALUATIONS"), QStringLiteral("2000000"));
        p.setProcessEnvironment(env);
        p.start(kCli, {QStringLiteral("gait"), QStringLiteral("--particles"), QStringLiteral("100"),
                       QStringLiteral("--iterations"), QStringLiteral("2000"), QStringLiteral("--stall"),
                       QStringLiteral("0"), QStringLiteral("--tolerance"), QStringLiteral("1e-12"),
                       QStringLiteral("--no-refine"), QStringLiteral("--out"), dir.filePath(QStringLiteral("w.json"))});
        QVERIFY(p.waitForFinished(120000));
        const QByteArray err = p.readAllStandardError();
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(err.contains("the walk needed more than 2000000 evaluations (the bound of a walk)") &&
                     err.contains("nothing written"),
                 err.constData());
        QVERIFY(QDir(dir.path()).isEmpty());
    }

    // ---- messages --------------------------------------------------------------------------------------------

    void messagesSayWhatIsWrong_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QByteArray>("file");  ///< written to @D@/f.json first, when not empty
        QTest::addColumn<QString>("message");
        const QString g = QStringLiteral("gait"), out = QStringLiteral("@D@/o.csv");
        QTest::addRow("a robot file as --project")
            << QStringList{g, QStringLiteral("--project"), QStringLiteral("@D@/f.json"), QStringLiteral("--out"), out}
            << m_robot << "@D@/f.json: format = \"gaitswarm-robot\": this is a robot file, not a project";
        QTest::addRow("1e-10 shown in full")
            << QStringList{g, QStringLiteral("--lift-height"), QStringLiteral("-1e-10"), QStringLiteral("--out"), out}
            << QByteArray() << "gait.lift_height = -1e-10: must be >= 0 m";
        QTest::addRow("1e-10 s period in full")
            << QStringList{g, QStringLiteral("--period"), QStringLiteral("1e-10"), QStringLiteral("--out"), out}
            << QByteArray() << "gait.period = 1e-10: must lie in [0.1, 10] s";
        QTest::addRow("a tiny negative degree value in full")
            << QStringList{g, QStringLiteral("--project"), QStringLiteral("@D@/f.json"), QStringLiteral("--out"), out}
            << QByteArray(
                   R"({"format":"gaitswarm-project","version":1,"robot":"default","pso":{"angle_tolerance_deg":-1e-13}})")
            << "pso.angle_tolerance_deg = -1e-13: must lie in [1e-10, 90] degrees";
        QTest::addRow("control characters escaped")
            << QStringList{g, QStringLiteral("--project"), QStringLiteral("@D@/f.json"), QStringLiteral("--out"), out}
            << QByteArray("{\"format\":\"gaitswarm-project\",\"version\":1,\"robot\":\"default\",\"pso\":{\"topology\":"
                          "\"\\u001b[2J\\r\\u0007\"}}")
            << "pso.topology = \"\\x1b[2J\\r\\x07\": expected one of";
        QTest::addRow("a robot name with terminal escapes, refused and shown escaped")
            << QStringList{g, QStringLiteral("--robot"), QStringLiteral("@D@/f.json"), QStringLiteral("--out"), out}
            << renamedRobot("\\u001b[31mred\\u001b]0;title\\u0007")
            << "@D@/f.json: name = \"\\x1b[31mred\\x1b]0;title\\x07\": a name is printable text";
        QTest::addRow("a robot name with a line of C")
            << QStringList{g, QStringLiteral("--robot"), QStringLiteral("@D@/f.json"), QStringLiteral("--out"), out}
            << renamedRobot("kit\\n#error injected") << "name = \"kit\\n#error injected\": a name is printable text";
        QTest::addRow("an unknown option with escapes (the parser's own message)")
            << QStringList{g, QStringLiteral("--\x1b]0;title\x07x")} << QByteArray()
            << "Unknown option '\\x1b]0;title\\x07x'";
        QTest::addRow("a missing file whose name holds escapes")
            << QStringList{g, QStringLiteral("--robot"), QStringLiteral("@D@/\x1b[2J\r.json"), QStringLiteral("--out"),
                           out}
            << QByteArray() << "@D@/\\x1b[2J\\r.json: cannot read";
        QTest::addRow("a URDF robot name with a line break (XML's &#10;)")
            << QStringList{QStringLiteral("import-urdf"), QStringLiteral("@D@/f.json"), QStringLiteral("--out"),
                           QStringLiteral("@D@/o.json")}
            << urdfRobotNamed("kit&#10;#error x") << "@D@/f.json: <robot name=\"kit\\n#error x\">: a name is printable";
        // (Without --com-height the built-in walk is sized to the robot: docs/project-file.md.)
        QTest::addRow("a robot too short for the COM height given names the robot file")
            << QStringList{g,
                           QStringLiteral("--robot"),
                           QStringLiteral("@D@/f.json"),
                           QStringLiteral("--com-height"),
                           QStringLiteral("0.145"),
                           QStringLiteral("--out"),
                           out}
            << QByteArray(m_robot).replace("\"length\": 0.075", "\"length\": 0.04")
            << "the built-in project: gait.com_height = ";
    }
    /// The built-in robot file with `jsonName` (JSON text, escapes allowed) as its name.
    QByteArray renamedRobot(const char* jsonName) const
    {
        static const QRegularExpression name(QStringLiteral("\"name\": \"[^\"]*\""));
        return QString::fromUtf8(m_robot)
            .replace(name, QStringLiteral("\"name\": \"%1\"").arg(QLatin1String(jsonName)))
            .toUtf8();
    }
    static QByteArray urdfRobotNamed(const char* xmlName)
    {
        QByteArray u = readFile(QStringLiteral(GAITSWARM_TEST_DATA "/urdf/planar6.urdf"));
        const qsizetype at = u.indexOf("<robot name=\"");
        const qsizetype end = u.indexOf('"', at + 13);
        return u.replace(at + 13, end - at - 13, xmlName);
    }
    void messagesSayWhatIsWrong()
    {
        QFETCH(QStringList, args);
        QFETCH(QByteArray, file);
        QFETCH(QString, message);
        QTemporaryDir dir;
        if (!file.isEmpty())
            writeFile(dir.filePath(QStringLiteral("f.json")), file);
        for (QString& a : args)
            a.replace(QLatin1String("@D@"), dir.path());
        message.replace(QLatin1String("@D@"), dir.path());
        const Run r = run(kCli, args);
        QVERIFY2(r.code == 2, r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
        for (const char c : r.err)  // no raw control character reaches the terminal
            QVERIFY2(c == '\n' || static_cast<unsigned char>(c) >= 0x20, r.err.constData());
        if (QByteArray(QTest::currentDataTag()).contains("names the robot file"))
            QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("(robot from %1/f.json)").arg(dir.path())),
                     r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestHostile)
#include "tst_hostile.moc"
