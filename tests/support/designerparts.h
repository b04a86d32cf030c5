#pragma once
// The designer without its window, or the parts of a window: the project model and the two controllers that
// observe it, as the tests drive them.

#include "ikcontroller.h"
#include "projectmodel.h"
#include "walkcontroller.h"

namespace gs {

struct DesignerParts {
    ProjectModel* model;
    IkController* ik;
    WalkController* walk;
    /// What the window's Cancel (Esc) does: the solve stopped with its best, the walk with its frames so far, the
    /// physics run with no verdict.
    void cancel() const
    {
        ik->cancel();
        walk->cancel();
    }
};

/// A window's parts (MainWindow, or anything with model(), ik() and walk()).
template <class Window>
DesignerParts partsOf(const Window& w)
{
    return {w.model(), w.ik(), w.walk()};
}

/// A model and its controllers of their own, without a window.
class DesignerSession : public DesignerParts {
public:
    DesignerSession()
        : DesignerParts{&m_model, &m_ik, &m_walk}
    {
    }
    DesignerSession(const DesignerSession&) = delete;
    DesignerSession& operator=(const DesignerSession&) = delete;

private:
    ProjectModel m_model;
    IkController m_ik{&m_model};
    WalkController m_walk{&m_model};
};

}  // namespace gs
