#pragma once
// The designer's main window: the robot view in the middle, the panels in docks, menus, shortcuts and the status
// bar. It builds and wires: the project is the model's (widgets/projectmodel.h), the IK playground and the walk are
// their controllers' (ikcontroller.h, walkcontroller.h), the drawing and editing the widgets'.

#include "ikcontroller.h"
#include "projectmodel.h"
#include "robotview.h"
#include "walkcontroller.h"

#include <QMainWindow>

#include <array>

class QAction;
class QActionGroup;
class QCheckBox;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QToolBar;
class QSpinBox;
class QTableView;
class QToolButton;
class QUndoView;

namespace gs {

class ConvergencePlot;
class GaitPlots;
class JointLimitsModel;
class KeyframePanel;
class ProjectPanel;
class PsoPanel;
class QualityPanel;
class ReportTable;
class RobotLinkPanel;
class Settings;
class Timeline;
class TorquePlot;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `restoreLayout`: the window size and dock layout the user left last time (off for screenshots and tests).
    explicit MainWindow(bool restoreLayout = true, QWidget* parent = nullptr);
    ~MainWindow() override;

    ProjectModel* model() const { return m_model; }
    IkController* ik() const { return m_ik; }
    WalkController* walk() const { return m_walk; }
    RobotView* view() const { return m_view; }
    PsoPanel* psoPanel() const { return m_pso; }
    ProjectPanel* gaitPanel() const { return m_gaitPanel; }
    ProjectPanel* robotPanel() const { return m_robotPanel; }
    JointLimitsModel* jointLimits() const { return m_limits; }
    QTableView* jointLimitsView() const { return m_limitsView; }
    QualityPanel* qualityPanel() const { return m_quality; }
    Timeline* timeline() const { return m_timeline; }
    QString physicsReport() const;
    QLabel* statusLine() const { return m_status; }
    RobotLinkPanel* linkPanel() const { return m_link; }
    ConvergencePlot* convergencePlot() const { return m_convergence; }
    GaitPlots* gaitPlots() const { return m_plots; }
    KeyframePanel* keyframePanel() const { return m_keyframes; }
    QString limitsMessage() const;

    /// Opens `path` (asking about unsaved changes first when `ask`); false and a message box on failure.
    bool openFile(const QString& path, bool ask = true);
    bool saveTo(const QString& path);
    /// View > Reset layout: the current mode's default docks, places and sizes (mainwindow_layout.cpp).
    void resetLayout();
    ReportTable* physicsTable() const { return m_physicsReport; }

protected:
    void closeEvent(QCloseEvent*) override;
    void showEvent(QShowEvent*) override;
    bool event(QEvent* e) override;
    void dragEnterEvent(QDragEnterEvent*) override;
    void dropEvent(QDropEvent*) override;

private:
    void buildActions();
    void connectActions();
    void buildMenus();
    void buildToolBars();
    QDockWidget* addDock(QWidget* w, const QString& title, const char* name, Qt::DockWidgetArea area);
    void buildDocks();
    void buildRightDocks();
    void buildLeftDocks();
    void buildBottomDocks();
    /// The view with the timeline under it, and the frame-step shortcuts.
    void buildCentre();
    void buildStatusBar();
    void wireControllers();
    void applyDefaultLayout(DesignMode mode);
    /// Hides the docks' tab bars that have no tab (mainwindow_layout.cpp says why).
    void hideEmptyTabBars();
    /// Keeps the layout of the mode left, shows the one of `to` (the user's, else the default).
    void switchLayout(DesignMode to);
    void syncModeWidgets(DesignMode mode);
    void syncJointTable();
    void loadLayouts();
    void saveLayouts();
    void syncView();
    void syncTitle();
    void syncStatus();
    void syncGait();
    void syncRecent();
    void syncPhysics();
    void syncKeyframes();
    bool maybeSave();
    void newProject();
    void open();
    void importUrdf();
    bool save();
    bool saveAs();
    /// The path a save or export dialog suggests: the project's folder and name, with `suffix`.
    QString suggestedPath(const QString& suffix) const;
    void exportGait();
    void showShortcuts();
    void onHandleMoved(RobotView::Handle h, const Eigen::Vector2d& w);
    void onHandleReleased(RobotView::Handle h, const Eigen::Vector2d& from, const Eigen::Vector2d& to);

    ProjectModel* m_model;
    IkController* m_ik;
    WalkController* m_walk;
    RobotView* m_view;
    Settings* m_settings;
    PsoPanel* m_pso = nullptr;
    ProjectPanel* m_gaitPanel = nullptr;
    ProjectPanel* m_robotPanel = nullptr;
    JointLimitsModel* m_limits = nullptr;
    QTableView* m_limitsView = nullptr;
    QLabel* m_limitsMessage = nullptr;
    QualityPanel* m_quality = nullptr;
    RobotLinkPanel* m_link = nullptr;
    ConvergencePlot* m_convergence = nullptr;
    GaitPlots* m_plots = nullptr;
    KeyframePanel* m_keyframes = nullptr;
    TorquePlot* m_torques = nullptr;
    std::vector<std::pair<int, int>> m_keyframeTicks;  ///< (frame, keyframe index) per timeline diamond
    Timeline* m_timeline = nullptr;
    QUndoView* m_history = nullptr;
    QLabel* m_status = nullptr;
    ReportTable* m_physicsReport = nullptr;
    QLabel* m_cursor = nullptr;
    QProgressBar* m_progress = nullptr;
    QToolButton* m_cancelGait = nullptr;
    QComboBox* m_chain = nullptr;
    QComboBox* m_tracePath = nullptr;
    QSpinBox* m_tracePoints = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenuDocks = nullptr;
    quint64 m_dragGesture;  ///< the drag in progress (gesture.h): its edits merge into one undo step
    QActionGroup* m_modes = nullptr;
    QAction *m_ikMode = nullptr, *m_gaitMode = nullptr;
    QAction *m_new, *m_open, *m_save, *m_saveAs, *m_export, *m_quit, *m_undo, *m_redo;
    QAction *m_solve, *m_live, *m_step, *m_run, *m_pause, *m_reset, *m_cancel, *m_trace, *m_comGoal;
    QAction *m_fit, *m_showLimits, *m_showWorkspace, *m_showSwarm, *m_play, *m_physics;
    QToolBar* m_ikBar = nullptr;
    QToolBar* m_walkBar = nullptr;
    QAction* m_resetLayoutAction = nullptr;
    std::array<QByteArray, 2> m_layouts;  ///< per mode (IK, gait): the layout the user left there
    DesignMode m_layoutMode = DesignMode::Ik;
    bool m_layoutShown = false, m_firstShow = true;
};

}  // namespace gs
