// `gaitswarm-cli import-urdf` run as a user runs it: exit codes, what it prints, the file it writes (and does not
// write when it refuses), and the robot file it writes taken by `gait --robot` and `simulate --robot`.

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

const QString kDir = QStringLiteral(GAITSWARM_TEST_DATA "/urdf/");

struct Run {
    int exitCode = -1;
    QString out, err;
};

Run cli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(GAITSWARM_CLI), args);
    if (!p.waitForFinished(120000))
        qFatal("gaitswarm-cli did not finish");
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace

class TestUrdfCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void importsAndOtherCommandsTakeTheRobot();
    void printsJson();
    void aFailedWriteIsNotReportedImported();
    void findsMeshesThroughThePackagePath();
    void aFullSizeRobotGetsAWalkSizedToIt();
    void refusesAndWritesNothing_data();
    void refusesAndWritesNothing();
};

void TestUrdfCli::importsAndOtherCommandsTakeTheRobot()
{
    QTemporaryDir dir;
    const QString robot = dir.filePath("biped12.json");
    const Run r = cli({"import-urdf", kDir + "biped12.urdf", "--out", robot});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("left_hip    = l_hip_pitch"));
    QVERIFY(r.out.contains("Frozen at 0: l_hip_yaw (revolute, left leg)"));
    QVERIFY(r.out.contains("Warning: the ankle ranges differ"));
    QVERIFY(r.out.contains("Written: " + robot));
    QVERIFY(QFile::exists(robot));
    const QString walk = dir.filePath("walk.json");
    const Run g = cli({"gait", "--robot", robot, "--steps", "1", "--rate", "50", "--out", walk});
    QVERIFY2(g.exitCode == 0 || g.exitCode == 1, qPrintable(g.err));
    QVERIFY(QFile::exists(walk));
    const Run s = cli({"simulate", "--gait", walk, "--robot", robot});
    QVERIFY2(s.exitCode == 0 || s.exitCode == 1, qPrintable(s.err));
    const Run solve = cli({"solve", "--robot", robot, "--target", "0.02,0.01"});
    QVERIFY2(solve.exitCode == 0 || solve.exitCode == 1, qPrintable(solve.err));
}

void TestUrdfCli::printsJson()
{
    QTemporaryDir dir;
    const Run r = cli({"import-urdf", kDir + "planar6.urdf", "--out", dir.filePath("p.json"), "--json", "--map",
                       "left_hip=l_hip,right_hip=r_hip"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(o.value("status").toString(), QStringLiteral("imported"));
    QCOMPARE(o.value("joints").toArray().at(0).toObject().value("urdf_joint").toString(), QStringLiteral("l_hip"));
    QVERIFY(o.value("joints").toArray().at(0).toObject().value("why").toString().startsWith("--map"));
    QCOMPARE(o.value("lengths_m").toObject().value("thigh").toDouble(), 0.1);
    // The feet tell the sides (a --map decides only what they cannot: a swapped side is refused).
    QCOMPARE(o.value("sides_from").toString(),
             QStringLiteral("the feet reach farther forward than back, and up x forward points left"));
}

void TestUrdfCli::aFailedWriteIsNotReportedImported()
{
    // A disk that fills during the write (a file size limit of one 512-byte block, SIGXFSZ ignored so the write
    // fails with EFBIG): exit 2, the reason on stderr, and no JSON saying "imported" for a file that is not there.
    QTemporaryDir dir;
    const QString out = dir.filePath("p.json");
    QProcess p;
    p.start("sh", {"-c", "trap '' XFSZ; ulimit -f 1 && exec \"$0\" \"$@\"", GAITSWARM_CLI, "import-urdf",
                   kDir + "planar6.urdf", "--out", out, "--json"});
    QVERIFY(p.waitForFinished(60000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitCode(), 2);
    QVERIFY2(err.contains("cannot write"), qPrintable(err));
    QCOMPARE(p.readAllStandardOutput(), QByteArray());
    QVERIFY(!QFile::exists(out));
}

void TestUrdfCli::findsMeshesThroughThePackagePath()
{
    QTemporaryDir dir;
    const Run lost = cli({"import-urdf", kDir + "objfoot.urdf", "--out", dir.filePath("a.json")});
    QVERIFY2(lost.exitCode == 0, qPrintable(lost.err));
    QVERIFY(lost.out.contains("Warning: mesh \"package://gs_feet/meshes/foot.obj\" not found (tried "));
    QVERIFY(lost.out.contains("(the foot's link frames)"));
    const Run found = cli({"import-urdf", kDir + "objfoot.urdf", "--package-path", kDir + "pkgroot", "--leg", "left",
                           "--out", dir.filePath("b.json")});
    QVERIFY2(found.exitCode == 0, qPrintable(found.err));
    QVERIFY(!found.out.contains("Warning:"));
    QVERIFY(found.out.contains("toe 0.0800 m (collision geometry)"));
}

void TestUrdfCli::aFullSizeRobotGetsAWalkSizedToIt()
{
    // The built-in walk (0.04 m steps, COM at 0.145 m) on a 59 kg robot with 0.92 m legs converged on no frame; a
    // project that starts from the robot has its settings scaled by dynamic similarity (docs/project-file.md).
    QTemporaryDir dir;
    const QString robot = dir.filePath("fullsize.json"), project = dir.filePath("p.json");
    QCOMPARE(cli({"import-urdf", kDir + "fullsize.urdf", "--out", robot}).exitCode, 0);
    const Run g = cli({"gait", "--robot", robot, "--steps", "1", "--out", dir.filePath("w.json"), "--save-project",
                       project, "--json"});
    QVERIFY2(g.exitCode == 0 || g.exitCode == 1, qPrintable(g.err));
    const QJsonObject q = QJsonDocument::fromJson(g.out.toUtf8()).object();
    QVERIFY2(q.value("sized").toString().contains("leg length 0.92 m against the built-in robot's 0.183 m, lengths x "
                                                  "5.027, times x 2.242"),
             qPrintable(g.out));
    QVERIFY2(q.value("frames_not_converged").toInt() < q.value("frames").toInt() / 2, qPrintable(g.out));
    QFile f(project);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject gait = QJsonDocument::fromJson(f.readAll()).object().value("gait").toObject();
    const double l = 0.92 / 0.183;
    QVERIFY(std::abs(gait.value("step_length").toDouble() - 0.04 * l) < 1e-9);
    QVERIFY(std::abs(gait.value("com_height").toDouble() - 0.145 * l) < 1e-9);
    QVERIFY(std::abs(gait.value("period").toDouble() - 0.8 * std::sqrt(l)) < 1e-9);
    // The built-in walk's values given explicitly: nothing converges, and a hint says which setting is off.
    const Run built = cli({"gait", "--robot", robot, "--steps", "1", "--step-length", "0.04", "--com-height", "0.145",
                           "--out", dir.filePath("b.json")});
    QCOMPARE(built.exitCode, 1);
    QVERIFY2(built.out.contains("hint        settings far from the built-in walk's proportions for this robot (leg "
                                "length 0.92 m") &&
                 built.out.contains("com_height 0.145 is 0.147 x the standing COM height, the built-in walk's 0.91 x "
                                    "(likely too small); step_length 0.04 is 0.0435 x the leg length"),
             qPrintable(built.out));
    QVERIFY(!g.out.contains("hint"));
    // An option given wins over the sized value.
    const Run given = cli({"gait", "--robot", robot, "--steps", "1", "--step-length", "0.1", "--out",
                           dir.filePath("v.json"), "--save-project", project});
    QVERIFY2(given.exitCode == 0 || given.exitCode == 1, qPrintable(given.err));
    f.close();
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(f.readAll()).object().value("gait").toObject().value("step_length").toDouble(),
             0.1);
}

void TestUrdfCli::refusesAndWritesNothing_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::addRow("xacro") << QStringList{kDir + "robot.urdf.xacro"}
                           << "expand it first: `xacro robot.urdf.xacro > robot.urdf`";
    QTest::addRow("two pitch joints") << QStringList{kDir + "twopitch.urdf"}
                                      << "has 2 pitch joint(s) (\"l_hip\", \"l_ankle\")";
    QTest::addRow("bad --leg") << QStringList{kDir + "planar6.urdf", "--leg", "middle"}
                               << "--leg middle: must be left or right";
    QTest::addRow("bad --map") << QStringList{kDir + "planar6.urdf", "--map", "left_hip"}
                               << "--map left_hip: \"left_hip\" is not GAITSWARM_JOINT=URDF_JOINT";
    QTest::addRow("--map of the other side") << QStringList{kDir + "planar6.urdf", "--map", "left_knee=r_knee"}
                                             << "joint \"r_knee\" is not on the left leg from \"pelvis\" to "
                                                "\"l_foot\" but on the right leg";
    QTest::addRow("missing file") << QStringList{kDir + "nothere.urdf"} << "nothere.urdf: cannot read";
}

void TestUrdfCli::refusesAndWritesNothing()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString out = dir.filePath("robot.json");
    {
        QFile old(out);
        QVERIFY(old.open(QIODevice::WriteOnly));
        old.write("old");
    }
    const Run r = cli(QStringList{"import-urdf"} + args + QStringList{"--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QFile old(out);
    QVERIFY(old.open(QIODevice::ReadOnly));
    QCOMPARE(old.readAll(), QByteArray("old"));
}

QTEST_GUILESS_MAIN(TestUrdfCli)
#include "tst_urdfcli.moc"
