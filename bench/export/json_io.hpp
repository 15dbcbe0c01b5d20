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

// `v` as printf's "%.{digits}g" prints it, read back: the value a reader of the file gets when
// the writer keeps `digits` significant digits (std::ostream's default is 6). Non-finite values
// are returned unchanged; `digits` outside [0, 17] throws std::invalid_argument.
double RoundSignificant(double v, int digits = 6);
// `v` as printf's "%.{decimals}f" prints it, read back (as RoundSignificant).
double RoundDecimals(double v, int decimals);

}  // namespace mwf::exporter
