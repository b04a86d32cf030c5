// File > Import URDF...'s dialog with real widgets (offscreen): the detected mapping in its combos, a refused URDF
// shown but not importable, a joint chosen in a combo re-importing with it, and re-importing into a project.

#include "io/projectfile.h"
#include "io/projectsizing.h"
#include "io/robotfile.h"
#include "urdfimportdialog.h"
#include "urdfpreview.h"

#include <QComboBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTest>

using namespace gs;

namespace {
const QString kDir = QStringLiteral(GAITSWARM_TEST_DATA "/urdf/");
}

class TestUrdfDialog : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void showsTheDetectedMapping();
    void aRefusalCannotBeImported();
    void aComboChoiceReimports();
    void reimportKeepsTheGait();
    void aNewProjectGetsAWalkSizedToTheRobot();
};

void TestUrdfDialog::showsTheDetectedMapping()
{
    UrdfImportDialog d(kDir + "biped12.urdf");
    d.show();
    QVERIFY(QTest::qWaitForWindowExposed(&d));
    QVERIFY(d.importButton()->isEnabled());
    QCOMPARE(d.jointBox(0)->currentText(), QStringLiteral("l_hip_pitch"));
    QCOMPARE(d.jointBox(5)->currentText(), QStringLiteral("r_ankle_pitch"));
    QCOMPARE(d.jointBox(0)->count(), 16);  // every revolute joint of the URDF, arms and rolls included
    QVERIFY(d.report()->toPlainText().contains(QStringLiteral("Warning: the ankle ranges differ")));
    // The preview draws both robots: some pixels are neither the background nor the same colour everywhere.
    const QImage shot = d.findChild<UrdfPreview*>()->grab().toImage();
    int drawn = 0;
    for (int y = 0; y < shot.height(); y += 2)
        for (int x = 0; x < shot.width(); x += 2)
            drawn += shot.pixel(x, y) != shot.pixel(0, 0);
    QVERIFY(drawn > 100);
}

void TestUrdfDialog::aRefusalCannotBeImported()
{
    UrdfImportDialog d(kDir + "robot.urdf.xacro");
    d.show();
    QVERIFY(!d.importButton()->isEnabled());
    QVERIFY(d.report()->toPlainText().contains(QStringLiteral("expand it first")));
    QVERIFY(!d.jointBox(0)->isEnabled());
}

void TestUrdfDialog::aComboChoiceReimports()
{
    UrdfImportDialog d(kDir + "twopitch.urdf");  // its left knee turns about x: refused until it is named
    d.show();
    QVERIFY(QTest::qWaitForWindowExposed(&d));
    QVERIFY(!d.importButton()->isEnabled());
    QVERIFY(d.report()->toPlainText().contains(QStringLiteral("has 2 pitch joint(s)")));
    QComboBox* knee = d.jointBox(1);
    knee->setFocus();
    QTest::keyClicks(knee, QStringLiteral("l_k"));
    QCOMPARE(knee->currentText(), QStringLiteral("l_knee"));
    QTRY_VERIFY(d.importButton()->isEnabled());
    QCOMPARE(d.result().projection.joints[1].urdfJoint, QStringLiteral("l_knee"));
    QVERIFY(d.result().projection.joints[1].why.startsWith(QStringLiteral("--map")));
    QCOMPARE(d.jointBox(0)->currentText(), QStringLiteral("l_hip"));
    QTest::mouseClick(d.importButton(), Qt::LeftButton);
    QCOMPARE(d.result().robot.has_value(), true);
    QCOMPARE(d.result().robot->name, QStringLiteral("twopitch"));
}

void TestUrdfDialog::reimportKeepsTheGait()
{
    const UrdfImport a = importUrdf(kDir + "planar6.urdf"), b = importUrdf(kDir + "meshfoot.urdf");
    QVERIFY(a.robot && b.robot);
    Project p = defaultProject();
    QVERIFY(!UrdfImportDialog::reimported(p, *a.robot));  // the built-in robot came from no URDF
    p.robot = *a.robot;
    p.gait.steps = 7;
    RobotDescription changed = *a.robot;
    changed.biped.thigh.length = 0.11;
    const auto again = UrdfImportDialog::reimported(p, changed);
    QVERIFY(again);
    QCOMPARE(again->gait.steps, 7);
    QCOMPARE(again->robot.biped.thigh.length, 0.11);
    QVERIFY(!UrdfImportDialog::reimported(p, *b.robot));  // another URDF: a new project
}

void TestUrdfDialog::aNewProjectGetsAWalkSizedToTheRobot()
{
    // The full-size robot (a 59 kg humanoid's numbers): the built-in walk's 0.3 m robot's settings scaled to its
    // legs, the note saying so; re-importing the project's own URDF keeps what the user set.
    const UrdfImport full = importUrdf(kDir + "fullsize.urdf");
    QVERIFY2(full.robot, qPrintable(full.refusal));
    const UrdfImportDialog::ImportedProject fresh = UrdfImportDialog::importedProject(defaultProject(), *full.robot);
    QVERIFY(fresh.isNew);
    QCOMPARE(fresh.project.robot, *full.robot);
    const double scale = legLength(full.robot->biped) / legLength(defaultRobot().biped);
    QVERIFY(scale > 2.0);
    QCOMPARE(fresh.project.gait, projectSizedTo(*full.robot).project.gait);
    QVERIFY(fresh.project.gait.comHeight > 2.0 * defaultProject().gait.comHeight);
    QCOMPARE(fresh.project.gait.stepLength, defaultProject().gait.stepLength * scale);
    QVERIFY(fresh.project.gait.period > defaultProject().gait.period);
    QVERIFY2(!fresh.note.isEmpty(), "the note says what was scaled");
    Project mine = fresh.project;
    mine.gait.steps = 9;
    const UrdfImportDialog::ImportedProject again = UrdfImportDialog::importedProject(mine, *full.robot);
    QVERIFY(!again.isNew);
    QCOMPARE(again.project.gait.steps, 9);
    QVERIFY(again.note.isEmpty());
}

QTEST_MAIN(TestUrdfDialog)
#include "tst_urdfdialog.moc"
