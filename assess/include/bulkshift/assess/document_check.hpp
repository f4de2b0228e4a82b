#pragma once
/// \file document_check.hpp
/// Which kind of input a JSON document is, and its diagnostics from the same parser the
/// CLI command for that kind runs (so a front end shows exactly the CLI's
/// "file: /pointer: message" lines). For editors that re-check a document as it is edited.
#include <string>

#include <nlohmann/json.hpp>

#include "bulkshift/core/diagnostics.hpp"

namespace bulkshift::assess {

enum class DocumentKind {
  Pour,     ///< bulkshift.case/1 without "tilt" (bulkshift pour)
  Tilt,     ///< bulkshift.case/1 with a "tilt" object (bulkshift tilt)
  Roll,     ///< bulkshift.roll/1 (bulkshift roll)
  Vessel,   ///< a vessel file: "hull" and "length_m", no schema (bulkshift hydrostatics)
  Condition,///< bulkshift.condition/1, a loading condition (bulkshift assess)
  Unknown,
};
const char* toString(DocumentKind k);  ///< "pour", "tilt", "roll", "vessel", "condition", "unknown"

/// By the "schema" key and the top-level keys only; never throws.
DocumentKind documentKind(const nlohmann::json& doc);

/// Runs the kind's parser (parseCase, parseTiltCase, parseRollCase, parseVessel; pour and
/// tilt worlds are also compiled, as the commands do before running) on `doc` and returns
/// every problem: errors, warnings and notes, paths "file: /pointer". An Unknown document
/// gives one error. Never throws for bad input.
core::Diagnostics checkDocument(const nlohmann::json& doc, const std::string& file, const std::string& baseDir);

/// The JSON pointer inside a diagnostic path "file: /pointer" (or "/pointer"); "" if none.
std::string diagnosticPointer(const std::string& path);

}  // namespace bulkshift::assess
