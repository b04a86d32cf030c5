// The window's menus, tool bars and layout per mode (mainwindow.h): which docks each mode shows, where, and how
// large. The IK playground shows what a solve needs (the swarm's settings, the joint limits, the convergence), the
// gait designer what the walk needs (its parameters, the robot, the keyframes, the plots, the quality and physics
// reports). Each mode keeps the layout the user gave it; View > Reset layout puts the mode's default back.

#include "mainwindow.h"

#include "exportdialog.h"
#include "jointlimitsmodel.h"
#include "settings.h"
#include "timeline.h"
#include "tunedialog.h"

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabBar>
#include <QToolBar>

namespace gs {

namespace {

struct DockGroup {
    Qt::DockWidgetArea area;
    std::vector<const char*> tabs;  ///< object names, the first raised
    double share;                   ///< of the window's width (sides) or height (bottom)
};

std::vector<DockGroup> defaultLayout(DesignMode mode)
{
    if (mode == DesignMode::Ik)
        return {{Qt::RightDockWidgetArea, {"psoDock", "limitsDock", "linkDock", "historyDock"}, 0.28},
                {Qt::BottomDockWidgetArea, {"convergenceDock"}, 0.27}};
    return {{Qt::RightDockWidgetArea, {"gaitDock", "robotDock", "keyframesDock", "limitsDock"}, 0.28},
            {Qt::LeftDockWidgetArea, {"physicsDock", "qualityDock", "historyDock", "linkDock"}, 0.25},
            {Qt::BottomDockWidgetArea, {"plotsDock"}, 0.36}};
}

QString modeKey(DesignMode mode) { return mode == DesignMode::Ik ? QStringLiteral("ik") : QStringLiteral("gait"); }

}  // namespace

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addActions({m_new, m_open});
    file->addAction(tr("Import &URDF…"), this, &MainWindow::importUrdf);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    connect(m_settings, &Settings::recentFilesChanged, this, &MainWindow::syncRecent);
    syncRecent();
    file->addSeparator();
    file->addActions({m_save, m_saveAs, m_export});
    file->addAction(tr("Export for the &controller…"), this,
                    [this] {  // the dialog closes on writing: the window says where it went
                        const QString written = ExportDialog::openFor(m_walk->gait(), m_model->filePath(), this);
                        if (!written.isEmpty())
                            statusBar()->showMessage(written, 10000);
                    })
        ->setObjectName(QStringLiteral("exportForController"));
    file->addSeparator();
    file->addAction(m_quit);
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addActions({m_undo, m_redo});
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addActions({m_ikMode, m_gaitMode});
    view->addSeparator();
    view->addActions({m_fit, m_showLimits, m_showWorkspace, m_showSwarm});
    view->addSeparator();
    m_resetLayoutAction = view->addAction(tr("Reset &layout"), this, &MainWindow::resetLayout);
    m_resetLayoutAction->setStatusTip(tr("This mode's panels back in their default places and sizes"));
    view->addSeparator();
    m_viewMenuDocks = view;
    QMenu* solve = menuBar()->addMenu(tr("&Solve"));
    solve->addActions({m_solve, m_live, m_step, m_run, m_pause, m_reset, m_cancel, m_trace, m_comGoal, m_play});
    solve->addSeparator();
    solve->addAction(m_physics);
    solve->addAction(tr("&Tune the walk…"), this, [this] {  // one dialog, kept while the window lives
        auto* tuner = findChild<TuneDialog*>();
        if (!tuner)
            tuner = new TuneDialog(m_walk, this);
        tuner->show();
        tuner->raise();
        tuner->activateWindow();
    });
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard shortcuts"), QKeySequence::HelpContents, this, &MainWindow::showShortcuts);
    help->addAction(tr("&About GaitSwarm"), this, [this] {
        QMessageBox::about(this, tr("About GaitSwarm"),
                           tr("<b>GaitSwarm</b> %1<br>A gait designer for small biped robots: inverse kinematics by an "
                              "inertia-weight particle swarm (IK-PSO, Rokbani and Alimi, 2012).")
                               .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::buildToolBars()
{
    QToolBar* modes = addToolBar(tr("Mode"));
    modes->setObjectName(QStringLiteral("modeBar"));
    modes->addActions({m_ikMode, m_gaitMode});
    QToolBar* ik = addToolBar(tr("IK playground"));
    ik->setObjectName(QStringLiteral("ikBar"));
    m_chain = new QComboBox;
    m_chain->setObjectName(QStringLiteral("chain"));
    m_chain->addItem(tr("Robot leg"), int(IkChain::RobotLeg));
    m_chain->addItem(tr("Free arm (Fig. 5)"), int(IkChain::FreeArm));
    m_chain->addItem(tr("Swing leg (Fig. 6)"), int(IkChain::SwingLeg));
    m_chain->setToolTip(tr("What the IK playground solves"));
    connect(m_chain, &QComboBox::activated, this,
            [this](int i) { m_ik->setChain(IkChain(m_chain->itemData(i).toInt())); });
    ik->addWidget(m_chain);
    ik->addActions({m_comGoal, m_solve, m_live, m_step, m_run, m_pause, m_reset, m_cancel});
    ik->addSeparator();
    m_tracePath = new QComboBox;
    m_tracePath->addItems({tr("swing arc"), tr("straight line")});
    m_tracePath->setToolTip(tr("The trace's path: from behind the stance foot to the target"));
    m_tracePoints = new QSpinBox;
    m_tracePoints->setRange(2, 200);
    m_tracePoints->setValue(12);
    m_tracePoints->setSuffix(tr(" poses"));
    ik->addWidget(m_tracePath);
    ik->addWidget(m_tracePoints);
    ik->addAction(m_trace);
    m_ikBar = ik;
    QToolBar* view = addToolBar(tr("View"));
    view->setObjectName(QStringLiteral("viewBar"));
    view->addActions({m_fit, m_showLimits, m_showWorkspace, m_showSwarm});
    // The walk's own: shown in the gait designer only (Solve > Try in physics works in both modes).
    m_walkBar = addToolBar(tr("Walk"));
    m_walkBar->setObjectName(QStringLiteral("walkBar"));
    m_walkBar->addAction(m_physics);
}

void MainWindow::applyDefaultLayout(DesignMode mode)
{
    const QList<QDockWidget*> docks = findChildren<QDockWidget*>();
    for (QDockWidget* d : docks)
        removeDockWidget(d);  // hidden, and out of every tab group
    QList<QDockWidget*> sides, bottoms;
    QList<int> widths, heights;
    for (const DockGroup& g : defaultLayout(mode)) {
        QDockWidget* first = nullptr;
        for (const char* name : g.tabs) {
            auto* d = findChild<QDockWidget*>(QLatin1String(name));
            addDockWidget(g.area, d);
            d->show();
            if (first)
                tabifyDockWidget(first, d);
            else
                first = d;
        }
        first->raise();
        const bool bottom = g.area == Qt::BottomDockWidgetArea;
        (bottom ? bottoms : sides).push_back(first);
        (bottom ? heights : widths).push_back(int(g.share * (bottom ? height() : width())));
    }
    // The other mode's docks stay in the layout, hidden: saveState() then records them as hidden, and restoring
    // this mode's state later hides them again (a dock missing from a state is left where it is, shown).
    for (QDockWidget* d : docks)
        if (dockWidgetArea(d) == Qt::NoDockWidgetArea) {
            addDockWidget(Qt::LeftDockWidgetArea, d);
            d->hide();
        }
    resizeDocks(sides, widths, Qt::Horizontal);
    resizeDocks(bottoms, heights, Qt::Vertical);
    syncModeWidgets(mode);
}

void MainWindow::syncModeWidgets(DesignMode mode)
{
    // Nothing of one mode in the other: the playground's tool bar, the walk's tool bar and its timeline.
    m_ikBar->setVisible(mode == DesignMode::Ik);
    m_walkBar->setVisible(mode == DesignMode::Gait);
    m_timeline->setVisible(mode == DesignMode::Gait);
    syncJointTable();
}

void MainWindow::syncJointTable()
{
    // The joints of what is solved: the walk's robot, or the playground's chain.
    const IkChain chain = m_ik->chain();
    const bool biped = m_model->project().robot.type == RobotType::Biped;
    if (m_model->mode() == DesignMode::Gait || chain == IkChain::RobotLeg) {
        m_limits->showJoints();
    } else if (chain == IkChain::SwingLeg && biped) {
        m_limits->showJoints({0, 1});  // the robot's hip and knee, which the swing leg uses
    } else {
        std::vector<JointSpec> fixed;  // the free arm's (or a stand-in leg's): not the robot's, not editable
        if (const auto model = m_ik->model())
            for (const JointInfo& j : model->joints())
                fixed.push_back({j.name, j.minRad, j.maxRad});
        m_limits->showJoints({}, fixed);
    }
}

void MainWindow::switchLayout(DesignMode to)
{
    if (m_layoutShown)
        m_layouts[int(m_layoutMode)] = saveState();
    m_layoutMode = to;
    m_layoutShown = true;
    if (m_layouts[int(to)].isEmpty() || !restoreState(m_layouts[int(to)]))
        applyDefaultLayout(to);
    syncModeWidgets(to);
}

void MainWindow::resetLayout()
{
    m_layouts[int(m_model->mode())].clear();
    applyDefaultLayout(m_model->mode());
}

void MainWindow::loadLayouts()
{
    for (const DesignMode mode : {DesignMode::Ik, DesignMode::Gait})
        m_layouts[int(mode)] = m_settings->layoutState(modeKey(mode));
}

void MainWindow::saveLayouts()
{
    m_layouts[int(m_layoutMode)] = saveState();
    for (const DesignMode mode : {DesignMode::Ik, DesignMode::Gait})
        m_settings->setLayoutState(modeKey(mode), m_layouts[int(mode)]);
}

void MainWindow::hideEmptyTabBars()
{
    // Qt's main-window layout (6.4) can leave the tab bar of a dock group it dissolved shown, with no tab, where the
    // group was while it was being built: at 1366x768 over the left group's first tabs, taking their clicks on some
    // starts and not on others (the bars' stacking order varies). A dock tab bar with no tab serves nothing; Qt
    // shows the bars it uses again at its next layout pass.
    for (QTabBar* bar : findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
        if (bar->count() == 0 && !bar->isHidden())
            bar->hide();
}

bool MainWindow::event(QEvent* e)
{
    const bool done = QMainWindow::event(e);  // a layout request or a resize: the docks are laid out by now
    if (e->type() == QEvent::LayoutRequest || e->type() == QEvent::Resize || e->type() == QEvent::Show)
        hideEmptyTabBars();
    return done;
}

void MainWindow::showEvent(QShowEvent* e)
{
    QMainWindow::showEvent(e);
    if (!m_firstShow)
        return;
    m_firstShow = false;
    if (m_layouts[int(m_layoutMode)].isEmpty())
        applyDefaultLayout(m_layoutMode);  // again, at the size the window is shown at
}

}  // namespace gs
