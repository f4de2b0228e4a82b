#pragma once
/// \file case_io.hpp
/// Reading case and material files (JSON, nlohmann-json). Every error names the file, the
/// JSON pointer of the field, the value found and what was expected, e.g.
///   case.json: /material/friction: expected a number >= 0, got -0.2
/// The format is documented field by field, with units, in docs/input-format.md.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bulkshift/core/model.hpp"
#include "bulkshift/core/packing.hpp"

namespace bulkshift::assess {

struct OutputSpec {
  int frames = 10;             ///< VTK frames written during the pour (0: none besides the last)
  double csvInterval = 0.01;   ///< s of simulated time between CSV rows
};

/// A pour case: the world, the packing and what to write.
struct CaseSpec {
  core::WorldSpec world;
  core::PackingSpec packing;
  OutputSpec output;
  std::string source;          ///< the file it came from ("" if built in code)
  nlohmann::json document;     ///< the document after --set edits, as read
  std::string namedFiles;      ///< namedFilesDigest of its material files ("" : none named)
};

/// Reads a material object at `pointer` of document `doc` (file name `file` for messages).
/// Unknown keys are errors. Adds problems to `diag` rather than throwing.
core::MaterialSpec parseMaterial(const nlohmann::json& doc, const std::string& pointer, core::Diagnostics& diag);
/// Reads a material file; throws core::InputError (messages prefixed with the file name).
core::MaterialSpec loadMaterialFile(const std::string& path);
/// The material as a material-file object (docs/input-format.md, "Materials"): every field
/// explicit, so that loadMaterialFile of it gives the same MaterialSpec back.
nlohmann::json materialToJson(const core::MaterialSpec& m);
/// Applies "POINTER=VALUE" edits (VALUE parsed as JSON, else taken as a string). The parent
/// of POINTER must exist; "+POINTER=VALUE" first makes the objects on the way that are missing
/// (the front ends' own overrides use it, so that a case without, say, a solver object takes
/// --threads).
void applySets(nlohmann::json& doc, const std::vector<std::string>& sets, const std::string& file);
/// Parses a case document; relative material file references resolve against baseDir.
CaseSpec parseCase(const nlohmann::json& doc, const std::string& file, const std::string& baseDir);
/// The part of a case its document does not show: a digest (16 hex digits) of the bytes of
/// each file that the top-level `keys` of `doc` name (a string value, relative to baseDir),
/// with the key; "" when none does. A checkpoint or a finished sweep case is reused only for
/// the same document and the same digest, so an edited vessel or material file runs afresh.
std::string namedFilesDigest(const nlohmann::json& doc, const std::string& baseDir, const std::vector<std::string>& keys);
/// Reads and parses a JSON file (duplicate keys are errors); throws core::InputError with
/// "<file>: cannot open: ..." or "<file>: invalid JSON at line L, column C: ...".
nlohmann::json loadJsonDocument(const std::string& path);
/// Reads, applies the sets, parses; throws core::InputError.
CaseSpec loadCase(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace bulkshift::assess
