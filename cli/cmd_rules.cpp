// bulkshift rules list | rules show ID: the rule catalogue (rules/catalogue) as text, over
// rules::listRules / formatRuleList / showRule.
#include <cstdio>
#include <string>

#include "bulkshift/core/diagnostics.hpp"
#include "bulkshift/rules/catalogue.hpp"
#include "bulkshift/rules/service.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace bulkshift::cli {

void defineRules(CommandOptions& opts) {
  opts.visible.add_options()("catalogue", po::value<std::string>()->value_name("DIR"),
                             "the catalogue folder (default: $BULKSHIFT_CATALOGUE, else the shipped rules/catalogue)");
  opts.hidden.add_options()("action", po::value<std::string>(), "list or show")("id", po::value<std::string>(), "rule id");
  opts.positional.add("action", 1).add("id", 1);
}

int runRules(const po::variables_map& vm) {
  if (!vm.count("action")) throw UsageError("missing the action: rules list | rules show ID");
  const std::string action = vm["action"].as<std::string>();
  if (action != "list" && action != "show")
    throw UsageError("expected the action list or show, got \"" + action + "\"");
  if (action == "show" && !vm.count("id")) throw UsageError("rules show: missing the rule id (see bulkshift rules list)");
  if (action == "list" && vm.count("id")) throw UsageError("rules list: unexpected argument \"" + vm["id"].as<std::string>() + "\"");
  const std::filesystem::path root =
      vm.count("catalogue") ? std::filesystem::path(vm["catalogue"].as<std::string>()) : rules::Catalogue::defaultRoot();
  if (root.empty()) throw UsageError("no rule catalogue found: set BULKSHIFT_CATALOGUE or give --catalogue DIR");
  // A catalogue that does not load is bad input (exit 2): one line per problem, its file
  // under the catalogue folder.
  const rules::Catalogue cat = [&] {
    try {
      return rules::Catalogue::load(root);
    } catch (const rules::CatalogueError& e) {
      core::Diagnostics d;
      for (const auto& p : e.problems().items)
        d.error(p.file.empty() ? root.string() : (root / p.file).string(),
                (p.pointer.empty() ? std::string("/") : p.pointer) + ": " + p.reason);
      throw core::InputError(std::move(d));
    }
  }();
  if (action == "list") {
    std::fputs(rules::formatRuleList(cat).c_str(), stdout);
    std::printf("%zu rules in %zu rule sets, catalogue %s\n", rules::listRules(cat).size(), cat.rulesets().size(),
                root.string().c_str());
    return kExitOk;
  }
  const std::string id = vm["id"].as<std::string>();
  const auto text = rules::showRule(cat, id);
  if (!text) throw UsageError("rules show: no rule with the id \"" + id + "\" (see bulkshift rules list)");
  std::fputs(text->c_str(), stdout);
  if (!text->empty() && text->back() != '\n') std::fputc('\n', stdout);
  return kExitOk;
}

}  // namespace bulkshift::cli
