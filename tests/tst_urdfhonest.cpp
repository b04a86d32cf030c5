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
    void mapToTheOtherSideIsRefused();
    void mapToANonPitchJointSaysSo();
    void xacroInCommentsIsPlainUrdf();
    void xacroElementsAndExpressionsAreRefused();
    void footMeshNotFoundRefusalNamesTheMesh();
    void meshNameCaseMismatch();
    void fullSizeEffortsFitTheRobotFile();
    void droppedTorsoComIsReportedWithItsEffect();
    void fullSizeRobotImportsWithEveryWarning();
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

void TestUrdfHonest::mapToTheOtherSideIsRefused()
{
    // One joint of the other side decided the sides: the robot was imported facing backwards, exit 0.
    for (const QString& map : {QStringLiteral("r_knee"), QStringLiteral("r_hip")}) {
        UrdfImportOptions o;
        o.map.insert(map == "r_knee" ? "left_knee" : "left_hip", map);
        const UrdfImport r = importUrdf(kDir + "planar6.urdf", o);
        QVERIFY2(!r.robot, qPrintable(map));
        QVERIFY2(
            r.refusal.contains(QStringLiteral("joint \"%1\" is not on the left leg from \"pelvis\" to \"l_foot\" but "
                                              "on the right leg (left and right from the feet reach farther "
                                              "forward than back, and up x forward points left): a joint of the "
                                              "other side would import the robot facing backwards; map it to "
                                              "right_%2")
                                   .arg(map, map.mid(2))),
            qPrintable(r.refusal));
    }
    UrdfImportOptions same;  // the same side is taken as before
    same.map.insert("right_knee", "r_knee");
    QVERIFY(importUrdf(kDir + "planar6.urdf", same).robot);
}

void TestUrdfHonest::mapToANonPitchJointSaysSo()
{
    // "has 3 pitch joint(s) ... GaitSwarm needs exactly three" contradicted itself.
    UrdfImportOptions o;
    o.map.insert("left_knee", "l_hip_roll");
    const UrdfImport r = importUrdf(kDir + "biped12.urdf", o);
    QVERIFY(!r.robot);
    QVERIFY2(r.refusal.contains("3 pitch joint(s) found (\"l_hip_pitch\", \"l_knee\", \"l_ankle_pitch\") and --map "
                                "left_knee=l_hip_roll (axis "),
             qPrintable(r.refusal));
    QVERIFY2(r.refusal.contains("degrees from the lateral axis: not a pitch joint) make more than the three "
                                "GaitSwarm takes (hip, knee, ankle)"),
             qPrintable(r.refusal));
    QVERIFY(!r.refusal.contains("needs exactly three"));
}

void TestUrdfHonest::xacroInCommentsIsPlainUrdf()
{
    // What xacro leaves in the URDF it generates: the source's lines inside comments.
    QTemporaryDir dir;
    const QString path = edited(
        dir, "planar6.urdf",
        {{"<robot name=\"planar6\">",
          "<robot name=\"planar6\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">"
          "\n  <!-- <xacro:property name=\"pi\" value=\"3.14159\"/> -->\n  <!-- origin xyz=\"0 0 ${-pi}\" -->"}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QCOMPARE(r.robot->biped.thigh.length, 0.1);
}

void TestUrdfHonest::xacroElementsAndExpressionsAreRefused()
{
    const UrdfImport x = importUrdf(kDir + "robot.urdf.xacro");
    QVERIFY(!x.robot);
    QVERIFY2(x.refusal.endsWith("robot.urdf.xacro: a xacro file (the element <xacro:property> at line 4): expand it "
                                "first: `xacro robot.urdf.xacro > robot.urdf`"),
             qPrintable(x.refusal));
    QTemporaryDir dir;
    const QString expr = edited(dir, "planar6.urdf", {{"<origin xyz=\"0 0 -0.1\"/>", "<origin xyz=\"0 0 ${-t}\"/>"}});
    QVERIFY(!expr.isEmpty());
    const UrdfImport e = importUrdf(expr);
    QVERIFY(!e.robot);
    QVERIFY2(e.refusal.contains("a xacro file (the xacro expression xyz=\"0 0 ${-t}\" in <origin> at line 19)"),
             qPrintable(e.refusal));
}

void TestUrdfHonest::footMeshNotFoundRefusalNamesTheMesh()
{
    // A foot with a mesh only, not found: the refusal said to give the mesh, not which file nor where it looked.
    QTemporaryDir dir;
    const QString path =
        edited(dir, "meshfoot.urdf", {{"package://gs_test/meshes/foot.stl", "package://gs_test/meshes/sole.stl", 0}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY(!r.robot);
    QVERIFY2(r.refusal.contains("foot \"l_foot\": the sole cannot be placed below the ankle \"l_ankle\""),
             qPrintable(r.refusal));
    QVERIFY2(r.refusal.contains(QStringLiteral("; mesh \"package://gs_test/meshes/sole.stl\" not found (tried ") +
                                QDir::cleanPath(dir.path() + "/gs_test/meshes/sole.stl")),
             qPrintable(r.refusal));
}

void TestUrdfHonest::meshNameCaseMismatch()
{
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkdir("meshes"));
    QVERIFY(QFile::copy(kDir + "meshes/foot.stl", dir.filePath("meshes/foot.stl")));
    const QString path =
        edited(dir, "meshfoot.urdf", {{"package://gs_test/meshes/foot.stl", "package://gs_test/meshes/foot.STL", 0}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QVERIFY(r.projection.legs[0].soleFromGeometry && r.projection.legs[1].soleFromGeometry);
    QVERIFY(std::abs(r.robot->biped.foot.toe - 0.08) < 1e-9);
    QCOMPARE(r.warnings,
             QStringList{QStringLiteral("mesh \"package://gs_test/meshes/foot.STL\" not found as spelt; %1 (the "
                                        "name's case differs) used: the only file that matches it ignoring case; "
                                        "correct the URDF's name or the file's")
                             .arg(QDir::cleanPath(dir.filePath("meshes/foot.stl")))});
    // Two files that match ignoring case: neither is guessed.
    QVERIFY(QFile::copy(kDir + "meshes/foot.stl", dir.filePath("meshes/FOOT.stl")));
    const UrdfImport two = importUrdf(path);
    QVERIFY(!two.robot);
    QVERIFY2(two.refusal.contains("; 2 files match it ignoring case: "), qPrintable(two.refusal));
}

void TestUrdfHonest::fullSizeEffortsFitTheRobotFile()
{
    // A full-size humanoid's 200 and 300 N m hip and knee were cut to 100 N m.
    QTemporaryDir dir;
    const QString path = edited(dir, "planar6.urdf",
                                {{"effort=\"2.5\" velocity=\"5.0\"", "effort=\"200\" velocity=\"5.0\"", 1},
                                 {"effort=\"2.5\" velocity=\"5.0\"", "effort=\"300\" velocity=\"5.0\"", 1},
                                 {"effort=\"1.5\" velocity=\"6.0\"", "effort=\"5000\" velocity=\"6.0\"", 1}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QCOMPARE(r.robot->calibration[0].stallTorque, 200.0);
    QCOMPARE(r.robot->calibration[1].stallTorque, 300.0);
    QCOMPARE(r.robot->calibration[2].stallTorque, 1000.0);
    QCOMPARE(warningWith(r, "l_ankle"),
             QStringLiteral("joint \"l_ankle\": <limit effort=\"5000\"> is 5000 N m, outside what a robot file takes "
                            "[0.01, 1000] N m: 1000 N m used; the simulation saturates the servo there and the "
                            "torque check flags the frames above it: the servo is weaker than the URDF says"));
    QCOMPARE(r.warnings.size(), 1);
}

void TestUrdfHonest::droppedTorsoComIsReportedWithItsEffect()
{
    // The pelvis COM 36 mm behind the hips: the file keeps its height only, the whole-body COM moves forward.
    QTemporaryDir dir;
    const QString path =
        edited(dir, "planar6.urdf", {{"<origin xyz=\"0.01 0 0.05\"/>", "<origin xyz=\"-0.036 0 0.05\"/>"}});
    QVERIFY(!path.isEmpty());
    const UrdfImport r = importUrdf(path);
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QVERIFY(std::abs(r.projection.comShift - 0.036 / 1.9) < 1e-12);
    QCOMPARE(
        warningWith(r, "COM offsets a robot file cannot represent"),
        QStringLiteral("COM offsets a robot file cannot represent are dropped (the torso's COM lies 36.0 mm behind "
                       "the hips, a robot file keeps its height only; leg segments' COMs are put on their axes): "
                       "the whole-body COM at the zero pose moves 18.9 mm forward, 16% of the sole's 120.0 mm; the "
                       "walk balances the imported robot, not the URDF's"));
    QVERIFY(importReportText(r).contains("(the whole-body COM moves 18.9 mm forward at the zero pose)"));
    const UrdfImport small = importUrdf(kDir + "planar6.urdf");  // 10 mm ahead: 5.3 mm back, under a tenth of the sole
    QVERIFY(small.robot && small.warnings.isEmpty());
    QVERIFY(std::abs(small.projection.comShift + 0.01 / 1.9) < 1e-12);
}

void TestUrdfHonest::fullSizeRobotImportsWithEveryWarning()
{
    // tests/data/urdf/fullsize.urdf: 59 kg, 200-300 N m, the torso's COM 36 mm behind the hips.
    const UrdfImport r = importUrdf(kDir + "fullsize.urdf");
    QVERIFY2(r.robot, qPrintable(r.refusal));
    const BipedDescription& b = r.robot->biped;
    QVERIFY(std::abs(b.torso.mass + 2 * (b.thigh.mass + b.shank.mass + b.foot.mass) - 59.0) < 1e-9);
    QVERIFY(std::abs(b.thigh.length - 0.42) < 1e-12 && std::abs(b.foot.toe - 0.15) < 1e-12);
    QCOMPARE(r.robot->calibration[0].stallTorque, 200.0);
    QCOMPARE(r.robot->calibration[1].stallTorque, 300.0);
    QCOMPARE(r.robot->calibration[2].stallTorque, 150.0);
    QCOMPARE(r.robot->calibration[4].maxSpeed, 8.0);
    QCOMPARE(r.frozen.size(), 4);
    QCOMPARE(r.warnings.size(), 1);
    QVERIFY2(r.warnings.front().contains("the torso's COM lies 36.0 mm behind the hips") &&
                 r.warnings.front().contains("moves 23.8 mm forward, 11% of the sole's 220.0 mm"),
             qPrintable(r.warnings.front()));
}

QTEST_GUILESS_MAIN(TestUrdfHonest)
#include "tst_urdfhonest.moc"
