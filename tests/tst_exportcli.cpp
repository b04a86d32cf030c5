// `gaitswarm-cli export` as a user runs it: the header's values equal `gaitswarm-cli stream --dry-run`'s for the
// same gait, robot and protocol (both programs run here); exit 0 written, 2 bad input with nothing written.

#include "export-support/exportsupport.h"

#include "support/clirun.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using gs::test::Rows;

namespace {

Run cli(const QStringList& args) { return runProgram(QStringLiteral(GAITSWARM_CLI), args, 120000); }

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestExportCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_robot = m_dir.filePath(QStringLiteral("pwm.json"));
        m_walk = m_dir.filePath(QStringLiteral("walk.json"));
        QCOMPARE(gs::saveRobotFile(gs::test::pwmRobot(), m_robot), QString());
        const Run g =
            cli({QStringLiteral("gait"), QStringLiteral("--robot"), m_robot, QStringLiteral("--steps"),
                 QStringLiteral("2"), QStringLiteral("--rate"), QStringLiteral("50"), QStringLiteral("--out"), m_walk});
        QVERIFY2(g.code == 0, g.err.constData());
    }

    void headerEqualsStreamDryRun_data()
    {
        QTest::addColumn<QString>("exportProtocol");
        QTest::addColumn<QString>("streamProtocol");
        QTest::addRow("pwm") << QStringLiteral("pwm") << QStringLiteral("ssc32");
        QTest::addRow("maestro") << QStringLiteral("maestro") << QStringLiteral("maestro");
    }
    void headerEqualsStreamDryRun()
    {
        QFETCH(QString, exportProtocol);
        QFETCH(QString, streamProtocol);
        const QString out = m_dir.filePath(exportProtocol + QStringLiteral(".h"));
        const Run x = cli({QStringLiteral("export"), QStringLiteral("--gait"), m_walk, QStringLiteral("--format"),
                           QStringLiteral("c-header"), QStringLiteral("--protocol"), exportProtocol,
                           QStringLiteral("--loop"), QStringLiteral("2"), QStringLiteral("--out"), out});
        QVERIFY2(x.code == 0, x.err.constData());
        QVERIFY(x.err.contains("written " + out.toUtf8()));
        const Run d = cli({QStringLiteral("stream"), QStringLiteral("--gait"), m_walk, QStringLiteral("--protocol"),
                           streamProtocol, QStringLiteral("--loop"), QStringLiteral("2"), QStringLiteral("--dry-run")});
        QVERIFY2(d.code == 0, d.err.constData());
        const QByteArray header = readAll(out);
        const Rows frames = gs::test::cArray(header, QStringLiteral("gs_frames"));
        const QList<QByteArray> lines = d.out.trimmed().split('\n');
        QCOMPARE(qsizetype(2 * frames.size()), lines.size());
        const gs::LinkProtocol p = *gs::protocolFromName(streamProtocol);
        for (int k = 0; k < lines.size(); ++k) {
            const int space = int(lines[k].indexOf(' '));
            const QByteArray bytes = QByteArray::fromHex(lines[k].mid(space + 1).replace(' ', ""));
            QVERIFY2(gs::test::decodeFrame(p, bytes) == frames[size_t(k) % frames.size()],
                     qPrintable(QStringLiteral("line %1").arg(k)));
        }
        // The gait's name and checksum (SHA-256 of the file) in the comments.
        const QByteArray sha = QCryptographicHash::hash(readAll(m_walk), QCryptographicHash::Sha256).toHex();
        QVERIFY(header.contains("// gait SHA-256: " + sha));
        QVERIFY(header.startsWith("// walk.json for the robot"));
    }

    void badInputWritesNothing_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::addRow("unknown format") << QStringList{QStringLiteral("--format"), QStringLiteral("hex"),
                                                       QStringLiteral("--protocol"), QStringLiteral("pwm")}
                                        << QStringLiteral("--format hex: must be one of c-header, arduino");
        QTest::addRow("family") << QStringList{QStringLiteral("--format"), QStringLiteral("c-header"),
                                               QStringLiteral("--protocol"), QStringLiteral("dxl2")}
                                << QStringLiteral("dxl2 drives dxl_x servos");
        QTest::addRow("every on a header")
            << QStringList{QStringLiteral("--format"), QStringLiteral("c-header"), QStringLiteral("--protocol"),
                           QStringLiteral("pwm"),      QStringLiteral("--every"),  QStringLiteral("2")}
            << QStringLiteral("--every 2: only a Maestro script");
        QTest::addRow("too large for the micro maestro")
            << QStringList{QStringLiteral("--format"),   QStringLiteral("maestro-script"),
                           QStringLiteral("--protocol"), QStringLiteral("maestro"),
                           QStringLiteral("--board"),    QStringLiteral("micro-maestro")}
            << QStringLiteral("the micro-maestro has 1024 bytes of script memory");
        QTest::addRow("no out") << QStringList{QStringLiteral("--format"), QStringLiteral("arduino"),
                                               QStringLiteral("--protocol"), QStringLiteral("pwm")}
                                << QStringLiteral("--out is required");
    }
    void badInputWritesNothing()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const QString out = m_dir.filePath(QStringLiteral("refused.ino"));
        QStringList all{QStringLiteral("export"), QStringLiteral("--gait"), m_walk};
        all << args;
        if (!QByteArray(QTest::currentDataTag()).startsWith("no out"))
            all << QStringLiteral("--out") << out;
        const Run r = cli(all);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
        QVERIFY(!QFileInfo::exists(out));
    }

    void robotProblemNamesTheRobotFile_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::addRow("servo family") << QStringList{"--format", "c-header", "--protocol", "dxl2"}
                                      << "other.json: calibration[0].servo = pwm: dxl2 drives dxl_x servos (left_hip)";
        QTest::addRow("servo id") << QStringList{"--format", "arduino", "--protocol", "pwm", "--pwm-driver", "pca9685"}
                                  << "other.json: right_ankle: servo_id 16: a PCA9685 has channels 0-15";
    }
    void robotProblemNamesTheRobotFile()
    {
        // The gait holds a robot that exports; the --robot file given instead is the one at fault.
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        gs::RobotDescription other = gs::test::pwmRobot();
        other.calibration[5].servoId = 16;
        const QString robot = m_dir.filePath(QStringLiteral("other.json"));
        QCOMPARE(gs::saveRobotFile(other, robot), QString());
        const QString out = m_dir.filePath(QStringLiteral("other.out"));
        const Run r = cli(QStringList{QStringLiteral("export"), QStringLiteral("--gait"), m_walk,
                                      QStringLiteral("--robot"), robot, QStringLiteral("--out"), out} +
                          args);
        QCOMPARE(r.code, 2);
        const QString want = m_dir.filePath(message);
        QVERIFY2(r.err.contains(want.toUtf8()), r.err.constData());
        QVERIFY(!QFileInfo::exists(out));
    }

    void aLongLoopNeedsNoMemoryPerFrame_data()
    {
        QTest::addColumn<QString>("command");
        QTest::addRow("export --loop 65535") << "export";
        QTest::addRow("stream --dry-run, 3 million frames") << "stream";
    }
    void aLongLoopNeedsNoMemoryPerFrame()
    {
#ifdef GAITSWARM_SANITIZED
        QSKIP("AddressSanitizer reserves more address space than the limit this test sets");
#endif
        // Both kept every frame of every loop (80 bytes and more each): 65535 loops of this walk asked for hundreds
        // of megabytes and a bad_alloc ended the program (exit 134). Run here in 300 MB of address space.
        QFETCH(QString, command);
        const gs::GaitLoad g = gs::loadGaitJson(m_walk);
        QVERIFY(g.gait);
        const QString loops = command == QLatin1String("export") ? QStringLiteral("65535")
                                                                 : QString::number(3000000 / g.gait->frames.size() + 1);
        const QString out = m_dir.filePath(QStringLiteral("long.h"));
        QStringList args{command, QStringLiteral("--gait"), m_walk, QStringLiteral("--loop"), loops};
        if (command == QLatin1String("export"))
            args << QStringLiteral("--format") << QStringLiteral("c-header") << QStringLiteral("--protocol")
                 << QStringLiteral("pwm") << QStringLiteral("--out") << out;
        else
            args << QStringLiteral("--protocol") << QStringLiteral("ssc32") << QStringLiteral("--dry-run");
        QProcess p;
        p.setStandardOutputFile(QProcess::nullDevice());
        p.start(QStringLiteral("sh"),
                QStringList{QStringLiteral("-c"), QStringLiteral("ulimit -v 300000 && exec \"$0\" \"$@\""),
                            QStringLiteral(GAITSWARM_CLI)} +
                    args);
        QVERIFY(p.waitForFinished(60000));
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, err.constData());
        if (command == QLatin1String("export"))
            QVERIFY(readAll(out).contains(QByteArray(", 65535 loop(s)")));
        else
            QVERIFY2(err.contains(QStringLiteral("dry run: %1 frames")
                                      .arg(loops.toLongLong() * qsizetype(g.gait->frames.size()))
                                      .toUtf8()),
                     err.constData());
    }

    void outOfRangeFrameIsRefusedAndTheOldFileKept()
    {
        // A robot whose knees stop at -58 deg (limits and calibration): the walk's knees pass it mid-walk.
        gs::RobotDescription tight = gs::test::pwmRobot();
        tight.biped.knee.maxRad = -58 * M_PI / 180;
        for (gs::ServoCalibration& c : tight.calibration)
            if (c.joint.endsWith(QLatin1String("knee")))
                c.maxRad = tight.biped.knee.maxRad;
        const QString robot = m_dir.filePath(QStringLiteral("tight.json"));
        QCOMPARE(gs::saveRobotFile(tight, robot), QString());
        // The first frame and joint outside, found here from the file's angles (the model's joint order).
        const gs::GaitLoad g = gs::loadGaitJson(m_walk);
        QVERIFY(g.gait);
        int frame = -1, joint = -1;
        for (size_t k = 0; k < g.gait->frames.size() && frame < 0; ++k)
            for (int j : {1, 4})
                if (g.gait->frames[k].angles[j] > tight.biped.knee.maxRad + 1e-12 && frame < 0) {
                    frame = int(k);
                    joint = j;
                }
        QVERIFY(frame > 0);
        const QString out = m_dir.filePath(QStringLiteral("kept.ino"));
        QFile f(out);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.write("old") == 3);
        f.close();
        const Run r = cli({QStringLiteral("export"), QStringLiteral("--gait"), m_walk, QStringLiteral("--robot"), robot,
                           QStringLiteral("--format"), QStringLiteral("arduino"), QStringLiteral("--protocol"),
                           QStringLiteral("pwm"), QStringLiteral("--out"), out});
        QCOMPARE(r.code, 2);
        const QString want = QStringLiteral("frame %1 (t = %2 s): %3_knee at %4 deg is outside its calibrated range "
                                            "[-130, -58] deg: nothing written")
                                 .arg(frame)
                                 .arg(frame / 50.0, 0, 'f', 3)
                                 .arg(joint == 1 ? QStringLiteral("left") : QStringLiteral("right"))
                                 .arg(g.gait->frames[size_t(frame)].angles[joint] * 180 / M_PI, 0, 'f', 3);
        QVERIFY2(r.err.contains(want.toUtf8()), qPrintable(QString::fromUtf8(r.err) + want));
        QCOMPARE(readAll(out), QByteArray("old"));
    }

    void refusesWhatTheStreamRefuses()
    {
        // A flagged walk (0.1 s steps of 0.5 m, 0.2 m lift: frames not converged) was exported without a word while
        // `stream --dry-run` refused it: the same refusal, the same message, exit 2, nothing written; --force exports.
        const QString flagged = m_dir.filePath(QStringLiteral("flagged.json"));
        cli({QStringLiteral("gait"), QStringLiteral("--robot"), m_robot, QStringLiteral("--period"),
             QStringLiteral("0.1"), QStringLiteral("--step-length"), QStringLiteral("0.5"),
             QStringLiteral("--lift-height"), QStringLiteral("0.2"), QStringLiteral("--out"), flagged});
        const gs::GaitLoad g = gs::loadGaitJson(flagged);
        QVERIFY(g.gait && !g.gait->quality.ok());
        const QString out = m_dir.filePath(QStringLiteral("flagged.h"));
        const QStringList header{QStringLiteral("export"),   QStringLiteral("--gait"),   flagged,
                                 QStringLiteral("--format"), QStringLiteral("c-header"), QStringLiteral("--protocol"),
                                 QStringLiteral("pwm"),      QStringLiteral("--out"),    out};
        const Run x = cli(header);
        const Run d = cli({QStringLiteral("stream"), QStringLiteral("--gait"), flagged, QStringLiteral("--protocol"),
                           QStringLiteral("ssc32"), QStringLiteral("--dry-run")});
        QCOMPARE(x.code, 2);
        QCOMPARE(d.code, 2);
        QVERIFY2(x.err.contains(" is flagged: ") && x.err.contains("--force goes ahead anyway"), x.err.constData());
        QCOMPARE(x.err, d.err);
        QVERIFY(!QFileInfo::exists(out));
        const Run forced = cli(header + QStringList{QStringLiteral("--force")});
        QVERIFY2(forced.code == 0, forced.err.constData());
        QVERIFY(QFileInfo::exists(out));
    }

    void refusesWhatTheLineCannotCarry()
    {
        // The Dynamixel sketch plays the walk at DXL_BAUD, dxl2's 57600: a 200 Hz walk of six servos needs 8800
        // bytes/s, the line carries 5760. The stream refuses it at that rate; so does the export, in its words.
        const QString robot = m_dir.filePath(QStringLiteral("dxl.json"));
        QCOMPARE(gs::saveRobotFile(gs::test::dxlXRobot(), robot), QString());
        const QString fast = m_dir.filePath(QStringLiteral("fast.json"));
        const Run g =
            cli({QStringLiteral("gait"), QStringLiteral("--robot"), robot, QStringLiteral("--steps"),
                 QStringLiteral("1"), QStringLiteral("--rate"), QStringLiteral("200"), QStringLiteral("--out"), fast});
        QVERIFY2(g.code == 0, g.err.constData());
        const QString out = m_dir.filePath(QStringLiteral("fast.ino"));
        const Run x = cli({QStringLiteral("export"), QStringLiteral("--gait"), fast, QStringLiteral("--format"),
                           QStringLiteral("arduino"), QStringLiteral("--protocol"), QStringLiteral("dxl2"),
                           QStringLiteral("--out"), out});
        const Run d = cli({QStringLiteral("stream"), QStringLiteral("--gait"), fast, QStringLiteral("--protocol"),
                           QStringLiteral("dxl2"), QStringLiteral("--dry-run")});
        QCOMPARE(x.code, 2);
        QCOMPARE(d.code, 2);
        QVERIFY2(x.err.contains("of what 57600 baud carries"), x.err.constData());
        QCOMPARE(x.err, d.err);
        QVERIFY(!QFileInfo::exists(out));
        // A header drives no line of its own: not the stream's bandwidth to judge.
        const Run h = cli({QStringLiteral("export"), QStringLiteral("--gait"), fast, QStringLiteral("--format"),
                           QStringLiteral("c-header"), QStringLiteral("--protocol"), QStringLiteral("dxl2"),
                           QStringLiteral("--out"), m_dir.filePath(QStringLiteral("fast.h"))});
        QVERIFY2(h.code == 0, h.err.constData());
    }

    void helpAndUsage()
    {
        const Run h = cli({QStringLiteral("export"), QStringLiteral("--help")});
        QCOMPARE(h.code, 0);
        for (const char* o : {"--gait", "--format", "--protocol", "--robot", "--board", "--pwm-driver", "--loop",
                              "--every", "--force", "--out"})
            QVERIFY2(h.out.contains(o), o);
        QVERIFY(cli({QStringLiteral("--help")}).out.contains("export"));
    }

private:
    QTemporaryDir m_dir;
    QString m_robot, m_walk;
};

QTEST_GUILESS_MAIN(TestExportCli)
#include "tst_exportcli.moc"
