// Document kinds and their diagnostics (document_check.hpp).
#include "bulkshift/assess/document_check.hpp"

#include <exception>

#include "bulkshift/assess/case_io.hpp"
#include "bulkshift/assess/condition.hpp"
#include "bulkshift/assess/hull.hpp"
#include "bulkshift/assess/roll.hpp"
#include "bulkshift/assess/tilt.hpp"
#include "bulkshift/core/model.hpp"

namespace bulkshift::assess {

const char* toString(DocumentKind k) {
  switch (k) {
    case DocumentKind::Pour: return "pour";
    case DocumentKind::Tilt: return "tilt";
    case DocumentKind::Roll: return "roll";
    case DocumentKind::Vessel: return "vessel";
    case DocumentKind::Condition: return "condition";
    case DocumentKind::Unknown: break;
  }
  return "unknown";
}

DocumentKind documentKind(const nlohmann::json& doc) {
  if (!doc.is_object()) return DocumentKind::Unknown;
  const auto s = doc.find("schema");
  const std::string schema = s != doc.end() && s->is_string() ? s->get<std::string>() : std::string();
  if (schema == "bulkshift.roll/1") return DocumentKind::Roll;
  if (schema == "bulkshift.condition/1") return DocumentKind::Condition;
  if (schema == "bulkshift.case/1") return doc.contains("tilt") ? DocumentKind::Tilt : DocumentKind::Pour;
  if (schema.empty()) {
    if (doc.contains("hull") && doc.contains("length_m")) return DocumentKind::Vessel;
    if (doc.contains("vessel") && doc.contains("wave")) return DocumentKind::Roll;
    if (doc.contains("tilt")) return DocumentKind::Tilt;
    if (doc.contains("container") || doc.contains("fill")) return DocumentKind::Pour;
  }
  return DocumentKind::Unknown;
}

core::Diagnostics checkDocument(const nlohmann::json& doc, const std::string& file, const std::string& baseDir) {
  core::Diagnostics out;
  try {
    switch (documentKind(doc)) {
      case DocumentKind::Pour: {
        const CaseSpec c = parseCase(doc, file, baseDir);
        (void)core::compile(c.world, &out);
        break;
      }
      case DocumentKind::Tilt: {
        const TiltRequest r = parseTiltCase(doc, file, baseDir);
        (void)core::compile(r.base.world, &out);
        break;
      }
      case DocumentKind::Roll: (void)parseRollCase(doc, file, baseDir); break;
      case DocumentKind::Vessel: (void)parseVessel(doc, file); break;
      case DocumentKind::Condition: (void)parseCondition(doc, file, baseDir); break;
      case DocumentKind::Unknown:
        out.error(file, "not a bulkshift case, roll case, loading condition or vessel file (expected \"schema\": "
                        "\"bulkshift.case/1\", \"bulkshift.roll/1\" or \"bulkshift.condition/1\", or a vessel with \"hull\" "
                        "and \"length_m\")");
        break;
    }
  } catch (const core::InputError& e) {
    for (auto d : e.diagnostics().items) {
      if (d.path.empty() && !file.empty()) d.path = file;
      out.items.push_back(std::move(d));
    }
  } catch (const std::exception& e) {
    out.error(file, e.what());
  }
  return out;
}

std::string diagnosticPointer(const std::string& path) {
  // "file: /pointer" (the file name may itself start with '/'), else a bare "/pointer"
  const auto at = path.rfind(": /");
  if (at != std::string::npos) return path.substr(at + 2);
  return !path.empty() && path[0] == '/' ? path : std::string();
}

}  // namespace bulkshift::assess
