// The designer's robot panel on a real pseudo-terminal: connect, play the walk, the emergency stop, live mode, and
// a capture shown in the window's IK playground.

#include "mainwindow.h"
#include "robotlinkpanel.h"
#include "support/designerparts.h"
#include "support/fakeservo.h"
#include "support/pty.h"

#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

#include <cmath>

using namespace gs;

namespace {
/// Every complete "t,q1,...,q6" line the robot received, as numbers (degrees after t).
std::vector<std::vector<double>> lines(const QByteArray& bytes)
{
    std::vector<std::vector<double>> out;
    for (const QByteArray& line : bytes.split('\n')) {
        const QList<QByteArray> f = line.trimmed().split(',');
        if (f.size() != 7)
            continue;
        std::vector<double> v;
        for (const QByteArray& x : f)
            v.push_back(x.toDouble());
        out.push_back(v);
    }
    return out;
}

bool settle(const DesignerParts& doc)
{
    return QTest::qWaitFor(
        [&] { return !doc.ik->solving() && !doc.walk->generating() && doc.walk->gait().has_value(); }, 20000);
}

/// The AX-12 counts of pose q through the robot's calibration (the formula retyped: (offset + direction x q) x
/// 1023 / 300, rounded half away from zero), per calibrated servo ID.
void standAt(test::FakeServo& fake, const RobotDescription& r, const Eigen::VectorXd& q)
{
    for (const ServoCalibration& c : r.calibration) {
        const int j = c.joint == QLatin1String("left_hip")     ? 0
                      : c.joint == QLatin1String("left_knee")  ? 1
                      : c.joint == QLatin1String("left_ankle") ? 2
                      : c.joint == QLatin1String("right_hip")  ? 3
                      : c.joint == QLatin1String("right_knee") ? 4
                                                               : 5;
        fake.setPosition(c.servoId, int(std::round((c.offsetRad + c.direction * q[j]) * 180 / M_PI * 1023 / 300)));
    }
}

/// Answers the next message box with `button` once it is up.
void answerNextMessageBox(QMessageBox::StandardButton button, bool* asked)
{
    QTimer::singleShot(20, [button, asked] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box)
            return answerNextMessageBox(button, asked);
        *asked = true;
        box->button(button)->click();
    });
}

/// A window that closes the way the designer's main window does: the link panel decides first.
class Host : public QWidget {
public:
    RobotLinkPanel* panel = nullptr;

protected:
    void closeEvent(QCloseEvent* e) override
    {
        if (panel && !panel->confirmClose())
            e->ignore();
        else
            e->accept();
    }
};
}  // namespace

class TestLinkPanel : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void playsTheWalkAndStopsOnTheButton()
    {
        test::Pty pty;
        QVERIFY(pty.ok());
        DesignerSession doc;
        doc.walk->regenerate();
        QVERIFY(settle(doc));
        RobotLinkPanel panel(doc.walk);
        panel.show();
        panel.port()->setCurrentText(pty.slavePath());
        panel.protocol()->setCurrentText(QStringLiteral("text"));
        QTest::mouseClick(panel.connectButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::Idle, 5000);
        QVERIFY(panel.playButton()->isEnabled());
        QTest::mouseClick(panel.playButton(), Qt::LeftButton);
        // Read until the robot has had about half of the walk, then press the big red button.
        const std::vector<GaitFrame>& frames = doc.walk->gait()->frames;
        QByteArray got;
        QElapsedTimer t;
        t.start();
        while (lines(got).size() < frames.size() / 2 && t.elapsed() < 20000) {
            got += pty.read(20);
            QApplication::processEvents();
        }
        QVERIFY(lines(got).size() >= frames.size() / 2);
        QTest::mouseClick(panel.emergencyButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::EmergencyStopped, 2000);
        QVERIFY(panel.stateText().contains(QLatin1String("emergency")));
        // What arrived is the walk: some received line carries frame 100's angles, in degrees (3 decimals kept).
        const GaitFrame& f = frames[100];
        bool found = false;
        for (const std::vector<double>& l : lines(got)) {
            bool same = true;
            for (int j = 0; j < 6; ++j)
                same = same && std::abs(l[size_t(j) + 1] - f.angles[j] * 180 / M_PI) < 2e-3;
            found = found || same;
        }
        QVERIFY(found);
        QVERIFY(panel.log()->toPlainText().contains(QLatin1String("EMERGENCY STOP")));
        // Live mode: a pose set while live reaches the wire.
        panel.liveBox()->setChecked(true);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::Live, 5000);
        const Eigen::VectorXd live = frames[200].angles;
        panel.setLivePose(live);
        QByteArray more;
        bool seen = false;
        t.restart();
        while (!seen && t.elapsed() < 5000) {
            more += pty.read(20);
            QApplication::processEvents();
            for (const std::vector<double>& l : lines(more)) {
                bool same = true;
                for (int j = 0; j < 6; ++j)
                    same = same && std::abs(l[size_t(j) + 1] - live[j] * 180 / M_PI) < 2e-3;
                seen = seen || same;
            }
        }
        QVERIFY(seen);
        panel.liveBox()->setChecked(false);
        QTest::mouseClick(panel.connectButton(), Qt::LeftButton);  // disconnect
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::Closed, 5000);
    }

    void disconnectWhilePlayingRampsOutAndKeepsTorque()
    {
        // The built-in robot's AX-12s on a pty; Disconnect while the walk plays: the robot is brought to the exit
        // pose (the walk's first frame), the port closes, and torque is never cut (no Torque Enable 0 on the wire).
        DesignerSession doc;
        doc.walk->regenerate();
        QVERIFY(settle(doc));
        const RobotDescription robot = doc.model->project().robot;
        test::Pty pty;
        test::FakeServo fake(pty, LinkProtocol::Dxl1);
        standAt(fake, robot, doc.walk->gait()->frames.front().angles);
        fake.start();
        RobotLinkPanel panel(doc.walk);
        panel.show();
        panel.port()->setCurrentText(pty.slavePath());
        panel.protocol()->setCurrentText(QStringLiteral("dxl1"));
        QTest::mouseClick(panel.connectButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::Idle, 5000);
        QTest::mouseClick(panel.playButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::Playing, 5000);
        QTest::qWait(300);
        QVERIFY(panel.connectButton()->isEnabled());
        QCOMPARE(panel.connectButton()->text(), QStringLiteral("Disconnect"));
        QTest::mouseClick(panel.connectButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::Closed, 10000);
        QTest::qWait(30);
        fake.stop();
        const QByteArray all = fake.all();
        QVERIFY(!all.contains(QByteArray::fromHex("FFFFFE04031800E2")));  // Write 24 = 0, broadcast
        // The last Sync Write (FF FF FE LEN 83 1E 02, then ID lo hi per servo) is the exit pose.
        const qsizetype last = all.lastIndexOf(QByteArray::fromHex("FFFFFE"));
        QVERIFY(last >= 0 && quint8(all[last + 4]) == 0x83);
        const Eigen::VectorXd& exit = doc.walk->gait()->frames.front().angles;
        for (int i = 0; i < 6; ++i) {
            const ServoCalibration& c = robot.calibration[size_t(i)];
            const int counts = quint8(all[last + 7 + 3 * i + 1]) | (quint8(all[last + 7 + 3 * i + 2]) << 8);
            const double want = std::round((c.offsetRad + c.direction * exit[i]) * 180 / M_PI * 1023 / 300);
            QCOMPARE(double(counts), want);
        }
        QVERIFY(panel.log()->toPlainText().contains(QLatin1String("the normal stop first")));
    }

    void captureInTheWindowShowsThePoseInThePlayground()
    {
        // Capture in the designer: the robot's present pose (AX-12 counts on a pty) becomes the IK playground's
        // result, the window switches to the playground, and the target moves to where that pose puts the foot.
        MainWindow w(false);
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        doc.model->setMode(DesignMode::Gait);
        const RobotDescription robot = doc.model->project().robot;
        Eigen::VectorXd pose(6);
        pose << 20, -75, 12, -30, -5, -44;
        pose *= M_PI / 180;
        test::Pty pty;
        test::FakeServo fake(pty, LinkProtocol::Dxl1);
        standAt(fake, robot, pose);
        fake.start();
        RobotLinkPanel* panel = w.linkPanel();
        panel->port()->setCurrentText(pty.slavePath());
        panel->protocol()->setCurrentText(QStringLiteral("dxl1"));
        panel->connectOrDisconnect();
        QTRY_COMPARE_WITH_TIMEOUT(panel->streamer()->state(), LinkState::Idle, 5000);
        panel->capture();
        QTRY_VERIFY_WITH_TIMEOUT(doc.model->mode() == DesignMode::Ik, 5000);
        QCOMPARE(doc.ik->chain(), IkChain::RobotLeg);
        QVERIFY(doc.ik->result().has_value());
        const Eigen::VectorXd& q = doc.ik->result()->angles;
        for (int j = 0; j < 6; ++j)  // within half an AX-12 count (300/1023 degrees)
            QVERIFY2(std::abs(q[j] - pose[j]) * 180 / M_PI <= 0.5 * 300.0 / 1023 + 1e-9,
                     qPrintable(QString::number(j)));
        const auto model = doc.ik->model();
        const Eigen::Vector2d foot = model->pose(q).point(*model, QStringLiteral("swing_foot"));
        QVERIFY((doc.ik->target() - foot).norm() < 1e-12);
        panel->connectOrDisconnect();
        QTRY_COMPARE_WITH_TIMEOUT(panel->streamer()->state(), LinkState::Closed, 5000);
    }

    void closingTheWindowWhileStreamingAsksAndStopsNormally()
    {
        test::Pty pty;
        DesignerSession doc;
        doc.walk->regenerate();
        QVERIFY(settle(doc));
        Host host;
        auto* panel = new RobotLinkPanel(doc.walk, &host);
        host.panel = panel;
        host.show();
        panel->port()->setCurrentText(pty.slavePath());
        panel->protocol()->setCurrentText(QStringLiteral("text"));
        QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel->streamer()->state(), LinkState::Idle, 5000);
        QTest::mouseClick(panel->playButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(panel->isStreaming(), 5000);
        // Cancel: nothing changes, the window stays.
        bool asked = false;
        answerNextMessageBox(QMessageBox::Cancel, &asked);
        QVERIFY(!host.close());
        QVERIFY(asked);
        QVERIFY(host.isVisible());
        QVERIFY(panel->isStreaming());
        // Yes: the normal stop (ramp to the exit pose), the port closes, then the window closes by itself.
        asked = false;
        answerNextMessageBox(QMessageBox::Yes, &asked);
        QVERIFY(!host.close());
        QVERIFY(asked);
        QByteArray got;
        QElapsedTimer t;
        t.start();
        while (host.isVisible() && t.elapsed() < 15000) {
            got += pty.read(10);
            QApplication::processEvents();
        }
        QVERIFY(!host.isVisible());
        QCOMPARE(panel->streamer()->state(), LinkState::Closed);
        const QString log = panel->log()->toPlainText();
        QVERIFY2(log.contains(QLatin1String("stopped")) && !log.contains(QLatin1String("EMERGENCY")), qPrintable(log));
        // The last line the robot got is the exit pose: the walk's first frame.
        const std::vector<std::vector<double>> received = lines(got);
        QVERIFY(!received.empty());
        const Eigen::VectorXd& exit = doc.walk->gait()->frames.front().angles;
        for (int j = 0; j < 6; ++j)
            QVERIFY(std::abs(received.back()[size_t(j) + 1] - exit[j] * 180 / M_PI) < 2e-3);
    }

    void aFlaggedWalkPlaysOnlyWhenConfirmed()
    {
        // The flagged walk (0.1 s steps of 0.5 m, 0.2 m lift): most frames neither converge nor stay stable.
        DesignerSession doc;
        Project project = doc.model->project();
        project.gait.period = 0.1;
        project.gait.stepLength = 0.5;
        project.gait.liftHeight = 0.2;
        doc.model->setProject(project);
        QVERIFY(settle(doc));
        QVERIFY(!doc.walk->gait()->quality.ok());
        test::Pty pty;
        RobotLinkPanel panel(doc.walk);
        panel.show();
        panel.port()->setCurrentText(pty.slavePath());
        panel.protocol()->setCurrentText(QStringLiteral("text"));
        QTest::mouseClick(panel.connectButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::Idle, 5000);
        bool asked = false;
        answerNextMessageBox(QMessageBox::Cancel, &asked);
        QTest::mouseClick(panel.playButton(), Qt::LeftButton);
        QVERIFY(asked);
        QTest::qWait(200);
        QCOMPARE(panel.streamer()->state(), LinkState::Idle);
        QVERIFY(panel.log()->toPlainText().contains(QLatin1String("not played: the walk is flagged")));
        QVERIFY(pty.read(50).isEmpty());  // nothing was sent
        asked = false;
        answerNextMessageBox(QMessageBox::Yes, &asked);
        QTest::mouseClick(panel.playButton(), Qt::LeftButton);
        QVERIFY(asked);
        QTRY_VERIFY_WITH_TIMEOUT(panel.isStreaming(), 5000);
        QTest::mouseClick(panel.emergencyButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.streamer()->state(), LinkState::EmergencyStopped, 2000);
    }

    void aPortThatDoesNotExistIsLoggedNotShownAsADialog()
    {
        DesignerSession doc;
        RobotLinkPanel panel(doc.walk);
        panel.port()->setCurrentText(QStringLiteral("/dev/no-such-port"));
        QTest::mouseClick(panel.connectButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(panel.log()->toPlainText().contains(QLatin1String("error")), 5000);
        QVERIFY(panel.streamer()->state() == LinkState::Closed || panel.streamer()->state() == LinkState::Failed);
        QCOMPARE(panel.connectButton()->text(), QStringLiteral("Connect"));
    }
};

QTEST_MAIN(TestLinkPanel)
#include "tst_linkpanel.moc"
