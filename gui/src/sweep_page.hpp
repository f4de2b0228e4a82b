#pragma once
// The sweep page: response curves over wave frequency and A_crit(w). The sweep service is
// not committed yet (assess::runSweep is in progress), so this page says so plainly.
#include <QWidget>

namespace bulkshift::gui {

class SweepPage final : public QWidget {
  Q_OBJECT
 public:
  explicit SweepPage(QWidget* parent = nullptr);
};

}  // namespace bulkshift::gui
