// The file layer under hostile conditions, in process: non-regular inputs, reads bounded by bytes read, writes
// committed together or not at all, outputs compared with inputs after symlinks and hard links, and gait files
// that contradict themselves (io/gaitcheck.h).

#include "base/units.h"
#include "io/fileio.h"
#include "io/gaitcheck.h"
#include "io/gaitfile.h"
#include "io/projectfile.h"
#include "support/testfiles.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using namespace gs;

namespace {

const Gait& defaultGait()
{
    static const Gait g = [] {
        const Project p = defaultProject();
        return *generateGait(p.robot, p.gait).gait;
    }();
    return g;
}

using test::readFile;
using test::writeFile;

QJsonObject gaitJson() { return gaitToJson(defaultGait()); }

QJsonObject withFrame(QJsonObject root, int i, const char* key, const QJsonValue& v)
{
    QJsonArray frames = root.value(QLatin1String("frames")).toArray();
    QJsonObject f = frames[i].toObject();
    f.insert(QLatin1String(key), v);
    frames[i] = f;
    root.insert(QLatin1String("frames"), frames);
    return root;
}

QJsonObject withQuality(QJsonObject root, const char* key, const QJsonValue& v)
{
    QJsonObject q = root.value(QLatin1String("quality")).toObject();
    q.insert(QLatin1String(key), v);
    root.insert(QLatin1String("quality"), q);
    return root;
}

}  // namespace

class TestFileIo : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void readRefusesWhatIsNotARegularFile_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("reason");
        QTest::addRow("/dev/zero") << "/dev/zero"
                                   << "it is a device, not a regular file";
        QTest::addRow("/dev/urandom") << "/dev/urandom"
                                      << "it is a device, not a regular file";
        QTest::addRow("FIFO with no writer") << "@D@/fifo"
                                             << "it is a FIFO (named pipe), not a regular file";
        QTest::addRow("folder") << "@D@"
                                << "it is a folder, not a file";
        QTest::addRow("missing") << "@D@/missing.json"
                                 << "No such file or directory";
    }
    void readRefusesWhatIsNotARegularFile()
    {
        QFETCH(QString, path);
        QFETCH(QString, reason);
        QTemporaryDir dir;
        QCOMPARE(::mkfifo(QFile::encodeName(dir.filePath(QStringLiteral("fifo"))).constData(), 0600), 0);
        path.replace(QLatin1String("@D@"), dir.path());
        QByteArray data("stale");
        const QString e = readWholeFile(path, data);
        QCOMPARE(e, QStringLiteral("%1: cannot read: %2").arg(path, reason));
        QVERIFY(data.isEmpty());
    }

    void readStopsAtTheLimitByBytesRead()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("f.json"));
        writeFile(path, QByteArray(100000, 'x'));
        QByteArray data;
        QVERIFY(readWholeFile(path, data, 100000).isEmpty());
        QCOMPARE(data.size(), 100000);
        QVERIFY(readWholeFile(path, data, 99999).contains(QLatin1String("cannot read: more than")));
        QVERIFY(data.isEmpty());
        // A resource reads as before.
        QVERIFY(readWholeFile(QString::fromLatin1(kDefaultProjectResource), data).isEmpty());
        QVERIFY(data.contains("gaitswarm-project"));
    }

    void theLargestGaitFitsTheReadLimit()
    {
        // Bytes a frame of a real gait file, against the read limit at the most frames a gait may have.
        const QByteArray json = QJsonDocument(gaitJson()).toJson(QJsonDocument::Indented);
        const double perFrame = double(json.size()) / double(defaultGait().frames.size());
        QVERIFY2(perFrame * kMaxGaitFrames * 1.5 < double(kMaxFileBytes),
                 qPrintable(QStringLiteral("%1 bytes a frame").arg(perFrame)));
    }

    void writesAreAllOrNothing()
    {
        QTemporaryDir dir;
        const QString a = dir.filePath(QStringLiteral("a.json")), b = dir.filePath(QStringLiteral("b.json"));
        writeFile(a, "old a");
        // The second file cannot be written (its folder is missing): the first is not replaced either.
        const QString e = writeFilesAtomically({{a, "new a"}, {dir.filePath(QStringLiteral("no/b.json")), "new b"}});
        QVERIFY2(e.contains(QLatin1String("cannot write: the folder")), qPrintable(e));
        QCOMPARE(readFile(a), QByteArray("old a"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
                 QStringList{QStringLiteral("a.json")});
        QVERIFY(writeFilesAtomically({{a, "new a"}, {b, "new b"}}).isEmpty());
        QCOMPARE(readFile(a), QByteArray("new a"));
        QCOMPARE(readFile(b), QByteArray("new b"));
    }

    void aNonRegularTargetIsNeverReplaced()
    {
        QTemporaryDir dir;
        const QString fifo = dir.filePath(QStringLiteral("fifo.json"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        QVERIFY(writeFileAtomically(fifo, "x").contains(QLatin1String("it is a FIFO")));
        QVERIFY(QFileInfo(fifo).exists() && !QFileInfo(fifo).isFile());
        QVERIFY(writeFileAtomically(QStringLiteral("/dev/null"), "x").contains(QLatin1String("it is a device")));
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("d.json")));
        QVERIFY(writeFileAtomically(dir.filePath(QStringLiteral("d.json")), "x").contains(QLatin1String("folder")));
    }

    void outputsAreComparedAfterSymlinksAndHardLinks()
    {
        QTemporaryDir dir;
        const QString in = dir.filePath(QStringLiteral("in.json"));
        writeFile(in, "{}");
        QVERIFY(QFile::link(in, dir.filePath(QStringLiteral("sym.json"))));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("new.json")), dir.filePath(QStringLiteral("dangling.json"))));
        QCOMPARE(::link(QFile::encodeName(in).constData(),
                        QFile::encodeName(dir.filePath(QStringLiteral("hard.json"))).constData()),
                 0);
        const std::vector<LabelledPath> inputs{{QStringLiteral("--project"), in}};
        const auto check = [&](const QString& out) { return checkOutputs(inputs, {{QStringLiteral("--out"), out}}); };
        QVERIFY(check(in).contains(QLatin1String("is the same file as --project")));
        QVERIFY(check(dir.filePath(QStringLiteral("sym.json"))).contains(QLatin1String("is the same file")));
        QVERIFY(check(dir.filePath(QStringLiteral("hard.json"))).contains(QLatin1String("is the same file")));
        QVERIFY(check(dir.path() + QStringLiteral("/./sub/../in.json")).contains(QLatin1String("is the same file")));
        QVERIFY(check(dir.filePath(QStringLiteral("other.json"))).isEmpty());
        // Two outputs, one a dangling symlink to the other's name: QSaveFile would write through it.
        QVERIFY(checkOutputs({}, {{QStringLiteral("--out"), dir.filePath(QStringLiteral("new.json"))},
                                  {QStringLiteral("--save-project"), dir.filePath(QStringLiteral("dangling.json"))}})
                    .contains(QLatin1String("each output needs its own file")));
    }

    // ---- gait files that contradict themselves ----------------------------------------------------------------

    void aGaitReadsBackWhole()
    {
        const GaitLoad l = parseGaitJson(QJsonDocument(gaitJson()).toJson(), QStringLiteral("g.json"));
        QVERIFY2(l.gait, qPrintable(l.error));
        QVERIFY(checkGait(*l.gait, QStringLiteral("g.json")).isEmpty());
    }

    void aContradictoryGaitIsRefused_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("message");
        const QJsonObject g = gaitJson();
        const QJsonArray frames = g.value(QLatin1String("frames")).toArray();
        const int n = int(frames.size());
        const auto doc = [](const QJsonObject& o) { return QJsonDocument(o).toJson(QJsonDocument::Compact); };
        {  // a frame claimed converged whose angles are far from the targets
            QJsonObject f = frames[100].toObject();
            QJsonArray a = f.value(QLatin1String("angles_deg")).toArray();
            a[0] = a[0].toDouble() + 5.0;
            QJsonObject o = withFrame(g, 100, "angles_deg", a);
            QTest::addRow("converged outside tolerance") << doc(o) << "frames[100].com = ";
        }
        {  // the same, with every derived value edited to match the new angles: only the claim is left
            Gait edited = defaultGait();
            edited.frames[100].angles[0] += 5.0 * kRadPerDeg;
            evaluateFrames(edited.robot, edited.parameters, edited.frames, edited.quality);
            edited.frames[100].residual = std::max((edited.frames[100].com - edited.frames[100].comRef).norm(),
                                                   (edited.frames[100].swing - edited.frames[100].swingRef).norm());
            QTest::addRow("converged claim alone")
                << doc(gaitToJson(edited)) << "frames[100].status = \"converged\": the angles are ";
        }
        {
            QJsonArray reversed;
            for (int i = n - 1; i >= 0; --i)
                reversed.append(frames[i]);
            QJsonObject o = g;
            o.insert(QStringLiteral("frames"), reversed);
            QTest::addRow("reversed times") << doc(o) << "frames[0].time_s = ";
        }
        {
            QJsonArray shuffled = frames;
            const QJsonValue a = shuffled[10];
            shuffled[10] = shuffled[11];
            shuffled[11] = a;
            QJsonObject o = g;
            o.insert(QStringLiteral("frames"), shuffled);
            QTest::addRow("two frames swapped")
                << doc(o) << "frames[10].time_s = 0.11: frame 10 of a walk at 100 Hz is at 0.1 s";
        }
        QTest::addRow("report claims fewer frames not converged")
            << doc(withQuality(withFrame(g, 5, "status", QStringLiteral("max_iterations")), "frames_not_converged", 0))
            << "quality.frames_not_converged = 0: the frames give 1";
        QTest::addRow("report claims a better COM error")
            << doc(withQuality(g, "max_com_error_m", 0.0)) << "quality.max_com_error_m = 0: the frames give ";
        QTest::addRow("report claims fewer evaluations")
            << doc(withQuality(g, "evaluations", 1)) << "quality.evaluations = 1: the frames give ";
        QTest::addRow("a frame's time moved a little")
            << doc(withFrame(g, 7, "time_s", 0.0705))
            << "frames[7].time_s = 0.0705: frame 7 of a walk at 100 Hz is at 0.07 s";
        QTest::addRow("a stance edited")
            << doc(withFrame(g, 200, "stance",
                             QStringLiteral("left") == frames[200].toObject().value(QLatin1String("stance")).toString()
                                 ? QStringLiteral("right")
                                 : QStringLiteral("left")))
            << "frames[200].phase = ";
        QTest::addRow("an angle outside its joint's limits")
            << doc(withFrame(g, 0, "angles_deg", QJsonArray{200, 0, 0, 0, 0, 0}))
            << "frames[0].angles_deg[0] = 200: outside the joint's limits";
        QTest::addRow("a residual edited")
            << doc(withFrame(g, 3, "residual_m", 0.5)) << "frames[3].residual_m = 0.5: the angles are ";
        QTest::addRow("a ZMP edited") << doc(withFrame(g, 3, "zmp_x", 1.0)) << "frames[3].zmp_x = 1: recomputed: ";
        {
            QJsonArray cut = frames;
            cut.removeLast();
            QJsonObject o = withQuality(g, "frames", n - 1);
            o.insert(QStringLiteral("frames"), cut);
            QTest::addRow("a frame missing, not cancelled")
                << doc(o)
                << QStringLiteral("frames = [array of %1]: the walk of these gait parameters has %2 frames")
                       .arg(n - 1)
                       .arg(n);
        }
    }
    void aContradictoryGaitIsRefused()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, message);
        const GaitLoad l = parseGaitJson(json, QStringLiteral("edited.json"));
        QVERIFY2(!l.gait, "a self-contradicting gait was accepted");
        QVERIFY2(l.error.contains(QStringLiteral("edited.json: ") + message), qPrintable(l.error));
    }

    void aCancelledWalkMayHoldFewerFrames()
    {
        Gait g = defaultGait();
        g.frames.resize(50);
        g.cancelled = true;
        evaluateFrames(g.robot, g.parameters, g.frames, g.quality);
        const GaitLoad l = parseGaitJson(QJsonDocument(gaitToJson(g)).toJson(), QStringLiteral("c.json"));
        QVERIFY2(l.gait, qPrintable(l.error));
        QCOMPARE(l.gait->frames.size(), size_t(50));
    }
};

QTEST_GUILESS_MAIN(TestFileIo)
#include "tst_fileio.moc"
