#pragma once
// The screenshot tour (bulkshift-gui --screenshot DIR): opens the shipped examples, runs a
// short tilting test and a short frozen roll, and grabs every page to DIR/NN-page.png, so
// that docs/screenshots/ can be refreshed (offscreen or under Xvfb).
#include <QString>

#include <functional>

namespace bulkshift::gui {

class MainWindow;

/// Returns 0 on success, else prints why on stderr and returns 1. `sourceDir` holds examples/.
int screenshotTour(MainWindow& w, const QString& dir, const QString& sourceDir);

/// Waits (processing events) until `done()` or `timeoutMs`; true if done.
bool waitFor(const std::function<bool()>& done, int timeoutMs);

}  // namespace bulkshift::gui
