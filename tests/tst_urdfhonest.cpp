// The URDF import hides nothing (issue 29): every default taken, every mass averaged across sides, every joint it
// cannot honour and every mesh it looked for is said, naming the element. Each robot here is a test URDF of
// tests/data/urdf/ with one edit, written to a temporary folder.

#include "urdf/urdfimport.h"
#include "urdf/urdfimportreport.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace gs;

namespace {

const QString kDir = QStringLiteral(GAITSWARM_TEST_DATA "/urdf/");

struct Edit {
    QString from, to;
    int occurrence = 1;  ///< which occurrence of `from` (1 the first); 0 every one
};

/// tests/data/urdf/`source` with `edits` applied, written to `dir`/`name`; empty when an edit does not apply.
QString edited(const QTemporaryDir& dir, const QString& source, const std::vector<Edit>& edits,
               const QString& name = QStringLiteral("t.urdf"))
{
    QFile in(kDir + source);
    if (!in.open(QIODevice::ReadOnly))
        return QString();
    QString text = QString::fromUtf8(in.readAll());
    for (const Edit& e : edits) {
        if (e.occurrence == 0) {
            if (!text.contains(e.from))
                return QString();
            text.replace(e.from, e.to);
            continue;
        }
        qsizetype at = -1;
        for (int k = 0; k < e.occurrence; ++k)
            if ((at = text.indexOf(e.from, at + 1)) < 0)
                return QString();
        text.replace(at, e.from.size(), e.to);
    }
    const QString path = dir.filePath(name);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(text.toUtf8()) != text.toUtf8().size())
        return QString();
    return path;
}

QString warningWith(const UrdfImport& r, const QString& part)
{
    const QStringList found = r.warnings.filter(part);
    return found.size() == 1 ? found.front() : QString();
}

}  // namespace

class TestUrdfHonest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void limitDefaultsAreSaidPerJoint();
    void oneSidedMassIsSaid();
    void sidesDifferingByAFewPercentAreNamed();
    void mimicJointInALegIsRefused();
    void equalLimitsAreRefused();
};

void TestUrdfHonest::limitDefaultsAreSaidPerJoint()
{
    // urdfdom reads effort="0" velocity="0" (or none) as not given: the knee got 1.5 N m and 300 deg/s silently.
    QTemporaryDir dir;
    const QString path =
        edited(dir, "planar6.urdf",
               {{"upper=\"2.2\" effort=\"2.5\" velocity=\"5.0\"", "upper=\"2.2\" effort=\"0\" velocity=\"0\""},
                {"effort=\"1.5\" velocity=\"6.0\"", "effort=\"1.5\" velocity=\"0\"", 2}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QCOMPARE(r.robot->calibration[1].stallTorque, 1.5);
    const QString knee = warningWith(r, "joint \"l_knee\": <limit> gives no effort or velocity");
    QVERIFY2(knee.contains("stall_torque_nm 1.5 for effort=\"0\", max_speed_deg_s 300 for velocity=\"0\""),
             qPrintable(r.warnings.join('\n')));
    const QString ankle = warningWith(r, "joint \"r_ankle\": <limit> gives no effort or velocity");
    QVERIFY(ankle.contains("max_speed_deg_s 300 for velocity=\"0\"") && !ankle.contains("stall_torque_nm"));
    QCOMPARE(r.warnings.filter("gives no effort or velocity").size(), 2);
    QVERIFY(importReportText(r).contains("Warning: joint \"l_knee\": <limit> gives no effort or velocity"));
}

void TestUrdfHonest::oneSidedMassIsSaid()
{
    // The right foot without <inertial>: averaged with the left into 0.05 kg a foot, silently.
    QTemporaryDir dir;
    const QString inertial =
        "<inertial><origin xyz=\"0.01 0 -0.02\"/><mass value=\"0.1\"/><inertia ixx=\"1e-5\" ixy=\"0\" "
        "ixz=\"0\" iyy=\"1e-5\" iyz=\"0\" izz=\"1e-5\"/></inertial>";
    const QString path = edited(dir, "planar6.urdf", {{inertial, QString(), 2}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QCOMPARE(r.robot->biped.foot.mass, 0.05);
    QCOMPARE(warningWith(r, "foot masses differ"),
             QStringLiteral("the left and right foot masses differ: left 0.1 kg (\"l_foot\"), right 0 kg (no link "
                            "with mass; mass 0 or no <inertial>: \"r_foot\"): both legs take their mean 0.05 kg; give "
                            "every link its <inertial> if one is missing"));
}

void TestUrdfHonest::sidesDifferingByAFewPercentAreNamed()
{
    QTemporaryDir dir;
    const QString five = edited(dir, "planar6.urdf", {{"<mass value=\"0.2\"/>", "<mass value=\"0.21\"/>", 2}}, "a");
    const QString one = edited(dir, "planar6.urdf", {{"<mass value=\"0.2\"/>", "<mass value=\"0.202\"/>", 2}}, "b");
    QVERIFY(!five.isEmpty() && !one.isEmpty());
    const UrdfImport r = importUrdf(five);
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QVERIFY2(warningWith(r, "thigh masses differ")
                 .startsWith("the left and right thigh masses differ: left 0.2 kg (\"l_thigh\"), right 0.21 kg "
                             "(\"r_thigh\"): both legs take their mean 0.205 kg"),
             qPrintable(r.warnings.join('\n')));
    const UrdfImport close = importUrdf(one);  // 1 %: within the tolerance
    QVERIFY2(close.robot && close.warnings.isEmpty(), qPrintable(close.warnings.join('\n')));
}

void TestUrdfHonest::mimicJointInALegIsRefused()
{
    QTemporaryDir dir;
    const QString path = edited(dir, "planar6.urdf",
                                {{"<parent link=\"l_thigh\"/>", "<parent link=\"l_thigh\"/><mimic joint=\"l_hip\"/>"}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY(!r.robot);
    QCOMPARE(r.refusal, path + QStringLiteral(": joint \"l_knee\" of the left leg: <mimic joint=\"l_hip\">: it follows "
                                              "\"l_hip\", and GaitSwarm moves each leg joint on its own (or holds it "
                                              "at 0); remove the <mimic>, or make the joint fixed"));
}

void TestUrdfHonest::equalLimitsAreRefused()
{
    QTemporaryDir dir;
    const QString path = edited(dir, "planar6.urdf", {{"lower=\"0\" upper=\"2.2\"", "lower=\"0.5\" upper=\"0.5\"", 2}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY(!r.robot);
    QVERIFY2(
        r.refusal.endsWith(": joint \"r_knee\": <limit lower=\"0.5\" upper=\"0.5\">: lower equals upper, the joint "
                           "cannot move: give its range, or make it a fixed joint if it is one (rad)"),
        qPrintable(r.refusal));
}

QTEST_GUILESS_MAIN(TestUrdfHonest)
#include "tst_urdfhonest.moc"
