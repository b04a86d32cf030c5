// The window at laptop and desktop sizes (offscreen): a layout per mode, the robot view's share of the height, no
// tab label elided, every tab switched by a click after a first start, the walk's plot panels at their least
// height, reports as tables with the verdict first, nothing of one mode drawn in the other, the joint table showing
// the chain's joints, View > Reset layout.

#include "gaitplots.h"
#include "jointlimitsmodel.h"
#include "mainwindow.h"
#include "qcustomplotinclude.h"
#include "reporttable.h"
#include "support/designerparts.h"
#include "timeline.h"

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QScreen>
#include <QScrollBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTabBar>
#include <QTest>
#include <QToolBar>

using namespace gs;

namespace {

bool settle(const DesignerParts& doc, int ms = 30000)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) {
        QApplication::processEvents(QEventLoop::AllEvents, 10);
        if (!doc.ik->solving() && !doc.walk->generating() && !doc.walk->simulating())
            return true;
    }
    return false;
}

/// Lets the docks' animations end and the layouts settle.
void letLayoutSettle()
{
    for (int i = 0; i < 5; ++i) {
        QTest::qWait(60);
        QApplication::processEvents();
    }
}

bool dockShown(const MainWindow& w, const char* name)
{
    const auto* d = w.findChild<QDockWidget*>(QLatin1String(name));
    return d && d->isVisible();
}

}  // namespace

class TestLayout : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void eachModeReadsWellAtItsSize_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("gait");
        for (const QSize s : {QSize(1366, 768), QSize(1920, 1080)})
            for (const bool gait : {false, true})
                QTest::addRow("%dx%d %s", s.width(), s.height(), gait ? "gait" : "ik") << s << gait;
    }
    void eachModeReadsWellAtItsSize()
    {
        QFETCH(QSize, size);
        QFETCH(bool, gait);
        MainWindow w(false);
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        if (gait)
            doc.model->setMode(DesignMode::Gait);
        QVERIFY(settle(doc));
        letLayoutSettle();
        QCOMPARE(w.size(), size);
        // The robot view: at least 45% of the window's height.
        QVERIFY2(w.view()->height() >= 0.45 * w.height(),
                 qPrintable(QStringLiteral("%1 of %2").arg(w.view()->height()).arg(w.height())));
        // No tab label elided: every visible tab as wide as its text, every bar's tabs inside it.
        int bars = 0;
        for (QTabBar* bar : w.findChildren<QTabBar*>()) {
            if (!bar->isVisible())
                continue;
            ++bars;
            int sum = 0;
            for (int i = 0; i < bar->count(); ++i) {
                const int text = bar->fontMetrics().horizontalAdvance(bar->tabText(i));
                QVERIFY2(bar->tabRect(i).width() >= text + 8,
                         qPrintable(QStringLiteral("\"%1\": %2 px for %3 px of text")
                                        .arg(bar->tabText(i))
                                        .arg(bar->tabRect(i).width())
                                        .arg(text)));
                sum += bar->tabRect(i).width();
            }
            QVERIFY2(sum <= bar->width(), qPrintable(bar->tabText(0)));
        }
        QVERIFY(bars >= (gait ? 2 : 1));  // the tab groups: right (and left, in the gait designer)
        // A layout per mode: what the mode needs, nothing of the other.
        for (const char* name : {"psoDock", "convergenceDock"})
            QVERIFY2(dockShown(w, name) == !gait, name);
        for (const char* name : {"gaitDock", "plotsDock", "physicsDock", "qualityDock", "keyframesDock"})
            QVERIFY2(dockShown(w, name) == gait, name);
        QCOMPARE(w.timeline()->isVisible(), gait);
        QCOMPARE(w.findChild<QToolBar*>(QStringLiteral("ikBar"))->isVisible(), !gait);
        QCOMPARE(w.findChild<QToolBar*>(QStringLiteral("walkBar"))->isVisible(), gait);
        // Every tool bar shown whole: no action behind the overflow button (»).
        for (QToolBar* bar : w.findChildren<QToolBar*>()) {
            if (!bar->isVisible())
                continue;
            for (QAction* a : bar->actions())
                if (a->isVisible() && !a->isSeparator())
                    QVERIFY2(bar->widgetForAction(a) && bar->widgetForAction(a)->isVisible(),
                             qPrintable(QStringLiteral("%1: \"%2\" behind the overflow button")
                                            .arg(bar->windowTitle(), a->text())));
        }
        if (!gait)
            return;
        // Each plot panel at least 90 px high (the panels scroll when they do not all fit).
        GaitPlots* plots = w.gaitPlots();
        plots->customPlot()->replot();
        for (int p = 0; p < GaitPlots::kPanelCount; ++p)
            if (plots->isPanelVisible(GaitPlots::Panel(p)))
                QVERIFY2(plots->axisRect(GaitPlots::Panel(p))->rect().height() >= GaitPlots::kMinPanelHeight,
                         qPrintable(QString::number(plots->axisRect(GaitPlots::Panel(p))->rect().height())));
    }

    /// A first start at a laptop's size (no saved settings), then Ctrl+2: a click on each tab of each dock tab bar,
    /// sent to the window where a person clicks (so whatever lies over the bar would take it), raises that tab's
    /// dock.
    void aClickOnEachTabShowsItsDock()
    {
        QSettings(QStringLiteral("GaitSwarm"), QStringLiteral("GaitSwarm")).clear();  // a first start
        MainWindow w;
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
        QCOMPARE(doc.model->mode(), DesignMode::Gait);
        QVERIFY(settle(doc));
        letLayoutSettle();
        for (QTabBar* bar : w.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))  // nothing of a dissolved group
            QVERIFY2(bar->isHidden() || bar->count() > 0,
                     qPrintable(QStringLiteral("an empty tab bar shown at %1,%2 %3x%4")
                                    .arg(bar->x())
                                    .arg(bar->y())
                                    .arg(bar->width())
                                    .arg(bar->height())));
        int clicks = 0;
        for (QTabBar* bar : w.findChildren<QTabBar*>()) {
            if (!bar->isVisible() || bar->parentWidget() != &w)
                continue;  // the docks' tab bars are the window's own children
            for (int i : {1, 2, 3, 0}) {
                if (i >= bar->count())
                    continue;
                QDockWidget* dock = nullptr;
                for (QDockWidget* d : w.findChildren<QDockWidget*>())
                    if (d->windowTitle() == bar->tabText(i))
                        dock = d;
                QVERIFY2(dock, qPrintable(bar->tabText(i)));
                const QPoint at = bar->mapTo(&w, bar->tabRect(i).center());
                QVERIFY2(w.childAt(at) == bar, qPrintable(QStringLiteral("\"%1\" covered by %2")
                                                              .arg(bar->tabText(i))
                                                              .arg(w.childAt(at)->metaObject()->className())));
                QTest::mouseClick(w.windowHandle(), Qt::LeftButton, {}, at);
                QTRY_COMPARE(bar->currentIndex(), i);
                QTRY_VERIFY2(dock->widget()->isVisible(), qPrintable(bar->tabText(i)));
                ++clicks;
            }
        }
        QCOMPARE(clicks, 8);  // four tabs left, four right
    }

    void theFirstWindowFitsTheScreen()
    {
        // A first start (no saved geometry) opens on the whole of a laptop's screen, never larger: 1280x800 would
        // hang off a 1366x768 screen and hide the playground's tool bar behind its overflow button.
        MainWindow w;  // the user's window (settings in the test's own location: none saved)
        const QSize screen = w.screen()->availableGeometry().size();
        QVERIFY2(w.width() <= screen.width() && w.height() <= screen.height(),
                 qPrintable(QStringLiteral("%1x%2 on %3x%4")
                                .arg(w.width())
                                .arg(w.height())
                                .arg(screen.width())
                                .arg(screen.height())));
        QCOMPARE(w.size(), QSize(1440, 900).boundedTo(screen));
    }

    /// The physics report: a table, the verdict first, wrapped to the dock's width (no horizontal scrollbar).
    void thePhysicsReportIsATableWithTheVerdictFirst()
    {
        MainWindow w(false);
        w.resize(1366, 768);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        doc.model->setMode(DesignMode::Gait);
        QVERIFY(settle(doc));
        letLayoutSettle();
        ReportTable* t = w.physicsTable();
        QVERIFY(t->item(0, 1)->text().contains(QLatin1String("Try in physics")));  // a message, the whole width
        QVERIFY(t->isColumnHidden(0));
        QVERIFY(t->rowHeight(0) >= t->fontMetrics().height());
        doc.walk->simulate();
        QVERIFY(settle(doc, 60000));
        QVERIFY(doc.walk->simulation());
        letLayoutSettle();
        QVERIFY(t->isVisible());
        QVERIFY(!t->isColumnHidden(0));
        QCOMPARE(t->item(0, 0)->text(), QStringLiteral("result"));
        QVERIFY2(t->item(0, 1)->text().startsWith(QLatin1String("ok")), qPrintable(t->item(0, 1)->text()));
        QVERIFY(t->rowCount() > 8);
        QVERIFY(!t->horizontalScrollBar()->isVisible());
        QVERIFY(t->columnViewportPosition(1) + t->columnWidth(1) <= t->viewport()->width());
        // Every row as high as its wrapped text needs at the width shown (none cut short with "..."): sizing the
        // rows again at this width changes none of them.
        std::vector<int> heights;
        for (int r = 0; r < t->rowCount(); ++r)
            heights.push_back(t->rowHeight(r));
        t->resizeRowsToContents();
        for (int r = 0; r < t->rowCount(); ++r)
            QVERIFY2(t->rowHeight(r) == heights[size_t(r)],
                     qPrintable(QStringLiteral("row \"%1\": %2 px shown, %3 px needed")
                                    .arg(t->item(r, 0)->text())
                                    .arg(heights[size_t(r)])
                                    .arg(t->rowHeight(r))));
        // Back in the playground: no ghost of the physics run over it.
        QVERIFY(w.view()->hasGhost());
        doc.model->setMode(DesignMode::Ik);
        QVERIFY(!w.view()->hasGhost());
    }

    /// The joint table lists the joints of what the playground solves.
    void theJointTableShowsTheChainsJoints()
    {
        MainWindow w(false);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        JointLimitsModel* m = w.jointLimits();
        const auto names = [m] {
            QStringList n;
            for (int r = 0; r < m->rowCount(); ++r)
                n << m->data(m->index(r, JointLimitsModel::Name)).toString();
            return n;
        };
        QCOMPARE(names(), QStringList({"hip", "knee", "ankle"}));
        doc.ik->setChain(IkChain::FreeArm);
        QCOMPARE(names(), QStringList({"shoulder", "elbow"}));
        QCOMPARE(m->data(m->index(0, JointLimitsModel::MaxDeg), Qt::EditRole).toDouble(), 180.0);
        QVERIFY(!(m->flags(m->index(0, JointLimitsModel::MaxDeg)) & Qt::ItemIsEditable));  // not the robot's
        doc.ik->setChain(IkChain::SwingLeg);
        QCOMPARE(names(), QStringList({"hip", "knee"}));
        QVERIFY(m->setData(m->index(1, JointLimitsModel::MinDeg), -120.0));  // the robot's knee, which it uses
        QVERIFY(settle(doc));
        QVERIFY(std::abs(doc.model->project().robot.biped.knee.minRad - (-120.0 * M_PI / 180)) < 1e-12);
        doc.model->setMode(DesignMode::Gait);  // the walk's robot: all its joints
        QCOMPARE(names(), QStringList({"hip", "knee", "ankle"}));
    }

    /// Each mode keeps the layout the user gave it; View > Reset layout puts the default back.
    void eachModeKeepsItsLayoutAndResetPutsTheDefaultBack()
    {
        MainWindow w(false);
        w.resize(1366, 768);
        w.show();
        const DesignerParts doc = partsOf(w);
        QVERIFY(settle(doc));
        doc.model->setMode(DesignMode::Gait);
        letLayoutSettle();
        w.findChild<QDockWidget*>(QStringLiteral("qualityDock"))->close();
        QVERIFY(!dockShown(w, "qualityDock"));
        doc.model->setMode(DesignMode::Ik);
        letLayoutSettle();
        QVERIFY(dockShown(w, "psoDock"));
        for (const char* name : {"gaitDock", "plotsDock", "physicsDock", "keyframesDock"})
            QVERIFY2(!dockShown(w, name), name);  // the walk's docks do not follow into the playground
        doc.model->setMode(DesignMode::Gait);
        letLayoutSettle();
        QVERIFY(!dockShown(w, "qualityDock"));  // as the user left it
        QVERIFY(dockShown(w, "plotsDock"));
        for (const char* name : {"psoDock", "convergenceDock"})
            QVERIFY2(!dockShown(w, name), name);
        w.resetLayout();
        letLayoutSettle();
        QVERIFY(!w.findChild<QDockWidget*>(QStringLiteral("qualityDock"))->isHidden());
    }
};

QTEST_MAIN(TestLayout)
#include "tst_layout.moc"
