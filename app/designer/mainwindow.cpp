#include "mainwindow.h"

#include "convergenceplot.h"
#include "gaitplots.h"
#include "gesture.h"
#include "jointlimitsmodel.h"
#include "keyframepanel.h"
#include "plaintext.h"
#include "projectpanel.h"
#include "qualitypanel.h"
#include "reporttable.h"
#include "robotlinkpanel.h"
#include "settings.h"
#include "timeline.h"
#include "torqueplot.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QScreen>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>
#include <QVBoxLayout>

namespace gs {

MainWindow::MainWindow(bool restoreLayout, QWidget* parent)
    : QMainWindow(parent)
    , m_model(new ProjectModel(this))
    , m_ik(new IkController(m_model, this))
    , m_walk(new WalkController(m_model, this))
    , m_view(new RobotView)
    , m_settings(new Settings(this))
    , m_dragGesture(newGesture())
{
    setObjectName(QStringLiteral("GaitSwarmMainWindow"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
    // The side panels run the window's full height; the plots sit under the view, between them.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    buildActions();
    connectActions();
    buildMenus();
    buildToolBars();
    buildDocks();

    buildStatusBar();
    wireControllers();

    if (!restoreLayout)
        resize(1280, 800);  // screenshots and tests: the same size on every machine
    else if (!restoreGeometry(m_settings->windowGeometry()))
        resize(QSize(1440, 900).boundedTo(screen()->availableGeometry().size()));  // a laptop's whole screen
    if (restoreLayout)
        loadLayouts();
    switchLayout(m_model->mode());
    m_limits->setRobot(m_model->project().robot);
    syncTitle();
    syncView();
    m_ik->solve();
    m_walk->regenerate();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildStatusBar()
{
    m_status = plainLabel();  // it quotes messages, and they quote names
    m_status->setObjectName(QStringLiteral("solveStatus"));
    m_cursor = plainLabel();
    m_progress = new QProgressBar;
    m_progress->setMaximumWidth(180);
    m_progress->setVisible(false);
    m_cancelGait = new QToolButton;
    m_cancelGait->setText(tr("Cancel"));
    m_cancelGait->setVisible(false);
    statusBar()->addWidget(m_status, 1);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancelGait);
    statusBar()->addPermanentWidget(m_cursor);
    connect(m_cancelGait, &QToolButton::clicked, m_walk, &WalkController::cancelGait);
}

void MainWindow::wireControllers()
{
    // What the model and the controllers report, into the view, the status bar and the title.
    connect(m_ik, &IkController::snapshotChanged, this, &MainWindow::syncView);
    connect(m_ik, &IkController::solveFinished, this, [this] {
        syncView();
        syncStatus();
    });
    connect(m_ik, &IkController::setupChanged, this, [this] {
        syncJointTable();
        syncView();
    });
    connect(m_ik, &IkController::targetChanged, this, &MainWindow::syncView);
    connect(m_ik, &IkController::solveStarted, this, &MainWindow::syncStatus);
    connect(m_walk, &WalkController::gaitStarted, this, [this] { m_progress->setValue(0); });
    connect(m_walk, &WalkController::gaitProgress, this, [this](int done, int total) {
        m_progress->setRange(0, total);
        m_progress->setValue(done);
        const bool long_ = total > 2000;  // only a long walk needs the bar and a cancel button
        m_progress->setVisible(long_ && done < total);
        m_cancelGait->setVisible(long_ && done < total);
    });
    connect(m_walk, &WalkController::gaitFinished, this, [this] {
        m_progress->setVisible(false);
        m_cancelGait->setVisible(false);
        syncGait();
    });
    connect(m_walk, &WalkController::currentFrameChanged, this, [this](int f) {
        m_timeline->setFrame(f);
        m_plots->setCurrentFrame(f);
        if (m_walk->gait() && f < int(m_walk->gait()->frames.size()))
            m_torques->setCurrentTime(m_walk->gait()->frames[size_t(f)].time);
        syncView();
    });
    connect(m_model, &ProjectModel::projectChanged, this, [this] {
        m_limits->setRobot(m_model->project().robot);
        syncTitle();
    });
    connect(m_model, &ProjectModel::modifiedChanged, this, &MainWindow::syncTitle);
    connect(m_model, &ProjectModel::filePathChanged, this, &MainWindow::syncTitle);
    connect(m_model, &ProjectModel::modeChanged, this, [this](DesignMode mode) {
        (mode == DesignMode::Ik ? m_ikMode : m_gaitMode)->setChecked(true);
        switchLayout(mode);
        m_view->setComVerticalOnly(mode == DesignMode::Gait);
        syncView();
        m_view->fit();
        syncStatus();
    });
    const auto showMessage = [this](const QString& m) { statusBar()->showMessage(m, 8000); };
    connect(m_ik, &IkController::message, this, showMessage);
    connect(m_walk, &WalkController::message, this, showMessage);
    connect(m_view, &RobotView::handleMoved, this, &MainWindow::onHandleMoved);
    connect(m_view, &RobotView::handleReleased, this, &MainWindow::onHandleReleased);
    connect(m_view, &RobotView::cursorMoved, this, [this](const Eigen::Vector2d& w) {
        m_cursor->setText(tr("x %1 mm  y %2 mm").arg(w.x() * 1000, 0, 'f', 1).arg(w.y() * 1000, 0, 'f', 1));
    });
}

void MainWindow::buildActions()
{
    const auto make = [this](const QString& text, const QKeySequence& key, const QString& tip) {
        auto* a = new QAction(text, this);
        if (!key.isEmpty())
            a->setShortcut(key);
        a->setToolTip(key.isEmpty() ? tip : QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        a->setStatusTip(tip);
        return a;
    };
    m_new = make(tr("&New"), QKeySequence::New, tr("A new project on the built-in robot"));
    m_open = make(tr("&Open…"), QKeySequence::Open, tr("Open a project file"));
    m_save = make(tr("&Save"), QKeySequence::Save, tr("Save the project"));
    m_saveAs = make(tr("Save &As…"), QKeySequence::SaveAs, tr("Save the project under a new name"));
    m_export = make(tr("&Export gait…"), QKeySequence(tr("Ctrl+E")), tr("Write the walk as CSV or JSON"));
    m_quit = make(tr("&Quit"), QKeySequence::Quit, tr("Quit GaitSwarm"));
    m_undo = m_model->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undo->setShortcuts(QKeySequence::Undo);
    m_redo = m_model->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redo->setShortcuts(QKeySequence::Redo);  // every key the platform has for it (Ctrl+Shift+Z, Ctrl+Y)
    m_solve = make(tr("Solve"), QKeySequence(Qt::Key_F5), tr("Solve the IK goal with the whole swarm"));
    m_live = make(tr("Live"), {}, tr("Re-solve while a target is dragged"));
    m_live->setCheckable(true);
    m_live->setChecked(true);
    m_step = make(tr("Step"), QKeySequence(Qt::Key_F6),
                  tr("Move the swarm one iteration (eq. 9-10; the pure swarm, no refinement)"));
    m_run = make(tr("Run"), QKeySequence(Qt::Key_F7), tr("Let the stepped swarm run on"));
    m_pause = make(tr("Pause"), QKeySequence(Qt::Key_F8), tr("Stop the stepped swarm at its next iteration"));
    m_reset = make(tr("Reset swarm"), QKeySequence(tr("Ctrl+R")), tr("Scatter a new swarm, shown before it moves"));
    m_cancel = make(tr("Cancel"), QKeySequence(Qt::Key_Escape),
                    tr("Cancel the solve, the walk or the physics run in progress"));
    m_trace =
        make(tr("Trace"), QKeySequence(tr("Ctrl+T")), tr("Move the target along a path and keep every pose (Fig. 6)"));
    m_comGoal = make(tr("COM goal"), {}, tr("Also move the robot's centre of mass to its handle (eq. 15)"));
    m_comGoal->setCheckable(true);
    m_fit = make(tr("Fit"), QKeySequence(Qt::Key_F), tr("Fit the view to the robot"));
    m_showLimits = make(tr("Joint limits"), {}, tr("Draw each joint's range"));
    m_showWorkspace = make(tr("Workspace"), {}, tr("Draw where the moved foot can reach, inside the limits"));
    m_showSwarm = make(tr("Swarm"), {}, tr("Draw every particle's pose"));
    for (QAction* a : {m_showLimits, m_showWorkspace, m_showSwarm})
        a->setCheckable(true);
    m_showLimits->setChecked(true);
    m_showSwarm->setChecked(true);
    m_play = make(tr("Play"), QKeySequence(Qt::Key_P), tr("Play or pause the walk"));
    m_physics = make(tr("Try in physics"), QKeySequence(tr("Ctrl+Shift+P")),
                     tr("Simulate the walk on a planar rigid-body robot with servo models: will it walk?"));
    m_modes = new QActionGroup(this);
    m_ikMode = make(tr("IK playground"), QKeySequence(tr("Ctrl+1")), tr("One solve, the swarm shown thinking"));
    m_gaitMode = make(tr("Gait designer"), QKeySequence(tr("Ctrl+2")), tr("The walk of the open project"));
    for (QAction* a : {m_ikMode, m_gaitMode}) {
        a->setCheckable(true);
        m_modes->addAction(a);
    }
    m_ikMode->setChecked(true);
}

void MainWindow::connectActions()
{
    connect(m_new, &QAction::triggered, this, &MainWindow::newProject);
    connect(m_open, &QAction::triggered, this, &MainWindow::open);
    connect(m_save, &QAction::triggered, this, &MainWindow::save);
    connect(m_saveAs, &QAction::triggered, this, &MainWindow::saveAs);
    connect(m_export, &QAction::triggered, this, &MainWindow::exportGait);
    connect(m_quit, &QAction::triggered, this, &QWidget::close);
    connect(m_solve, &QAction::triggered, m_ik, &IkController::solve);
    connect(m_live, &QAction::toggled, m_ik, &IkController::setLiveSolve);
    connect(m_step, &QAction::triggered, m_ik, &IkController::step);
    connect(m_run, &QAction::triggered, m_ik, &IkController::run);
    connect(m_pause, &QAction::triggered, m_ik, &IkController::pause);
    connect(m_reset, &QAction::triggered, m_ik, &IkController::startStepping);
    connect(m_cancel, &QAction::triggered, this, [this] {
        m_ik->cancel();
        m_walk->cancel();
    });
    connect(m_trace, &QAction::triggered, this, [this] {
        m_ik->trace(m_tracePath->currentIndex() == 0 ? TracePath::SwingArc : TracePath::Line, m_tracePoints->value());
    });
    connect(m_comGoal, &QAction::toggled, m_ik, &IkController::setComGoal);
    connect(m_physics, &QAction::triggered, this, [this] {
        m_model->setMode(DesignMode::Gait);
        m_walk->simulate();
    });
    connect(m_fit, &QAction::triggered, m_view, &RobotView::fit);
    connect(m_showLimits, &QAction::toggled, m_view, &RobotView::setShowLimits);
    connect(m_showWorkspace, &QAction::toggled, m_view, &RobotView::setShowWorkspace);
    connect(m_showSwarm, &QAction::toggled, m_view, &RobotView::setShowSwarm);
    connect(m_ikMode, &QAction::triggered, this, [this] { m_model->setMode(DesignMode::Ik); });
    connect(m_gaitMode, &QAction::triggered, this, [this] { m_model->setMode(DesignMode::Gait); });
}

QDockWidget* MainWindow::addDock(QWidget* w, const QString& title, const char* name, Qt::DockWidgetArea area)
{
    auto* d = new QDockWidget(title, this);
    d->setObjectName(QLatin1String(name));
    d->setWidget(w);
    addDockWidget(area, d);
    m_viewMenuDocks->addAction(d->toggleViewAction());
    return d;
}

void MainWindow::buildDocks()
{
    buildRightDocks();
    buildLeftDocks();
    buildBottomDocks();
    buildCentre();
}

void MainWindow::buildRightDocks()
{
    // The project's numbers, the robot link and the keyframes, tabbed; the PSO panel in front.
    m_pso = new PsoPanel(m_model);
    m_gaitPanel = makeGaitPanel(m_model);
    m_robotPanel = makeRobotPanel(m_model);
    auto* psoDock = addDock(m_pso, tr("PSO"), "psoDock", Qt::RightDockWidgetArea);
    auto* gaitDock = addDock(m_gaitPanel, tr("Gait"), "gaitDock", Qt::RightDockWidgetArea);
    auto* robotDock = addDock(m_robotPanel, tr("Robot"), "robotDock", Qt::RightDockWidgetArea);
    tabifyDockWidget(psoDock, gaitDock);
    tabifyDockWidget(gaitDock, robotDock);
    psoDock->raise();
    resizeDocks({psoDock}, {360}, Qt::Horizontal);

    m_link = new RobotLinkPanel(m_walk);
    auto* linkDock = addDock(m_link, tr("Robot link"), "linkDock", Qt::RightDockWidgetArea);
    tabifyDockWidget(robotDock, linkDock);
    psoDock->raise();
    auto* estop = new QAction(tr("Emergency stop"), this);
    estop->setObjectName(QStringLiteral("emergencyStop"));
    estop->setShortcuts({QKeySequence(tr("Shift+Esc")), QKeySequence(Qt::Key_F12)});
    estop->setShortcutContext(Qt::ApplicationShortcut);
    connect(estop, &QAction::triggered, m_link, &RobotLinkPanel::emergencyStop);
    connect(m_link, &RobotLinkPanel::poseCaptured, m_ik, &IkController::adoptPose);
    addAction(estop);
    // Live mode sends the pose shown: the IK playground's robot leg as it is dragged, the walk's current frame.
    connect(m_ik, &IkController::solveFinished, this, [this] {
        if (m_model->mode() == DesignMode::Ik && m_ik->chain() == IkChain::RobotLeg)
            m_link->setLivePose(m_ik->pose());
    });
    connect(m_walk, &WalkController::currentFrameChanged, this, [this](int f) {
        if (m_model->mode() == DesignMode::Gait && m_walk->gait() && f < int(m_walk->gait()->frames.size()))
            m_link->setLivePose(m_walk->gait()->frames[size_t(f)].angles);
    });

    m_keyframes = new KeyframePanel(m_walk);
    auto* keyDock = addDock(m_keyframes, tr("Keyframes"), "keyframesDock", Qt::RightDockWidgetArea);
    tabifyDockWidget(linkDock, keyDock);
    psoDock->raise();
    connect(m_keyframes, &KeyframePanel::frameWanted, m_walk, &WalkController::setCurrentFrame);
    connect(m_model, &ProjectModel::projectChanged, this, &MainWindow::syncKeyframes);
}

void MainWindow::buildLeftDocks()
{
    // The joint limits, the walk's quality, the history and the physics report.
    auto* limits = new QWidget;
    auto* box = new QVBoxLayout(limits);
    m_limits = new JointLimitsModel(this);
    m_limitsView = new QTableView;
    m_limitsView->setModel(m_limits);
    m_limitsView->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_limitsView->verticalHeader()->hide();
    m_limitsMessage = plainLabel();
    m_limitsMessage->setWordWrap(true);
    m_limitsMessage->setStyleSheet(QStringLiteral("color: #d02020;"));
    // The table as tall as its rows, and a refusal right under them: said where the edit was, not a dock's height
    // below it.
    m_limitsView->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_limitsView->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
    box->addWidget(m_limitsView);
    box->addWidget(m_limitsMessage);
    box->addStretch(1);
    connect(m_limits, &JointLimitsModel::refused, m_limitsMessage, &QLabel::setText);
    connect(m_limits, &JointLimitsModel::edited, this, [this](const RobotDescription& r) {
        const QString refused = m_model->editJointLimits(r);
        m_limitsMessage->setText(refused);
        if (!refused.isEmpty())
            m_limits->setRobot(m_model->project().robot);  // the table shows the limits kept
    });
    addDock(limits, tr("Joint limits"), "limitsDock", Qt::LeftDockWidgetArea);

    m_quality = new QualityPanel;
    connect(m_quality, &QualityPanel::frameActivated, m_walk, &WalkController::setCurrentFrame);
    addDock(m_quality, tr("Quality"), "qualityDock", Qt::LeftDockWidgetArea);
    m_history = new QUndoView(m_model->undoStack());
    m_history->setEmptyLabel(tr("<opened>"));
    auto* history = addDock(m_history, tr("History"), "historyDock", Qt::LeftDockWidgetArea);
    resizeDocks({history}, {320}, Qt::Horizontal);

    m_physicsReport = new ReportTable;
    m_physicsReport->setObjectName(QStringLiteral("physicsReport"));
    m_physicsReport->setMessage(tr("Solve ▸ Try in physics (Ctrl+Shift+P) simulates the walk: the simulated robot "
                                   "is drawn green over the plan, frame by frame."));
    m_torques = new TorquePlot;
    auto* physics = new QTabWidget;
    physics->addTab(m_physicsReport, tr("Report"));
    physics->addTab(m_torques, tr("Torques"));
    auto* physicsDock = addDock(physics, tr("Physics"), "physicsDock", Qt::LeftDockWidgetArea);
    tabifyDockWidget(m_quality->parentWidget() ? qobject_cast<QDockWidget*>(m_quality->parentWidget()) : physicsDock,
                     physicsDock);
    connect(m_walk, &WalkController::simulationStarted, this,
            [this] { m_physicsReport->setMessage(tr("simulating…")); });
    connect(m_walk, &WalkController::simulationFinished, this, &MainWindow::syncPhysics);
}

void MainWindow::buildBottomDocks()
{
    // Under the view: the IK's convergence and the walk's plots, tabbed.
    m_convergence = new ConvergencePlot;
    auto* convDock = addDock(m_convergence, tr("Convergence"), "convergenceDock", Qt::BottomDockWidgetArea);
    m_plots = new GaitPlots;
    m_plots->setMinimumSize(240, 150);  // the window fits a laptop screen; the dock grows the plots
    m_plots->setPanelVisible(GaitPlots::Panel::Ankle, false);  // four panels by default; the buttons show the rest
    m_plots->setPanelVisible(GaitPlots::Panel::Margins, false);
    m_plots->setPanelVisible(GaitPlots::Panel::Torque, false);
    auto* plotsDock = addDock(m_plots, tr("Walk plots"), "plotsDock", Qt::BottomDockWidgetArea);
    tabifyDockWidget(convDock, plotsDock);
    convDock->raise();
    connect(m_ik, &IkController::solveStarted, m_convergence, &ConvergencePlot::clear);
    connect(m_ik, &IkController::snapshotChanged, this, [this] {
        if (m_ik->snapshot())
            m_convergence->addSnapshot(*m_ik->snapshot());
    });
    connect(m_ik, &IkController::solveFinished, this, [this] {
        if (m_ik->result() && !m_ik->result()->history.empty())
            m_convergence->setResult(*m_ik->result());
    });
    connect(m_plots, &GaitPlots::frameClicked, m_walk, &WalkController::setCurrentFrame);
    resizeDocks({convDock}, {300}, Qt::Vertical);
}

void MainWindow::buildCentre()
{
    m_timeline = new Timeline;
    connect(m_timeline, &Timeline::frameChanged, m_walk, &WalkController::setCurrentFrame);
    connect(m_timeline, &Timeline::keyframeSelected, this, [this](int tick) {
        if (tick >= 0 && tick < int(m_keyframeTicks.size())) {
            m_keyframes->select(m_keyframeTicks[size_t(tick)].second);
            m_keyframes->parentWidget()->raise();
            if (auto* d = qobject_cast<QDockWidget*>(m_keyframes->parentWidget()))
                d->raise();
        }
    });
    connect(m_play, &QAction::triggered, m_timeline, &Timeline::togglePlay);
    // The timeline sits under the view, part of the central area: the walk and its frame together.
    auto* centre = new QWidget;
    auto* column = new QVBoxLayout(centre);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    column->addWidget(m_view, 1);
    column->addWidget(m_timeline);
    setCentralWidget(centre);
    addAction(m_play);
    addAction(m_cancel);  // Esc in both modes: the playground's tool bar, which also holds it, is hidden in the other
    for (const auto& [key, slot] :
         {std::pair{Qt::Key_Period, &Timeline::stepForward}, {Qt::Key_Comma, &Timeline::stepBack}}) {
        auto* a = new QAction(this);
        a->setShortcut(QKeySequence(key));
        connect(a, &QAction::triggered, m_timeline, slot);
        addAction(a);
    }
}

QString MainWindow::limitsMessage() const { return m_limitsMessage->text(); }
QString MainWindow::physicsReport() const { return m_physicsReport->text(); }

void MainWindow::showShortcuts()
{
    QString rows;
    for (QAction* a : {m_new,   m_open, m_save,   m_saveAs,   m_export,
                       m_undo,  m_redo, m_ikMode, m_gaitMode, m_solve,
                       m_step,  m_run,  m_pause,  m_reset,    m_cancel,
                       m_trace, m_fit,  m_play,   m_physics,  findChild<QAction*>(QStringLiteral("emergencyStop"))}) {
        QStringList keys;  // every key of the action (the emergency stop has two)
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText).toHtmlEscaped();
        rows += QStringLiteral("<tr><td>%1</td><td><b>%2</b></td></tr>")
                    .arg(a->text().remove(u'&').toHtmlEscaped(), keys.join(tr(" or ")));
    }
    rows += tr("<tr><td>Previous / next frame</td><td><b>, / .</b></td></tr>"
               "<tr><td>Zoom about the cursor</td><td><b>wheel</b></td></tr>"
               "<tr><td>Pan</td><td><b>middle button, or Space + drag</b></td></tr>");
    QMessageBox::information(this, tr("Keyboard shortcuts"), QStringLiteral("<table>%1</table>").arg(rows));
}

}  // namespace gs
