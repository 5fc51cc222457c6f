// Every keyboard shortcut of the window's menus is listed where a user looks for it: in Help >
// Keys (F1) and in the README's table of the window's keys and menus.
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <QAction>
#include <QMessageBox>

#include "window_fixture.h"

namespace flightsim::test {
namespace {

// The keys column (the last cell) of each table row in the README's "## The window's keys and
// menus" section: "Ctrl+H, Ctrl+I" gives both, "Ctrl+Q (Quit)" gives Ctrl+Q.
std::set<std::string> readme_keys() {
  std::ifstream in(std::string(FLIGHTSIM_SOURCE_DIR) + "/README.md");
  std::set<std::string> keys;
  std::string line;
  bool in_section = false;
  while (std::getline(in, line)) {
    if (line.starts_with("## ")) in_section = line == "## The window's keys and menus";
    if (!in_section || !line.starts_with("|") || line.size() < 2) continue;
    const std::string row = line.substr(0, line.size() - 1);  // without the closing '|'
    std::stringstream cell(row.substr(row.rfind('|') + 1));
    for (std::string k; std::getline(cell, k, ',');) {
      if (const auto paren = k.find('('); paren != std::string::npos) k.erase(paren);
      const auto a = k.find_first_not_of(' '), b = k.find_last_not_of(' ');
      if (a != std::string::npos) keys.insert(k.substr(a, b - a + 1));
    }
  }
  return keys;
}

TEST_F(WindowTest, EveryShortcutIsListedInHelpKeysAndTheReadme) {
  window::MainWindow& w = open();
  w.action("action_keys")->trigger();
  auto* box = w.findChild<QMessageBox*>("keys_box");
  ASSERT_NE(box, nullptr);
  const QString help = box->text();
  const std::set<std::string> readme = readme_keys();
  ASSERT_GT(readme.size(), 10u) << "the README's section was not found";
  int shortcuts = 0;
  for (const QAction* a : w.findChildren<QAction*>())
    for (const QKeySequence& k : a->shortcuts()) {
      const QString key = k.toString(QKeySequence::PortableText);
      ++shortcuts;
      EXPECT_TRUE(help.contains("<b>" + key + "</b>")) << key.toStdString() << " (" << a->objectName().toStdString()
                                                       << ") is not in Help > Keys";
      EXPECT_TRUE(readme.count(key.toStdString())) << key.toStdString() << " (" << a->objectName().toStdString()
                                                   << ") is not in the README's table";
    }
  EXPECT_GE(shortcuts, 16);  // Ctrl+N, P, Shift+Esc, Ctrl+Q, Ctrl+1..4, Ctrl+H/I/L, F11, Ctrl+R/O/T, F1
  box->reject();
}

}  // namespace
}  // namespace flightsim::test
