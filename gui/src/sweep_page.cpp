#include "sweep_page.hpp"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace bulkshift::gui {

SweepPage::SweepPage(QWidget* parent) : QWidget(parent) {
  auto* l = new QVBoxLayout(this);
  auto* title = new QLabel(tr("<h3>Sweep: response curves and critical wave amplitude</h3>"), this);
  auto* text = new QLabel(tr("<p><b>Not available yet.</b> The sweep service (roll cases over wave frequency \u00d7 amplitude "
                             "\u00d7 cargo model, the seed paper's Fig. 5, and the critical amplitude A_crit(\u03c9)) is "
                             "still being written in assess/; this page will run it with progress and cancel, and show "
                             "the response curves and A_crit(\u03c9) as SVG plots, once it is committed.</p>"
                             "<p>Meanwhile: run single roll cases on the Roll page (frozen and granular), or use "
                             "<code>bulkshift roll</code> on the command line.</p>"),
                          this);
  text->setWordWrap(true);
  auto* run = new QPushButton(tr("Run sweep"), this);
  run->setEnabled(false);
  run->setToolTip(tr("Not available yet: the sweep service is not in this build"));
  l->addWidget(title);
  l->addWidget(text);
  l->addWidget(run, 0, Qt::AlignLeft);
  l->addStretch(1);
}

}  // namespace bulkshift::gui
