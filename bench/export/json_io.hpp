// JSON files of mwf (metrics.json, mot.json, train-legs reports, eval-map results) through one
// library, nlohmann/json (Debian nlohmann-json3-dev): objects keep their keys in insertion order
// (ordered_json), files are written as dump(2) plus a newline, and reading names the file on
// bad input. Non-finite doubles are written as null, JSON's "no value" (nlohmann's rule).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace mwf::exporter {

using Json = nlohmann::ordered_json;

// Writes `json.dump(2)` and a newline to `path`. Throws std::runtime_error naming the path when
// it cannot be opened or written.
void WriteJsonFile(const std::string& path, const Json& json);

// The JSON text `text` read from `what` (a file name, for the message). Throws std::runtime_error
// "WHAT: not valid JSON: <parser message with the byte position>".
Json ParseJson(const std::string& text, const std::string& what);
// Parses the file at `path`; throws std::runtime_error naming the path when it cannot be read or
// is not valid JSON.
Json ReadJsonFile(const std::string& path);

// Numbers as mwf's files have always printed them, so readers get the same values: `v` as printf's
// "%.{significant}g" (std::ostream's default, 6 digits) or "%.{decimals}f" prints it, read back as
// a JSON reader reads that text: an integer when the text is one ("320", "0"), else a double
// ("0.991793", "1e+09"). Non-finite `v` gives null. A precision outside [0, 17] throws
// std::invalid_argument.
Json NumberG(double v, int significant = 6);
Json NumberF(double v, int decimals);

}  // namespace mwf::exporter
