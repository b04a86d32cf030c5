// File > Export for the controller…: the dialog driven by keys and clicks (offscreen): the preview follows the
// choices, a refusal is said and disables Export, Export writes exactly what the exporter makes; and the main
// window's File menu has the entry.

#include "export-support/exportsupport.h"
#include "exportdialog.h"
#include "mainwindow.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace gs;

class TestExportDialog : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void previewFollowsTheChoicesAndExportWrites()
    {
        const Gait gait = test::builtInWalk(test::pwmRobot());
        ExportDialog d(gait, QStringLiteral("walk.json"));
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        const auto preview = [&] { return d.preview()->toPlainText(); };
        // c-header on pwm: the header's first lines, no more than the preview's 40.
        QVERIFY(preview().startsWith(QStringLiteral("// walk.json for the robot")));
        QVERIFY(preview().contains(QStringLiteral("#define GS_FRAMES 465")));
        QCOMPARE(preview().split(u'\n').size(), ExportDialog::kPreviewLines);
        QVERIFY(!d.pwmDriver()->isEnabled());

        // Down on the format: arduino, with the Servo library; Down on the driver: the PCA9685 over Wire.
        d.format()->setFocus();
        QTest::keyClick(d.format(), Qt::Key_Down);
        QCOMPARE(d.format()->currentText(), QStringLiteral("arduino"));
        QVERIFY(preview().contains(QStringLiteral("#include <Servo.h>")));
        QVERIFY(d.pwmDriver()->isEnabled());
        QTest::keyClick(d.pwmDriver(), Qt::Key_Down);
        QVERIFY(preview().contains(QStringLiteral("#include <Wire.h>")));

        // A Maestro script of pwm values: refused, said, and Export off.
        QTest::keyClick(d.format(), Qt::Key_Down);
        QVERIFY(preview().startsWith(QStringLiteral("Nothing can be written")));
        QVERIFY(d.status()->text().contains(QStringLiteral("--protocol maestro")));
        QVERIFY(!d.exportButton()->isEnabled());
        // Maestro targets: too large for the Mini Maestro 24 until every 2nd frame is kept.
        QTest::keyClick(d.protocol(), Qt::Key_Up);
        QCOMPARE(d.protocol()->currentText(), QStringLiteral("maestro"));
        QVERIFY2(d.status()->text().contains(QStringLiteral("the mini-maestro-24 has 8192 bytes")),
                 qPrintable(d.status()->text()));
        QVERIFY(d.every()->isEnabled());
        QTest::keyClick(d.every(), Qt::Key_Up);
        QCOMPARE(d.every()->value(), 2);
        QVERIFY2(d.result().ok(), qPrintable(d.result().error));
        QVERIFY(preview().contains(QStringLiteral("# --every 2: 233 of 465 frames kept")));

        // The file: typed, then Export; what is written is what the exporter made (the .txt of a script).
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("walk.txt"));
        QVERIFY(!d.exportButton()->isEnabled());
        QTest::keyClicks(d.path(), path);
        QVERIFY(d.exportButton()->isEnabled());
        QTest::mouseClick(d.exportButton(), Qt::LeftButton);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), d.result().text);
        QCOMPARE(d.result().text, exportWalk(gait, gait.robot, d.request()).text);
        QVERIFY(d.result().text.contains("walk.json"));
        QVERIFY(d.status()->text().startsWith(QStringLiteral("Written ")));
    }

    void aFlaggedWalkIsExportedOnlyWhenTheUserSaysSo()
    {
        // What `stream` refuses without --force, the dialog asks about, as Robot link > Play does.
        Gait gait = test::builtInWalk(test::pwmRobot());
        gait.quality.framesNotConverged = 3;
        QVERIFY(!gait.quality.ok());
        ExportDialog d(gait, QStringLiteral("walk.json"));
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        QVERIFY2(d.status()->text().contains(QStringLiteral("This walk is flagged (3 frames not converged")),
                 qPrintable(d.status()->text()));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("walk.h"));
        QTest::keyClicks(d.path(), path);
        const auto answerWith = [&](QMessageBox::StandardButton button) {
            QString asked;
            QTimer::singleShot(0, &d, [&asked, button] {
                if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                    asked = box->text();
                    box->button(button)->click();
                }
            });
            QTest::mouseClick(d.exportButton(), Qt::LeftButton);
            return asked;
        };
        QVERIFY(answerWith(QMessageBox::Cancel).contains(QStringLiteral("Export it anyway?")));
        QVERIFY(!QFile::exists(path));
        QVERIFY(d.status()->text().startsWith(QStringLiteral("Not written: the walk is flagged")));
        QVERIFY(answerWith(QMessageBox::Yes).contains(QStringLiteral("3 of 465 frames did not converge")));
        QVERIFY(QFile::exists(path));
        QVERIFY(d.status()->text().startsWith(QStringLiteral("Written ")));
    }

    void mainWindowHasTheEntry()
    {
        MainWindow w(false);
        QAction* a = w.findChild<QAction*>(QStringLiteral("exportForController"));
        QVERIFY(a);
        QCOMPARE(a->text(), QStringLiteral("Export for the &controller…"));
        QVERIFY(w.menuBar()->actions().front()->menu()->actions().contains(a));  // in the File menu
        // Triggered once the walk exists: the dialog, on the document's walk.
        w.show();
        w.model()->setMode(DesignMode::Gait);
        QTRY_VERIFY_WITH_TIMEOUT(w.walk()->gait().has_value(), 20000);
        bool seen = false;
        ExportResult result;
        QString protocol;
        QTimer::singleShot(0, &w, [&] {
            if (auto* d = qobject_cast<ExportDialog*>(QApplication::activeModalWidget())) {
                seen = true;
                result = d->result();
                protocol = d->protocol()->currentText();
                d->reject();
            }
        });
        a->trigger();
        QVERIFY(seen);
        QCOMPARE(protocol, QStringLiteral("dxl1"));  // the built-in robot's AX-12 servos
        QVERIFY2(result.ok(), qPrintable(result.error));
        QVERIFY(result.text.startsWith("// The designer's walk for the robot"));
    }
};

QTEST_MAIN(TestExportDialog)
#include "tst_exportdialog.moc"
